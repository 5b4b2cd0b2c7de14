// Probe: pointer over the trajectory chart and the keyboard slider read one RK4 point
// (t, x, y, V) with the analytic (10) values next to it.
import { test } from "node:test";
import assert from "node:assert/strict";
import { useEnv, withPage } from "./lib.mjs";

const env = useEnv();

const probeReadout = (page) => page.$$eval("[data-probe]", (els) => Object.fromEntries(els.map((e) => [e.dataset.probe, e.textContent.trim()])));
const NUM = /^-?\d+(\.\d+)?$/;

function assertFilled(r) {
  for (const key of ["t", "x", "y", "v", "analytic.t", "analytic.x", "analytic.y", "analytic.v"]) {
    assert.match(r[key] || "", NUM, `probe ${key} = ${r[key]}`);
  }
}

test("the probe starts at the apex and shows numeric and analytic values", () => withPage(env, { path: "" }, async ({ page }) => {
  const slider = page.getByLabel("Probe angle θ, deg");
  assert.equal(await slider.getAttribute("type"), "range");
  assert.equal(await slider.getAttribute("name"), "probe");
  assert.equal(await slider.inputValue(), "0");
  assert.equal(Number(await slider.getAttribute("max")), 45);
  assert.ok(Number(await slider.getAttribute("min")) <= -85);
  const r = await probeReadout(page);
  assertFilled(r);
  // apex: y close to the RK4 height in the results table
  assert.equal(r.y, await page.textContent('[data-readout="apex.numeric.y"]'));
  // V by the closed form (2) at the same angle agrees with RK4's V to the digits shown
  assert.equal(r["analytic.v"], r.v);
  assert.match(await slider.getAttribute("aria-valuetext"), /^0\.00 degrees: t [\d.]+ s, x [\d.]+ m, y [\d.]+ m/);
}));

test("pointer moves over the trajectory canvas change the probe readout", () => withPage(env, { path: "" }, async ({ page }) => {
  const before = await probeReadout(page);
  const box = await page.locator("canvas[data-chart=trajectory]").boundingBox();
  const seen = new Set();
  for (const fx of [0.2, 0.35, 0.55, 0.75]) {
    await page.mouse.move(box.x + box.width * fx, box.y + box.height * 0.4);
    await page.waitForTimeout(80);
    const r = await probeReadout(page);
    assertFilled(r);
    seen.add(r.x);
  }
  assert.ok(seen.size >= 3, `x changed with the pointer: ${[...seen]}`);
  assert.notDeepEqual(await probeReadout(page), before);
  // moving right along the chart goes forward in the flight: x grows
  const xs = [];
  for (const fx of [0.25, 0.5]) {
    await page.mouse.move(box.x + box.width * fx, box.y + box.height * 0.45);
    await page.waitForTimeout(80);
    xs.push(Number((await probeReadout(page)).x));
  }
  assert.ok(xs[1] > xs[0], `x ${xs}`);
  // the slider follows the pointer
  const angle = Number(await page.inputValue("input[type=range][name=probe]"));
  assert.ok(angle < 45 && angle > -89, `slider ${angle}`);
}));

test("touch: a tap on the chart sets the probe", () => withPage(env, { context: { hasTouch: true, isMobile: true, viewport: { width: 390, height: 844 } }, path: "" }, async ({ page }) => {
  const before = await probeReadout(page);
  const cv = page.locator("canvas[data-chart=trajectory]");
  await cv.scrollIntoViewIfNeeded();
  const box = await cv.boundingBox();
  await page.touchscreen.tap(box.x + box.width * 0.8, box.y + box.height * 0.6);
  await page.waitForFunction((x) => document.querySelector('[data-probe="x"]').textContent !== x, before.x, { timeout: 3000 });
  assertFilled(await probeReadout(page));
}));

test("keyboard: arrow keys on the probe slider move the probe; Escape hides it", () => withPage(env, { path: "" }, async ({ page }) => {
  const slider = page.locator("input[type=range][name=probe]");
  await slider.focus();
  const before = await probeReadout(page);
  for (let i = 0; i < 10; i++) await page.keyboard.press("ArrowLeft");
  const v1 = Number(await slider.inputValue());
  assert.notEqual(v1, 0);
  const r1 = await probeReadout(page);
  assertFilled(r1);
  assert.notEqual(r1.x, before.x);
  await page.keyboard.press("End");
  const r2 = await probeReadout(page);
  assertFilled(r2);
  assert.notEqual(r2.x, r1.x);
  const vt = await slider.getAttribute("aria-valuetext");
  assert.ok(vt.includes(r2.x), `aria-valuetext ${vt} has x ${r2.x}`);
  // focus ring on the probe slider too
  const outline = await slider.evaluate((el) => getComputedStyle(el).outlineStyle);
  assert.notEqual(outline, "none");
  await page.keyboard.press("Escape");
  assert.equal((await probeReadout(page)).x, "—");
  assert.match(await slider.getAttribute("aria-valuetext"), /no probe/);
  // and back
  await page.keyboard.press("ArrowRight");
  assertFilled(await probeReadout(page));
}));

test("the probe follows parameter changes and never shows NaN", () => withPage(env, { path: "" }, async ({ page }) => {
  const before = await probeReadout(page);
  await page.click('[data-preset="badminton"]');
  await page.waitForFunction((x) => document.querySelector('[data-probe="x"]').textContent !== x, before.x);
  assertFilled(await probeReadout(page));
  // lower theta0 below the probe angle: the probe is clamped to the launch
  await page.focus("input[type=range][name=probe]");
  await page.keyboard.press("Home"); // rtl slider: Home = max = theta0 ... either end is fine
  await page.fill("input[type=text][name=theta0]", "10");
  await page.waitForFunction(() => document.querySelector("input[type=range][name=probe]").max === "10");
  const r = await probeReadout(page);
  assertFilled(r);
  const text = await page.innerText("[data-probe-panel]");
  assert.ok(!/NaN|Infinity|undefined/.test(text), text);
}));
