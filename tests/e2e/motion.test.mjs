// Reduced motion (WCAG 2.3.3; issue 25): under prefers-reduced-motion: reduce, Play shows
// the whole flight at once (the timing dots, the ball at the impact, the clock at T) and
// then nothing on the overlay moves; "Animate anyway" (shown only then) brings the motion
// back. Without the preference that button is not shown and Play animates.
import { test } from "node:test";
import assert from "node:assert/strict";
import { useEnv, withPage } from "./lib.mjs";

const env = useEnv();
const overlay = (page) => page.$eval('canvas[data-overlay="trajectory"]', (c) => {
  const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
  let h = 2166136261;
  let ink = 0;
  for (let i = 0; i < d.length; i++) {
    h = Math.imul(h ^ d[i], 16777619);
    if (i % 4 === 3 && d[i] > 0) ink++;
  }
  return { hash: h >>> 0, ink };
});

/** Overlay hashes every 100 ms for `ms`. */
async function watch(page, ms) {
  const seen = [];
  for (let t = 0; t <= ms; t += 100) {
    seen.push((await overlay(page)).hash);
    await page.waitForTimeout(100);
  }
  return seen;
}

test("reduced motion: Play shows the end state at once, then no pixel of the overlay changes for 1 s", () => withPage(env, { context: { reducedMotion: "reduce" }, path: "" }, async ({ page }) => {
  assert.ok(await page.isVisible('[data-action="animate"]'), "Animate anyway is offered");
  assert.equal((await overlay(page)).ink, 0);
  await page.click('[data-action="play"]');
  // the first press loads the flight's code (js/demand.js): then the whole flight at once
  const T = await page.textContent('[data-readout="impact.numeric.t"]');
  await page.waitForFunction((t) => document.querySelector('[data-readout="clock"]').textContent === Number(t).toFixed(2), T, { timeout: 5000 });
  const end = await overlay(page);
  assert.ok(end.ink > 500, `the timing dots and the ball at the impact are drawn: ${end.ink} px`);
  assert.equal(await page.getAttribute('[data-action="play"]', "aria-pressed"), "false", "nothing is playing");
  const seen = await watch(page, 1000);
  assert.deepEqual(new Set(seen), new Set([end.hash]), "no pixel of the overlay changed in 1 s");
  // Play again: the same end state, still no motion.
  await page.click('[data-action="play"]');
  assert.deepEqual(new Set(await watch(page, 1000)), new Set([end.hash]));
}));

test("reduced motion, animation asked for: Play animates (the overlay changes within 1 s)", () => withPage(env, { context: { reducedMotion: "reduce" }, path: "" }, async ({ page }) => {
  await page.focus('[data-action="animate"]');
  await page.keyboard.press("Enter");
  await page.waitForSelector('[data-action="animate"][aria-pressed="true"]', { timeout: 5000 });
  await page.click('[data-action="play"]');
  await page.waitForSelector('[data-action="play"][aria-pressed="true"]', { timeout: 5000 });
  const seen = await watch(page, 1000);
  assert.ok(new Set(seen).size >= 5, `the ball moves: ${new Set(seen).size} different frames in 1 s`);
}));

test("no motion preference: no Animate anyway button, and Play animates", () => withPage(env, { context: { reducedMotion: "no-preference" }, path: "" }, async ({ page }) => {
  assert.equal(await page.isVisible('[data-action="animate"]'), false);
  await page.click('[data-action="play"]');
  await page.waitForSelector('[data-action="play"][aria-pressed="true"]', { timeout: 5000 });
  assert.ok(new Set(await watch(page, 1000)).size >= 5, "the ball moves");
}));
