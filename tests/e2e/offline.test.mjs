// The self-contained builds: dist/projectile-widget.html alone in an empty folder, opened
// from file:// with the network cut off, and dist/standalone/projectile-widget.js imported
// by a page that serves nothing else.
import { test } from "node:test";
import assert from "node:assert/strict";
import { copyFileSync, mkdtempSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { canvasInfo, readout, useEnv, withPage } from "./lib.mjs";
import { CHARTS } from "../../www/js/schema.js";

const env = useEnv();
const DIST = fileURLToPath(new URL("../../dist/", import.meta.url));

test("projectile-widget.html, alone and offline from file://, draws every chart with no console error", () => withPage(env, { clean: false, context: { offline: true } }, async ({ page, context, problems }) => {
  const dir = mkdtempSync(join(tmpdir(), "pw-offline-"));
  copyFileSync(join(DIST, "projectile-widget.html"), join(dir, "projectile-widget.html"));
  const requests = [];
  await context.route("**/*", (route) => {
    const u = route.request().url();
    if (u.startsWith("file:") || u.startsWith("data:") || u.startsWith("blob:")) return route.continue();
    requests.push(u);
    return route.abort();
  });
  await page.goto(pathToFileURL(join(dir, "projectile-widget.html")).href);
  await page.waitForSelector('html[data-app="ready"]', { timeout: 20000 });
  const info = await canvasInfo(page);
  assert.equal(info.length, CHARTS.length);
  for (const c of info) assert.ok(c.colours > 1, `${c.chart} drawn`);
  assert.equal(await readout(page, "asymptote.analytic"), "293.9");
  assert.equal(await page.locator(".pw .controls").isVisible(), true, "the widget's CSS applies");
  assert.deepEqual(problems.console, [], "console errors (a CSP refusal would be one)");
  assert.deepEqual(problems.page, []);
  assert.deepEqual(requests, [], "no network requests");
  const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', "content");
  assert.match(csp, /script-src 'sha256-[^']+' 'wasm-unsafe-eval'/);
  assert.doesNotMatch(csp, /unsafe-inline/);
  // Another language works offline too (the catalogs are inside).
  await page.goto(`${pathToFileURL(join(dir, "projectile-widget.html")).href}?locale=fr`);
  await page.waitForSelector('html[data-app="ready"]');
  assert.equal(await readout(page, "asymptote.analytic"), "293,9");
  assert.deepEqual(problems.console, []);
}));

test("from file://, Copy embed code says the page must be hosted first and gives the <projectile-widget> element, which draws once hosted", () => withPage(env, { clean: false }, async ({ page, problems }) => {
  const dir = mkdtempSync(join(tmpdir(), "pw-offline-"));
  copyFileSync(join(DIST, "projectile-widget.html"), join(dir, "projectile-widget.html"));
  await page.goto(`${pathToFileURL(join(dir, "projectile-widget.html")).href}?v0=80&theta0=30&vacuum=1`);
  await page.waitForSelector('html[data-app="ready"]', { timeout: 20000 });
  await page.click("[data-action=copy-embed]");
  await page.waitForFunction(() => document.getElementById("embed-status").textContent !== "");
  const { default: en } = await import("../../www/i18n-more/en.js"); // the embed code's words come on first use
  const file = "standalone/projectile-widget.js";
  const status = await page.textContent("#embed-status");
  assert.ok(status.startsWith(en["embed.file"].replace("{file}", file)), status);
  const code = await page.inputValue("textarea[name=embed-code]");
  assert.equal(code, `<script type="module" src="${file}"></script>\n` +
    '<projectile-widget v0="80" theta0="30" k="0.000625" g="9.81" h0="0" vacuum="1"></projectile-widget>');
  assert.doesNotMatch(code, /file:|<iframe/);
  // The element on a page hosted beside standalone/ draws that launch, as the page does.
  const { writeFileSync } = await import("node:fs");
  writeFileSync(join(DIST, "element-snippet-test.html"), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>snippet</title><link rel="icon" href="data:,"></head><body>${code}</body></html>`);
  await page.goto(new URL("element-snippet-test.html", env.baseUrl).href);
  await page.waitForFunction(() => document.querySelector("projectile-widget")?.dataset.state === "ready", null, { timeout: 20000 });
  const fromElement = await readout(page, "asymptote.analytic");
  assert.equal(await page.isChecked("projectile-widget input[type=checkbox][name=vacuum]"), true);
  await page.goto(new URL("?v0=80&theta0=30&vacuum=1", env.baseUrl).href);
  await page.waitForSelector('html[data-app="ready"]');
  assert.equal(fromElement, await readout(page, "asymptote.analytic"));
  assert.match(fromElement, /^\d+\.\d$/);
  assert.deepEqual([...problems.page, ...problems.console, ...problems.requests], []); // file: requests are not foreign here
}));

test("standalone/projectile-widget.js is one self-contained module: it loads nothing else", () => withPage(env, {}, async ({ page }) => {
  const seen = [];
  page.on("request", (r) => seen.push(new URL(r.url()).pathname));
  await page.goto(new URL("examples/standalone.html", env.baseUrl).href);
  await page.waitForFunction(() => document.querySelector("projectile-widget")?.dataset.state === "ready");
  assert.equal(await page.textContent('projectile-widget [data-readout="asymptote.analytic"]'), "225.5");
  const r = await page.evaluate(async () => {
    const m = await import("../standalone/projectile-widget.js");
    const s = await m.solve({ v0: 120, theta0: 45, k: 0.000625 });
    return { x: s.asymptote.exact, exports: Object.keys(m).sort() };
  });
  assert.ok(Math.abs(r.x - 294.7416) < 1e-3);
  assert.ok(r.exports.includes("mount") && r.exports.includes("solve"), r.exports.join());
  assert.deepEqual(seen.filter((p) => !p.endsWith("standalone.html") && !p.endsWith("style.css")), ["/standalone/projectile-widget.js"]);
  assert.ok(readFileSync(join(DIST, "standalone/projectile-widget.js")).length > 250000, "the wasm is inside");
}));
