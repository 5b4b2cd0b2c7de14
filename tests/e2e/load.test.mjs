// Default load: every chart drawn, the paper's Figure 4 numbers, text alternatives, layout.
import { test } from "node:test";
import assert from "node:assert/strict";
import { allReadouts, built, canvasInfo, gotoFirstView, readout, useEnv, withPage } from "./lib.mjs";
import { PARAM_NAMES } from "../../www/js/params.js";
import { CHARTS } from "../../www/js/schema.js";

const env = useEnv();

test("default load draws every chart, non-blank, and the Figure 4 asymptote", () => withPage(env, { path: "" }, async ({ page }) => {
  const info = await canvasInfo(page);
  assert.deepEqual(info.map((c) => c.chart).sort(), [...CHARTS].sort(), "every chart of the schema");
  for (const c of info) {
    assert.ok(c.cssWidth > 100 && c.cssHeight > 75, `${c.chart} is laid out: ${JSON.stringify(c)}`);
    assert.ok(c.colours > 1, `${c.chart} is not blank: ${JSON.stringify(c)}`);
  }
  assert.ok((await readout(page, "asymptote.analytic")).includes("293.9"));
  assert.ok((await readout(page, "asymptote.numeric")).includes("294.7"));
  assert.ok((await readout(page, "asymptote.exact")).includes("294.7"));
  // defaults in the controls
  for (const [name, value] of Object.entries({ v0: "120", theta0: "45", k: "0.000625", g: "9.81" })) {
    assert.equal(await page.inputValue(`input[type=text][name=${name}]`), value, name);
  }
  assert.equal(await page.textContent('[data-readout="vterm"]'), "40.0");
}));

test("formula (13) outside its validity: no number, but \"not valid here\" with its bound", () => withPage(env, { path: "?v0=1&theta0=45&k=0.00001" }, async ({ page }) => {
  await page.waitForFunction(() => document.querySelector('[data-readout="asymptote.formula13"]').textContent.includes("not valid"));
  // V0 sqrt(k) = 0.00316 against the bound 0.0764 at 45 deg (src/physics/literature.rs).
  assert.equal(await readout(page, "asymptote.formula13"), "not valid here (V0√k < 0.0764)");
  assert.equal(await readout(page, "asymptote.formula13.error"), "—");
  assert.doesNotMatch(await page.innerText("[data-readout^=asymptote]"), /6,?232|-6232/);
  const r = await page.evaluate(async () => {
    const { solve } = await import(new URL("widget.js", location.href).href);
    return (await solve({ v0: 1, theta0: 45, k: 0.00001, g: 9.81 })).asymptote;
  });
  assert.equal(r.formula13 ?? null, null, "no number for (13)");
  assert.equal(r.formula13Bound.toFixed(4), "0.0764");
  assert.match(await page.textContent('[data-desc="sweep"]'), /\(13\) not valid here \(V0√k < 0\.0764\)/);
  // The paper's launch: (13) is a number again.
  await page.fill("input[type=text][name=v0]", "120");
  await page.fill("input[type=text][name=k]", "0.000625");
  // Wait for the launch of both fields: after v0 alone (k still 0.00001) (13) is already a number, 4567.7.
  await page.waitForFunction(() => document.querySelector('[data-readout="asymptote.formula13"]').textContent === "257.7");
  assert.equal(await readout(page, "asymptote.formula13"), "257.7");
}));

test("no NaN, Infinity or undefined anywhere; every readout filled", () => withPage(env, { path: "" }, async ({ page }) => {
  await page.click("[data-section=working] summary");
  const body = await page.innerText("body");
  for (const bad of ["NaN", "Infinity", "undefined", "null", "[object"]) {
    assert.ok(!body.includes(bad), `page text contains ${bad}`);
  }
  const r = await allReadouts(page);
  for (const key of ["asymptote.formula12", "apex.analytic.y", "apex.numeric.x", "apex.exact.t",
    "impact.analytic.x", "impact.numeric.t", "impact.exact.theta", "asymptote.analytic.error",
    "working.alpha1", "working.b3", "working.A1", "working.B2"]) {
    assert.ok(key in r, `readout ${key} exists`);
    assert.match(r[key], /\d/, `readout ${key} = ${r[key]}`);
  }
  assert.equal(r["asymptote.exact.error"], "0.00");
}));

test("charts have up-to-date text descriptions and a polite status summary", () => withPage(env, { path: "" }, async ({ page }) => {
  const described = await page.$$eval("canvas[data-chart]", (cvs) =>
    cvs.map((c) => {
      const ids = (c.getAttribute("aria-describedby") || "").split(/\s+/).filter(Boolean);
      return { chart: c.dataset.chart, text: ids.map((id) => document.getElementById(id)?.textContent || "").join(" ") };
    }),
  );
  for (const d of described) assert.ok(d.text.length > 40 && /\d/.test(d.text), `${d.chart}: ${d.text}`);
  const traj = described.find((d) => d.chart === "trajectory").text;
  assert.ok(traj.includes("293.9") && traj.includes("294.7"), traj);

  const status = page.locator('[data-live][role="status"]');
  assert.equal(await status.getAttribute("aria-live"), "polite");
  await page.waitForFunction(() => document.querySelector('[data-live]').textContent.includes("293.9"), null, { timeout: 3000 });
}));

test("page structure: title, CSP, labelled controls, no inline script/style/handlers", () => withPage(env, { path: "" }, async ({ page }) => {
  assert.equal(await page.textContent("h1"), "Projectile motion with quadratic drag");
  const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', "content");
  assert.ok(csp.includes("default-src 'self'") && csp.includes("'wasm-unsafe-eval'"), csp);
  const audit = await page.evaluate(() => {
    const all = Array.from(document.querySelectorAll("*"));
    return {
      inlineScripts: Array.from(document.scripts).filter((sc) => !sc.src).length,
      styleAttrs: all.filter((e) => e.hasAttribute("style")).length,
      styleTags: document.querySelectorAll("style").length,
      handlers: all.filter((e) => Array.from(e.attributes).some((a) => /^on/i.test(a.name))).length,
      unlabelled: Array.from(document.querySelectorAll("input, button")).filter((el) => {
        if (el.getAttribute("aria-label")) return false;
        if (el.labels && el.labels.length) return false;
        return el.tagName !== "BUTTON" || !el.textContent.trim();
      }).map((el) => el.outerHTML),
      sliders: Array.from(document.querySelectorAll("input[type=range]")).map((el) => [el.name, el.getAttribute("aria-valuetext")]),
    };
  });
  assert.equal(audit.inlineScripts, 0);
  assert.equal(audit.styleAttrs, 0);
  assert.equal(audit.styleTags, 0);
  assert.equal(audit.handlers, 0);
  assert.deepEqual(audit.unlabelled, []);
  assert.deepEqual(audit.sliders.map((x) => x[0]).sort(), [...PARAM_NAMES, "probe"].sort(), "a slider per parameter of the schema, and the probe");
  for (const [name, vt] of audit.sliders) assert.match(vt || "", /\d/, `aria-valuetext of ${name}`);
}));

for (const width of [360, 1280]) {
  test(`layout at ${width} px: no horizontal overflow, ${width < 800 ? "one column, the controls under the chart" : "two columns, the controls beside the chart"}`, () => withPage(env, { context: { viewport: { width, height: 800 } }, path: "" }, async ({ page }) => {
    const m = await page.evaluate(() => {
      const box = (sel) => document.querySelector(sel).getBoundingClientRect().toJSON();
      return {
        scrollWidth: document.documentElement.scrollWidth,
        lefts: Array.from(document.querySelectorAll("canvas[data-chart]")).map((c) => Math.round(c.getBoundingClientRect().left)),
        ratios: Array.from(document.querySelectorAll("canvas[data-chart]")).map((c) => {
          const r = c.getBoundingClientRect();
          return [c.dataset.chart, r.width / r.height, r.width];
        }),
        chart: box('canvas[data-chart="trajectory"]'),
        v0: box("input[type=range][name=v0]"),
      };
    });
    assert.ok(m.scrollWidth <= width, `scrollWidth ${m.scrollWidth} > ${width}`);
    const columns = new Set(m.lefts).size;
    assert.equal(columns, width < 800 ? 1 : 2, `canvas lefts ${m.lefts}`);
    for (const [chart, r, w] of m.ratios) {
      // On a wide screen the trajectory is the main picture: wider than any other chart, 16:9.
      if (chart === "trajectory" && width >= 1280) {
        assert.ok(r > 1.7 && r < 1.8 && w >= width / 2, `trajectory ${w} px wide, ratio ${r}`);
      } else {
        assert.ok(r > 1.2 && r < 1.6, `${chart} aspect ratio ${r}`);
      }
      if (width >= 1280 && chart !== "trajectory") assert.ok(w < m.chart.width / 1.25, `${chart} (${w} px) narrower than the trajectory (${m.chart.width} px)`);
    }
    // V0 beside the chart on a wide screen, under it on a narrow one; the chart in the first screen
    if (width >= 1280) assert.ok(m.v0.left > m.chart.right && m.v0.top < m.chart.bottom, `V0 beside: ${JSON.stringify(m)}`);
    else assert.ok(m.v0.top > m.chart.bottom, `V0 under the chart: ${JSON.stringify(m)}`);
    assert.ok(m.chart.bottom <= 800, `the whole trajectory in the first screen: ${JSON.stringify(m.chart)}`);
  }));
}

test("a friendly message when WebAssembly cannot be loaded", () => withPage(env, {
  before: ({ page }) => page.route("**/pkg/**", (route) => route.abort()),
  clean: false, // the aborted requests are deliberate: only uncaught page errors are checked
}, async ({ page, problems }) => {
  await page.goto(env.baseUrl);
  await page.waitForSelector('html[data-app="error"]', { timeout: 10000 });
  const alert = page.locator('.pw [data-alert][role="alert"]');
  assert.equal(await alert.isVisible(), true);
  assert.match(await alert.textContent(), /could not be started/);
  assert.equal(await page.isDisabled("input[type=range][name=v0]"), true);
  assert.deepEqual(problems.page, [], "no uncaught errors");
}));

// The size budget (docs/performance.md, Size) counts the files dist/index.html names, as `cargo xtask dist`
// lists them: the page must load exactly those, the page's bundle and its shared chunk
// (xtask/npm/pack.mjs), not the single modules.
test("the page loads exactly the files its head names: two stylesheets, the page's bundle and its chunk, the glue, the wasm; the results' tables bring theirs when first seen", () => withPage(env, {
  before: ({ page }) => {
    page.__loaded = [];
    page.on("request", (r) => page.__loaded.push(new URL(r.url()).pathname.replace(/^\//, "")));
  },
}, async ({ page }) => {
  await gotoFirstView(env, page);
  const named = await page.evaluate(() => [...new Set([...document.querySelectorAll("head link[href], head script[src]")]
    .map((e) => e.getAttribute("href") ?? e.getAttribute("src")).filter((u) => !u.includes(":")))]);
  const loaded = page.__loaded.filter((p) => p !== "" && p !== "index.html");
  assert.deepEqual([...new Set(loaded)].sort(), [...named].sort());
  if (named.includes("js/page.js")) {
    assert.equal(named.filter((u) => /^js\/shared-\w+\.js$/.test(u)).length, 1, `one shared chunk: ${named}`);
    assert.ok(!loaded.some((p) => /^js\/(params|text|instance)\.js$/.test(p)), "no single module");
    // The results panel's tables (js/when-used.js wireResults): their module, its one helper and their words.
    await built(page);
    const later = [...new Set(page.__loaded)].filter((p) => !loaded.includes(p) && p !== "" && p !== "index.html").sort();
    assert.deepEqual(later, ["i18n-more/en.js", "js/format.js", "js/markup-results.js"]);
  }
}));

test("widget.js imported by a page script is the page's own code: no second copy of the modules, one wasm", () => withPage(env, { path: "" }, async ({ page }) => {
  const got = await page.evaluate(async () => {
    const files = () => performance.getEntriesByType("resource").map((e) => new URL(e.name).pathname.replace(/^\//, ""));
    const before = new Set(files());
    const { solve } = await import("./widget.js");
    const r = await solve({ v0: 120, theta0: 45, k: 0.000625, g: 9.81 });
    return { added: files().filter((f) => !before.has(f)).sort(), x: r.asymptote.analytic.toFixed(1) };
  });
  // dist/: widget.js re-exports js/widget.js, whose code is the page's shared chunk. And
  // solve()'s `models` come from the on-demand module, loaded on this first call: the
  // models' and the lab's single modules (as the models panel loads them) and the lab's wasm.
  const onDemand = ["pkg/projectile_lab.js", "pkg/projectile_lab_bg.wasm"];
  const expected = (await page.$('head link[href="js/page.js"]')) ? ["js/lab.js", "js/models.js", "js/widget.js", ...onDemand, "widget.js"] : onDemand;
  assert.deepEqual(got, { added: expected, x: "293.9" });
}));
