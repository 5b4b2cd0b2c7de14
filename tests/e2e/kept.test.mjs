// Kept flights: up to five drawn faded and numbered, listed for every reader, cleared.
import { test } from "node:test";
import assert from "node:assert/strict";
import { canvasHashes, useEnv, withPage } from "./lib.mjs";

const env = useEnv();

test("keep up to five flights, listed with their launch; the oldest goes; clear forgets them", () => withPage(env, { path: "" }, async ({ page }) => {
  const items = () => page.$$eval("[data-kept] li", (lis) => lis.map((li) => li.textContent));
  assert.equal(await page.isVisible("[data-kept]"), false);
  assert.equal(await page.isVisible('[data-action="clear-kept"]'), false);
  const plain = (await canvasHashes(page)).trajectory;
  await page.click('[data-action="keep"]');
  assert.deepEqual(await items(), ["1: V0 = 120 m/s, θ0 = 45°, k = 0.000625 s²/m², h0 = 0 m"]);
  for (const v0 of ["60", "70", "80", "90", "100"]) {
    await page.fill("input[type=text][name=v0]", v0);
    await page.waitForFunction((v) => document.querySelector('[data-readout="asymptote.analytic"]').textContent !== "" &&
      document.querySelector("input[type=range][name=v0]").value === v, v0);
    await page.waitForTimeout(50);
    await page.click('[data-action="keep"]');
  }
  const kept = await items();
  assert.equal(kept.length, 5, "at most five");
  assert.match(kept[0], /^1: V0 = 60 m\/s/, "the oldest (120 m/s) went first");
  assert.match(kept[4], /^5: V0 = 100 m\/s/);
  assert.notEqual((await canvasHashes(page)).trajectory, plain, "kept flights are drawn");
  await page.click('[data-action="clear-kept"]');
  assert.deepEqual(await items(), []);
  assert.equal(await page.isVisible("[data-kept]"), false);
  assert.equal(await page.isVisible('[data-action="clear-kept"]'), false);
}));
