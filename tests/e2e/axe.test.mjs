// WCAG 2.1 A and AA rules by axe-core (a real rule engine, pinned in package.json) over the
// whole page in each of its modes: k mode, ball mode, no air (the vacuum model), the
// results panel opened, and the dark theme. axe runs through page.evaluate, which the
// page's CSP (script-src 'self') does not govern, so the page itself stays unchanged.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { useEnv, withPage } from "./lib.mjs";

const env = useEnv();
const AXE = readFileSync(createRequire(import.meta.url).resolve("axe-core/axe.min.js"), "utf8");

async function violations(page) {
  await page.evaluate(AXE);
  return page.evaluate(async () => {
    const r = await window.axe.run(document, { runOnly: { type: "tag", values: ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"] } });
    return r.violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.slice(0, 3).map((n) => n.target.join(" ")).join(", ")}`);
  });
}

const MODES = [
  ["k mode (the default launch)", "", "light"],
  ["ball mode", "?ball=1", "light"],
  ["no air: the vacuum model", "?ball=1&rho=0&g=1.62", "light"],
  ["a cliff launch with every overlay, dark theme", "?h0=50&vacuum=1&compare=1&twoterm=1&descent=1", "dark"],
];

for (const [name, path, scheme] of MODES) {
  test(`axe-core, WCAG 2.1 AA: no violations in ${name}`, () => withPage(env, { context: { colorScheme: scheme }, path }, async ({ page }) => {
    for (const d of await page.$$("details")) await d.evaluate((el) => { el.open = true; });
    await page.waitForTimeout(200);
    assert.deepEqual(await violations(page), []);
  }));
}

test("axe-core finds what it should: an unlabelled field added to the page is a violation", () => withPage(env, { path: "" }, async ({ page }) => {
  await page.evaluate(() => document.querySelector("main").append(Object.assign(document.createElement("input"), { type: "text" })));
  const v = await violations(page);
  assert.ok(v.some((x) => x.startsWith("label ")), v.join("\n"));
}));
