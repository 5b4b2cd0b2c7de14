// Default load: four drawn charts, the paper's Figure 4 numbers, text alternatives, layout.
import { after, before, test } from "node:test";
import assert from "node:assert/strict";
import { allReadouts, canvasInfo, gotoReady, openPage, readout, setup } from "./lib.mjs";

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

test("default load draws four non-blank canvases and the Figure 4 asymptote", async () => {
  const s = await openPage(env);
  try {
    await gotoReady(env, s.page);
    const info = await canvasInfo(s.page);
    assert.deepEqual(info.map((c) => c.chart).sort(), ["angle", "approximation", "sweep", "trajectory"]);
    for (const c of info) {
      assert.ok(c.cssWidth > 100 && c.cssHeight > 75, `${c.chart} is laid out: ${JSON.stringify(c)}`);
      assert.ok(c.colours > 1, `${c.chart} is not blank: ${JSON.stringify(c)}`);
    }
    assert.ok((await readout(s.page, "asymptote.analytic")).includes("293.9"));
    assert.ok((await readout(s.page, "asymptote.numeric")).includes("294.7"));
    assert.ok((await readout(s.page, "asymptote.exact")).includes("294.7"));
    // defaults in the controls
    for (const [name, value] of Object.entries({ v0: "120", theta0: "45", k: "0.000625", g: "9.81" })) {
      assert.equal(await s.page.inputValue(`input[type=number][name=${name}]`), value, name);
    }
    assert.equal(await s.page.textContent('[data-readout="vterm"]'), "40.0");
    s.assertClean();
  } finally {
    await s.close();
  }
});

test("no NaN, Infinity or undefined anywhere; every readout filled", async () => {
  const s = await openPage(env);
  try {
    await gotoReady(env, s.page);
    await s.page.click("[data-section=working] summary");
    const body = await s.page.innerText("body");
    for (const bad of ["NaN", "Infinity", "undefined", "null", "[object"]) {
      assert.ok(!body.includes(bad), `page text contains ${bad}`);
    }
    const r = await allReadouts(s.page);
    for (const key of ["asymptote.formula12", "apex.analytic.y", "apex.numeric.x", "apex.exact.t",
      "impact.analytic.x", "impact.numeric.t", "impact.exact.theta", "asymptote.analytic.error",
      "working.alpha1", "working.b3", "working.A1", "working.B2"]) {
      assert.ok(key in r, `readout ${key} exists`);
      assert.match(r[key], /\d/, `readout ${key} = ${r[key]}`);
    }
    assert.equal(r["asymptote.exact.error"], "0.00");
    s.assertClean();
  } finally {
    await s.close();
  }
});

test("charts have up-to-date text descriptions and a polite status summary", async () => {
  const s = await openPage(env);
  try {
    await gotoReady(env, s.page);
    const described = await s.page.$$eval("canvas[data-chart]", (cvs) =>
      cvs.map((c) => {
        const ids = (c.getAttribute("aria-describedby") || "").split(/\s+/).filter(Boolean);
        return { chart: c.dataset.chart, text: ids.map((id) => document.getElementById(id)?.textContent || "").join(" ") };
      }),
    );
    for (const d of described) assert.ok(d.text.length > 40 && /\d/.test(d.text), `${d.chart}: ${d.text}`);
    const traj = described.find((d) => d.chart === "trajectory").text;
    assert.ok(traj.includes("293.9") && traj.includes("294.7"), traj);

    const status = s.page.locator('[data-live][role="status"]');
    assert.equal(await status.getAttribute("aria-live"), "polite");
    await s.page.waitForFunction(() => document.querySelector('[data-live]').textContent.includes("293.9"), null, { timeout: 3000 });
    s.assertClean();
  } finally {
    await s.close();
  }
});

test("page structure: title, CSP, labelled controls, no inline script/style/handlers", async () => {
  const s = await openPage(env);
  try {
    await gotoReady(env, s.page);
    assert.equal(await s.page.textContent("h1"), "Projectile motion with quadratic drag");
    const csp = await s.page.getAttribute('meta[http-equiv="Content-Security-Policy"]', "content");
    assert.ok(csp.includes("default-src 'self'") && csp.includes("'wasm-unsafe-eval'"), csp);
    const audit = await s.page.evaluate(() => {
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
    assert.deepEqual(audit.sliders.map((x) => x[0]).sort(), ["g", "k", "probe", "theta0", "v0"]);
    for (const [name, vt] of audit.sliders) assert.match(vt || "", /\d/, `aria-valuetext of ${name}`);
    s.assertClean();
  } finally {
    await s.close();
  }
});

for (const width of [360, 1280]) {
  test(`layout at ${width} px: no horizontal overflow, ${width < 800 ? "one column" : "two columns"}`, async () => {
    const s = await openPage(env, { viewport: { width, height: 800 } });
    try {
      await gotoReady(env, s.page);
      const m = await s.page.evaluate(() => ({
        scrollWidth: document.documentElement.scrollWidth,
        lefts: Array.from(document.querySelectorAll("canvas[data-chart]")).map((c) => Math.round(c.getBoundingClientRect().left)),
        ratios: Array.from(document.querySelectorAll("canvas[data-chart]")).map((c) => {
          const r = c.getBoundingClientRect();
          return r.width / r.height;
        }),
      }));
      assert.ok(m.scrollWidth <= width, `scrollWidth ${m.scrollWidth} > ${width}`);
      const columns = new Set(m.lefts).size;
      assert.equal(columns, width < 800 ? 1 : 2, `canvas lefts ${m.lefts}`);
      for (const r of m.ratios) assert.ok(r > 1.2 && r < 1.6, `aspect ratio ${r}`);
      s.assertClean();
    } finally {
      await s.close();
    }
  });
}

test("a friendly message when WebAssembly cannot be loaded", async () => {
  const s = await openPage(env);
  try {
    await s.page.route("**/pkg/**", (route) => route.abort());
    await s.page.goto(env.baseUrl);
    await s.page.waitForSelector('html[data-app="error"]', { timeout: 10000 });
    const alert = s.page.locator('.pw [data-alert][role="alert"]');
    assert.equal(await alert.isVisible(), true);
    assert.match(await alert.textContent(), /could not be started/);
    assert.equal(await s.page.isDisabled("input[type=range][name=v0]"), true);
    assert.deepEqual(s.problems.page, [], "no uncaught errors");
  } finally {
    await s.close();
  }
});
