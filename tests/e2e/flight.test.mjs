// The flight in motion: play, pause, slow motion, a single step, the clock, and the
// overlay that draws the ball without redrawing the chart. Nothing starts by itself.
import { test } from "node:test";
import assert from "node:assert/strict";
import { canvasHashes, useEnv, withPage } from "./lib.mjs";

const env = useEnv();
const clock = async (page) => Number((await page.textContent('[data-readout="clock"]')).replace(",", "."));
const overlayInk = (page) => page.$eval('canvas[data-overlay="trajectory"]', (c) => {
  const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++;
  return n;
});

test("play (the animation asked for under reduced motion) runs the clock in real time and draws the ball on the overlay only; pause stops it", () => withPage(env, { context: { reducedMotion: "reduce" }, path: "" }, async ({ page }) => {
  await page.waitForTimeout(400);
  assert.equal(await clock(page), 0, "nothing starts by itself");
  assert.equal(await overlayInk(page), 0);
  const chart = (await canvasHashes(page)).trajectory;
  // Under reduced motion the user asks for the animation (motion.test.mjs: without it, no motion).
  await page.click('[data-action="animate"]');
  await page.waitForSelector('[data-action="animate"][aria-pressed="true"]', { timeout: 5000 });
  await page.click('[data-action="play"]');
  // The first press loads the flight's code (js/demand.js), then plays.
  await page.waitForSelector('[data-action="play"][aria-pressed="true"]', { timeout: 5000 });
  await page.waitForTimeout(1200);
  const t1 = await clock(page);
  assert.ok(t1 > 0.7 && t1 < 2.5, `about a second of flight after 1.2 s: ${t1}`);
  assert.ok(await overlayInk(page) > 100, "the ball, its vector and the dots are drawn");
  assert.equal((await canvasHashes(page)).trajectory, chart, "the chart itself is not redrawn");
  await page.click('[data-action="play"]'); // pause
  const t2 = await clock(page);
  await page.waitForTimeout(400);
  assert.equal(await clock(page), t2, "paused");
  // slow motion: a quarter of the pace
  await page.click('[data-action="slow"]');
  assert.equal(await page.getAttribute('[data-action="slow"]', "aria-pressed"), "true");
  await page.click('[data-action="play"]');
  await page.waitForTimeout(1000);
  await page.click('[data-action="play"]');
  const dt = (await clock(page)) - t2;
  assert.ok(dt > 0.1 && dt < 0.5, `x0.25: ${dt} s in 1 s`);
}));

test("step advances 0.1 s from the keyboard; the flight ends at the impact; a new launch resets it", () => withPage(env, { path: "?v0=10&theta0=30" }, async ({ page }) => {
  await page.focus('[data-action="step"]');
  await page.keyboard.press("Enter");
  await page.keyboard.press("Enter");
  // The first press loads the flight's code (js/demand.js); both presses are then replayed.
  await page.waitForFunction(() => document.querySelector('[data-readout="clock"]').textContent !== "0.00", null, { timeout: 5000 });
  assert.equal(await page.textContent('[data-readout="clock"]'), "0.20");
  // play to the end: the clock stops at T
  const T = await page.textContent('[data-readout="impact.numeric.t"]');
  await page.click('[data-action="play"]');
  await page.waitForFunction(() => document.querySelector('[data-action="play"]').getAttribute("aria-pressed") === "false", null, { timeout: 5000 });
  assert.equal(Number(await page.textContent('[data-readout="clock"]')).toFixed(2), Number(T).toFixed(2));
  await page.fill("input[type=text][name=v0]", "12");
  await page.waitForFunction(() => document.querySelector('[data-readout="clock"]').textContent === "0.00");
  assert.equal(await overlayInk(page), 0);
}));

test("presentation mode: full screen with the trajectory, controls and key readouts, larger type; Escape leaves", () => withPage(env, { context: { viewport: { width: 1920, height: 1080 } }, path: "" }, async ({ page }) => {
  const before = await page.$eval('canvas[data-chart="trajectory"]', (c) => c.getBoundingClientRect().width);
  assert.ok(before >= 1920 / 2 - 40, `the trajectory is the main picture on a wide screen: ${before} px`);
  await page.click('[data-action="fullscreen"]');
  await page.waitForFunction(() => document.fullscreenElement === document.querySelector("[data-widget-root]") &&
    document.querySelector('[data-action="fullscreen"]').getAttribute("aria-pressed") === "true");
  assert.equal(await page.isVisible('[data-figure="sweep"]'), false, "the other charts make room");
  assert.equal(await page.isVisible('[data-readout="asymptote.exact"]'), true, "the key readouts stay");
  assert.equal(await page.isVisible('input[type=range][name=v0]'), true, "the controls stay");
  await page.keyboard.press("Escape");
  await page.waitForFunction(() => document.fullscreenElement === null &&
    document.querySelector('[data-action="fullscreen"]').getAttribute("aria-pressed") === "false");
  assert.equal(await page.isVisible('[data-figure="sweep"]'), true);
}));
