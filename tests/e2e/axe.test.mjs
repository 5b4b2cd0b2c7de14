// WCAG 2.1 A and AA rules (and heading-order) by axe-core (a real rule engine, pinned in package.json) over the
// whole page in each of its modes: k mode, ball mode, no air (the vacuum model), the
// results panel opened, and the dark theme; and in its states: a flight playing with Pause
// and Slow motion pressed, and presentation mode, in both themes. axe runs through page.evaluate, which the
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
    // WCAG 2.1 A and AA, and heading-order (a best practice that Lighthouse scores): no level skipped.
    const r = await window.axe.run(document, { runOnly: { type: "tag", values: ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"] }, rules: { "heading-order": { enabled: true } } });
    if (!r.passes.concat(r.violations).some((v) => v.id === "heading-order")) return ["heading-order did not run"];
    return r.violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.slice(0, 3).map((n) => n.target.join(" ")).join(", ")}`);
  });
}

const MODES = [
  ["k mode (the default launch)", "", "light"],
  ["ball mode", "?ball=1", "light"],
  ["no air: the vacuum model", "?ball=1&rho=0&g=1.62", "light"],
  ["a cliff launch with every overlay, dark theme", "?h0=50&vacuum=1&compare=1&twoterm=1&descent=1", "dark"],
  // Tasks (docs/challenges.md): the panel, the locked fields, the verdict.
  ["a hit-the-target task after a launch", "?task=hit&seed=11", "light", '[data-action="task-launch"]'],
  ["a prediction, dark theme", "?task=predict&lock=g", "dark"],
  ["a best-angle task answered, dark theme", "?task=best-angle&tries=1", "dark", '[data-action="task-check"]'],
];

for (const [name, path, scheme, press] of MODES) {
  test(`axe-core, WCAG 2.1 AA: no violations in ${name}`, () => withPage(env, { context: { colorScheme: scheme }, path }, async ({ page }) => {
    if (path.includes("task=")) await page.waitForSelector("[data-task]");
    if (press) await page.click(press);
    for (const d of await page.$$("details")) await d.evaluate((el) => { el.open = true; });
    await page.waitForTimeout(200);
    assert.deepEqual(await violations(page), []);
  }));
}

/** Play the default launch in slow motion: Play shows Pause, both pressed, for about 40 s. */
async function playing(page) {
  await page.click('[data-action="play"]');
  await page.click('[data-action="slow"]');
  await page.waitForFunction(() => ["play", "slow"].every((a) => document.querySelector(`[data-action="${a}"]`).getAttribute("aria-pressed") === "true"));
}

/** Presentation mode, entered as a user does (headless Chromium grants the Fullscreen API). */
async function presenting(page) {
  await page.click('[data-action="fullscreen"]');
  await page.waitForFunction(() => document.fullscreenElement === document.querySelector("[data-widget-root]") &&
    document.querySelector("[data-widget-root]").hasAttribute("data-presenting"));
}

/** The lab open with the sample fitted (its typed table open too). */
async function lab(page) {
  await page.click('[data-action="lab"]');
  await page.click('[data-action="lab-sample"]');
  await page.waitForFunction(() => /Fit done/.test(document.querySelector("[data-lab-live]")?.textContent || ""));
  await page.evaluate(() => { document.querySelector("[data-lab] details").open = true; });
}

const STATES = [
  ["the lab with a fitted sample", "light", lab],
  ["the lab with a fitted sample, dark theme", "dark", lab],
  ["a flight playing, Pause and Slow motion pressed", "light", playing],
  ["a flight playing, Pause and Slow motion pressed, dark theme", "dark", playing],
  ["presentation mode", "light", presenting],
  ["presentation mode with a flight playing, dark theme", "dark", async (page) => {
    await presenting(page);
    await playing(page);
  }],
];

for (const [name, scheme, enter] of STATES) {
  test(`axe-core, WCAG 2.1 AA: no violations with ${name}`, () => withPage(env, { context: { colorScheme: scheme, viewport: { width: 1280, height: 800 } }, path: "" }, async ({ page }) => {
    await enter(page);
    assert.deepEqual(await violations(page), []);
    // still in that state when axe finished (a flight that ended would have released Pause)
    if (enter !== presenting && enter !== lab) assert.equal(await page.getAttribute('[data-action="play"]', "aria-pressed"), "true");
  }));
}

test("axe-core finds what it should: an unlabelled field added to the page is a violation", () => withPage(env, { path: "" }, async ({ page }) => {
  await page.evaluate(() => document.querySelector("main").append(Object.assign(document.createElement("input"), { type: "text" })));
  const v = await violations(page);
  assert.ok(v.some((x) => x.startsWith("label ")), v.join("\n"));
}));
