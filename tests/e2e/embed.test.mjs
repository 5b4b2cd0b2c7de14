// Embedding: ?embed=1 shows only charts and controls and fits 320–360 px; "Copy embed code".
import { test } from "node:test";
import assert from "node:assert/strict";
import { built, queryOf, readout, useEnv, withPage } from "./lib.mjs";
import { CHARTS } from "../../www/js/schema.js";

const env = useEnv();

async function visibility(page) {
  return page.evaluate(() => {
    const vis = (sel) => Array.from(document.querySelectorAll(sel)).some((el) => {
      const r = el.getBoundingClientRect();
      return r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== "hidden";
    });
    return {
      header: vis(".site-header"), footer: vis(".site-footer"), share: vis(".share"), results: vis(".pw .results"),
      controls: vis("[data-controls]"), charts: Array.from(document.querySelectorAll("canvas[data-chart]")).filter((c) => c.getBoundingClientRect().width > 0).length,
      scrollWidth: document.documentElement.scrollWidth, clientWidth: document.documentElement.clientWidth,
      overflowing: Array.from(document.querySelectorAll("body *")).filter((el) => {
        const r = el.getBoundingClientRect();
        return r.width > 0 && r.right > document.documentElement.clientWidth + 0.5 && !el.closest(".table-wrap, .visually-hidden");
      }).map((el) => el.tagName + "." + el.className).slice(0, 5),
    };
  });
}

for (const width of [360, 320]) {
  test(`embed mode at ${width} px: only charts and controls, no horizontal scroll`, () => withPage(env, { context: { viewport: { width, height: 800 } }, path: "?embed=1&v0=80&theta0=30" }, async ({ page }) => {
    const v = await visibility(page);
    assert.equal(v.header, false, "no header");
    assert.equal(v.footer, false, "no footer");
    assert.equal(v.share, false, "no share section");
    assert.equal(v.results, false, "no results tables");
    assert.equal(v.controls, true, "controls shown");
    assert.equal(v.charts, CHARTS.length, "every chart");
    assert.ok(v.scrollWidth <= width, `scrollWidth ${v.scrollWidth} > ${width}`);
    assert.deepEqual(v.overflowing, [], "nothing sticks out to the right");
    assert.equal(await page.inputValue("input[type=text][name=v0]"), "80");
    // still interactive, and the URL keeps embed=1
    await page.focus("input[type=range][name=theta0]");
    await page.keyboard.press("ArrowRight");
    await page.waitForFunction(() => new URLSearchParams(location.search).get("theta0") === "30.5");
    assert.equal((await queryOf(page)).embed, "1");
  }));
}

test("embed=1 with charts=trajectory,sweep shows just those charts", () => withPage(env, { context: { viewport: { width: 700, height: 800 } }, path: "?embed=1&charts=sweep,trajectory" }, async ({ page }) => {
  const charts = await page.$$eval("canvas[data-chart]", (cs) => cs.map((c) => c.dataset.chart));
  assert.deepEqual(charts, ["trajectory", "sweep"]);
  assert.equal((await queryOf(page)).charts, "trajectory,sweep");
}));

test("Copy embed code: an iframe snippet for the current state, copied to the clipboard", () => withPage(env, {
  before: ({ context }) => context.grantPermissions(["clipboard-read", "clipboard-write"], { origin: new URL(env.baseUrl).origin }),
  path: "?v0=70&theta0=30&k=0.002&vacuum=1",
}, async ({ page }) => {
  const box = page.locator("textarea[name=embed-code]");
  assert.equal(await box.isVisible(), false, "hidden until asked for");
  await page.click("[data-action=copy-embed]");
  await page.waitForFunction(() => document.getElementById("embed-status").textContent !== "");
  assert.equal(await box.isVisible(), true);
  assert.equal(await box.getAttribute("readonly"), "");
  const code = await box.inputValue();
  // the height that shows the chart and V0 and θ0 in a 760 to 1000 px column (layout.test.mjs)
  assert.match(code, /^<iframe src="[^"]+" width="100%" height="800" title="[^"]+" loading="lazy"[^>]*><\/iframe>$/);
  const src = code.match(/src="([^"]+)"/)[1].replace(/&amp;/g, "&");
  const u = new URL(src);
  assert.equal(u.origin, new URL(env.baseUrl).origin);
  assert.deepEqual(Object.fromEntries(u.searchParams), { v0: "70", theta0: "30", k: "0.002", g: "9.81", h0: "0", vacuum: "1", embed: "1" });
  assert.match(await page.textContent("#embed-status"), /copied/i);
  assert.equal(await page.evaluate(() => navigator.clipboard.readText()), code);
  // the snippet follows later changes
  await page.fill("input[type=text][name=v0]", "90");
  await page.waitForFunction(() => document.querySelector("textarea[name=embed-code]").value.includes("v0=90"));
  // the snippet's page loads in embed mode with that state
  const src2 = (await box.inputValue()).match(/src="([^"]+)"/)[1].replace(/&amp;/g, "&");
  await page.goto(src2);
  await page.waitForSelector('html[data-app="ready"]');
  assert.equal(await page.evaluate(() => document.documentElement.classList.contains("embed")), true);
  assert.equal(await page.inputValue("input[type=text][name=v0]"), "90");
  assert.equal(await page.isChecked("input[type=checkbox][name=vacuum]"), true);
}));

test("Copy embed code without clipboard access still shows the selected snippet", () => withPage(env, {
  before: ({ page }) => page.addInitScript(() => {
    Object.defineProperty(navigator, "clipboard", { value: undefined, configurable: true });
  }),
  path: "",
}, async ({ page }) => {
  await page.click("[data-action=copy-embed]");
  await page.waitForFunction(() => document.getElementById("embed-status").textContent !== "");
  assert.match(await page.textContent("#embed-status"), /Ctrl\+C/);
  const sel = await page.evaluate(() => {
    const t = document.querySelector("textarea[name=embed-code]");
    return [t.selectionStart, t.selectionEnd, t.value.length, document.activeElement === t];
  });
  assert.deepEqual(sel, [0, sel[2], sel[2], true], "whole snippet selected and focused");
  assert.ok((await readout(page, "asymptote.analytic")).includes("293.9"));
}));

test("embed page in an iframe on another page fits a 320 px column", () => withPage(env, { context: { viewport: { width: 800, height: 900 } }, path: "?embed=1" }, async ({ page }) => {
  // build a host page on the same origin with a narrow column holding the iframe
  await page.evaluate(() => {
    document.documentElement.classList.remove("embed");
    document.body.replaceChildren();
    const col = document.createElement("div");
    col.className = "host-col";
    col.style.width = "320px"; // CSSOM, not an inline style attribute in markup
    const f = document.createElement("iframe");
    f.src = "./?embed=1";
    f.title = "widget";
    f.width = "100%";
    f.height = "900";
    col.append(f);
    document.body.append(col);
  });
  const frame = await (await page.waitForSelector("iframe")).contentFrame();
  await frame.waitForSelector('html[data-app="ready"]', { timeout: 20000 });
  const m = await frame.evaluate(() => ({ sw: document.documentElement.scrollWidth, cw: document.documentElement.clientWidth }));
  assert.ok(m.sw <= m.cw, `iframe scrollWidth ${m.sw} > ${m.cw}`);
}));

test("the page in a sandboxed iframe (allow-scripts only, an opaque origin, as LMSs embed it) draws", () => withPage(env, {}, async ({ page }) => {
  const dist = new URL("../../dist/", import.meta.url);
  const { writeFileSync } = await import("node:fs");
  writeFileSync(new URL("sandbox-test.html", dist), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>sandbox</title><link rel="icon" href="data:,"></head>
<body><iframe sandbox="allow-scripts" src="index.html?embed=1&amp;charts=trajectory" width="800" height="900" title="widget"></iframe></body></html>`);
  await page.goto(new URL("sandbox-test.html", env.baseUrl).href);
  const frame = page.frameLocator("iframe");
  await frame.locator('html[data-app="ready"]').waitFor({ timeout: 20000 });
  await built(page.frames().find((f) => f !== page.mainFrame())); // the results' tables (hidden in an embed) are built when asked
  assert.equal(await frame.locator('[data-readout="asymptote.analytic"]').textContent(), "293.9");
}));
