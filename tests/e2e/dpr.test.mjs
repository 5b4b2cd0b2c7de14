// Sharp canvases: backing store = round(CSS size × devicePixelRatio), kept up to date on resize.
import { test } from "node:test";
import assert from "node:assert/strict";
import { canvasInfo, useEnv, withPage } from "./lib.mjs";
import { CHARTS } from "../../www/js/schema.js";

const env = useEnv();

async function waitForBackingStores(page, dpr) {
  await page.waitForFunction((d) => Array.from(document.querySelectorAll("canvas[data-chart]")).every((c) => {
    const r = c.getBoundingClientRect();
    return c.width === Math.round(r.width * d) && c.height === Math.round(r.height * d);
  }), dpr, { timeout: 5000 });
}

function assertBacking(info, dpr) {
  assert.equal(info.length, CHARTS.length);
  for (const c of info) {
    assert.ok(Math.abs(c.width - c.cssWidth * dpr) <= 0.5, `${c.chart} width ${c.width} vs ${c.cssWidth}×${dpr}`);
    assert.ok(Math.abs(c.height - c.cssHeight * dpr) <= 0.5, `${c.chart} height ${c.height} vs ${c.cssHeight}×${dpr}`);
    assert.ok(c.colours > 1, `${c.chart} drawn`);
  }
}

test("deviceScaleFactor 2: every canvas backing store is 2× its CSS size", () => withPage(env, { context: { deviceScaleFactor: 2 }, path: "" }, async ({ page }) => {
  await waitForBackingStores(page, 2);
  assertBacking(await canvasInfo(page), 2);
}));

test("resizing the viewport resizes the backing stores (360 px and back)", () => withPage(env, { context: { deviceScaleFactor: 1.5 }, path: "" }, async ({ page }) => {
  await waitForBackingStores(page, 1.5);
  const wide = await canvasInfo(page);
  await page.setViewportSize({ width: 360, height: 740 });
  await waitForBackingStores(page, 1.5);
  const narrow = await canvasInfo(page);
  assertBacking(narrow, 1.5);
  assert.notEqual(narrow[0].width, wide[0].width);
  await page.setViewportSize({ width: 1280, height: 900 });
  await waitForBackingStores(page, 1.5);
  assertBacking(await canvasInfo(page), 1.5);
}));
