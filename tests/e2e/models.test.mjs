// The literature's models on the page (issue 24): the models panel loads on its first
// press; its overlay control draws a model's y(x) on the trajectory chart with its key; its
// rows give each model's value and error against exact as the native solve prints them,
// with "not valid here" outside a claim and where a formula breaks; the page's solve() has
// `models`; the error map is computed in the page without a task over 16 ms, reproduces
// (11)'s worst x_as cell, and the panel passes axe in both themes.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { fmtAngle, fmtMeasure, fmtPercent } from "../../www/js/format.js";
import { useEnv, withPage } from "./lib.mjs";

const env = useEnv();

// `cargo run --example solve -- 40 30 0.000625`: its models, and the exact values they are compared with.
const LAUNCH_40 = {
  path: "?v0=40&theta0=30&k=0.000625",
  params: { v0: 40, theta0: 30, k: 0.000625, g: 9.81, h0: 0 },
  exact: { l: 90.98644264403246, h: 15.90211100825207, t: 3.5871594076785067, xA: 49.77934567617494, xAs: 183.51500230799104, bestTheta0: 40.977507792860905 },
  models: {
    paper11: { h: 15.876290994420286, xA: 49.67872156909496, l: 90.8918980649384, t: 3.5839172484582047, thetaD: -40.29413021237278, xAs: 183.32241000926317, claimed: true, breaks: [] },
    formula12: { xAs: 135.51066135019997, claimed: true, breaks: [] },
    chudinov2014: { h: 16.309887869520892, xA: 50.80404447278348, l: 91.3660758379202, t: 3.647001798164794, thetaD: -42.167936147516286, xAs: 183.05073522390603, claimed: true, breaks: [] },
    warburton2010: { h: 16.202310029514397, xA: 50.87141417858278, l: 92.99872523973464, t: 3.618852536856366, thetaD: -40.07466508352706, claimed: false, breaks: [] },
    bestAngleFit: { bestTheta0: 42.272, claimed: false, breaks: [] },
  },
};
// `cargo run --example solve -- 1 45 0.00001`: (13)'s x_as breaks (it lies before its own L).
const SLOW_CHUDINOV = { h: 0.025484109696192504, xA: 0.0509681181907253, l: 0.10193603397853306, t: 0.14416014907030827, thetaD: -45.00022753157022, xAs: -6232.421408248622, claimed: true, breaks: ["xAs"] };
const COLUMNS = ["l", "h", "t", "xA", "xAs", "bestTheta0"];

async function openModels(page) {
  await page.click('[data-action="models"]');
  await page.waitForSelector("[data-models]:not([hidden])");
  assert.equal(await page.getAttribute('[data-action="models"]', "aria-expanded"), "true");
  await page.waitForFunction(() => /\d/.test(document.querySelector('[data-readout="models.paper11.l"]')?.textContent || ""));
}

/** Opens the map and waits until it is computed and drawn. */
async function openMap(page) {
  await page.click("[data-models-map] > summary");
  await page.waitForSelector("[data-models][data-map-ready]", { timeout: 60000 });
}

/** Pixels of the models' overlay (all, or within rectangle `box` in backing pixels) that have ink. */
const overlayInk = (page, box) => page.evaluate((box) => {
  const c = document.querySelector('canvas[data-overlay="models"]');
  if (!c || !c.width) return 0;
  const [x, y, w, h] = box || [0, 0, c.width, c.height];
  const d = c.getContext("2d").getImageData(x, y, w, h).data;
  let n = 0;
  for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++;
  return n;
}, box);

/** The overlay's pixels as a short hash, to tell two drawings apart. */
const overlayHash = (page) => page.evaluate(() => {
  const c = document.querySelector('canvas[data-overlay="models"]');
  const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
  let h = 0;
  for (let i = 0; i < d.length; i += 7) h = (h * 31 + d[i]) | 0;
  return h;
});

test("the models load on first use only: nothing of them before the press", () => withPage(env, { path: "" }, async ({ page }) => {
  const loaded = () => page.evaluate(() => performance.getEntriesByType("resource").map((e) => new URL(e.name).pathname)
    .filter((p) => /models|projectile_lab|i18n-models/.test(p)));
  assert.deepEqual(await loaded(), []);
  await openModels(page);
  const after = await loaded();
  for (const part of ["js/models-panel.js", "i18n-models/en.js", "pkg/projectile_lab_bg.wasm"]) assert.ok(after.some((p) => p.endsWith(part)), `${part}: ${after}`);
}));

test("the overlay control, a labelled radio group on the keyboard, draws each model's y(x) with its key", () => withPage(env, { path: "" }, async ({ page }) => {
  await openModels(page);
  const group = page.locator("[data-models-overlay]");
  assert.match(await group.locator("legend").textContent(), /Draw a model's path on the trajectory chart/);
  const labels = await group.locator("label").allTextContents();
  assert.deepEqual(labels.map((s) => s.trim()), ["none", "Chudinov 2014: y(x)", "Warburton et al. 2010: y(x)"]);
  assert.equal(await overlayInk(page), 0, "none: nothing drawn");
  // Keyboard: focus the checked radio ("none") and move with the arrow keys.
  await group.locator('input[value=""]').focus();
  await page.keyboard.press("ArrowRight");
  await page.waitForFunction(() => document.querySelector('canvas[data-overlay="models"]')?.dataset.model === "chudinov2014");
  await page.waitForFunction(() => {
    const c = document.querySelector('canvas[data-overlay="models"]');
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    return d.some((v, i) => i % 4 === 3 && v > 0);
  });
  const chudinov = await overlayInk(page);
  const hashChudinov = await overlayHash(page);
  assert.ok(chudinov > 500, `Chudinov 2014's path: ${chudinov} pixels`);
  // In its own colour (#a8327a on the light chart), and named by its key below the chart.
  const own = await page.evaluate(() => {
    const c = document.querySelector('canvas[data-overlay="models"]');
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 200 && Math.abs(d[i] - 0xa8) < 24 && Math.abs(d[i + 1] - 0x32) < 24 && Math.abs(d[i + 2] - 0x7a) < 24) n++;
    return n;
  });
  assert.ok(own > 300, `the path in its colour: ${own} pixels`);
  const key = page.locator('[data-figure="trajectory"] [data-models-key]');
  assert.equal(await key.textContent(), "Chudinov 2014, y(x)");
  assert.ok(await key.isVisible());
  await page.keyboard.press("ArrowRight");
  await page.waitForFunction(() => document.querySelector('canvas[data-overlay="models"]')?.dataset.model === "warburton2010");
  await page.waitForFunction((h) => {
    const c = document.querySelector('canvas[data-overlay="models"]');
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let x = 0;
    for (let i = 0; i < d.length; i += 7) x = (x * 31 + d[i]) | 0;
    return x !== h && d.some((v, i) => i % 4 === 3 && v > 0);
  }, hashChudinov);
  assert.ok(await overlayInk(page) > 500, "Warburton et al.'s path");
  assert.equal(await key.textContent(), "Warburton et al. 2010, y(x)");
  // A new launch moves the path; closing the panel clears it.
  const before = await overlayHash(page);
  await page.fill('input[name="theta0"][type="text"]', "20");
  await page.keyboard.press("Enter");
  await page.waitForFunction((h) => {
    const c = document.querySelector('canvas[data-overlay="models"]');
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let x = 0;
    for (let i = 0; i < d.length; i += 7) x = (x * 31 + d[i]) | 0;
    return x !== h;
  }, before);
  await page.click('[data-action="models"]');
  await page.waitForFunction(() => document.querySelector("[data-models]").hidden);
  assert.equal(await overlayInk(page), 0, "closed: the overlay is cleared");
  assert.equal(await key.isVisible(), false, "and its key");
}));

test("the rows give every model's value and error against exact as the native solve prints them", () => withPage(env, { path: LAUNCH_40.path }, async ({ page }) => {
  await openModels(page);
  for (const [key, est] of Object.entries(LAUNCH_40.models)) {
    for (const q of COLUMNS) {
      const fmt = q === "bestTheta0" ? fmtAngle : fmtMeasure;
      const value = (await page.textContent(`[data-readout="models.${key}.${q}"]`)).trim();
      const error = (await page.textContent(`[data-readout="models.${key}.${q}.error"]`)).trim();
      if (est[q] === undefined) {
        assert.equal(value, "—", `${key}.${q}: not given`);
        assert.equal(error, "", `${key}.${q}: no error`);
        continue;
      }
      assert.equal(value, fmt(est[q]), `${key}.${q}`);
      const exact = LAUNCH_40.exact[q];
      assert.equal(error, `${fmtPercent((100 * (est[q] - exact)) / exact)} %`, `${key}.${q}.error`);
    }
    const claim = await page.textContent(`[data-readout="models.${key}.claimed"]`);
    assert.match(claim, est.claimed ? /^inside its claim \(/ : /^not valid here \(outside its claim: /, `${key}: ${claim}`);
  }
  // E.g. Chudinov 2014's L: 91.37 m, +0.42 % (inside its claim: k V0² = 1, θ0 = 30°).
  assert.equal(await page.textContent('[data-readout="models.chudinov2014.l"]'), "91.37");
  assert.equal(await page.textContent('[data-readout="models.chudinov2014.l.error"]'), "+0.42 %");
  // No NaN or Infinity anywhere in the panel.
  assert.doesNotMatch(await page.textContent("[data-models]"), /NaN|Infinity|undefined/);
}));

test("closed, the panel's rows still follow the launch: its readouts equal solve()'s after a change", () => withPage(env, { path: "" }, async ({ page }) => {
  await openModels(page);
  await page.click('[data-action="models"]'); // closed again
  await page.waitForSelector("[data-models][hidden]", { state: "attached" });
  const before = await page.textContent('[data-readout="models.paper11.h"]');
  await page.fill('input[name="theta0"][type="text"]', "80");
  await page.keyboard.press("Enter");
  const want = await page.evaluate(async () => (await (await import("/widget.js")).solve({ v0: 120, theta0: 80, k: 0.000625, g: 9.81, h0: 0 })).models);
  await page.waitForFunction((h) => document.querySelector('[data-readout="models.paper11.h"]').textContent !== h, before);
  for (const [key, est] of Object.entries(want)) {
    for (const q of COLUMNS) {
      const fmt = q === "bestTheta0" ? fmtAngle : fmtMeasure;
      const value = (await page.textContent(`[data-readout="models.${key}.${q}"]`)).trim();
      assert.equal(value, est[q] === undefined ? "—" : fmt(est[q]), `${key}.${q} at θ0 = 80°, the panel closed`);
    }
  }
}));

test("'not valid here' outside a model's claim and where its formula breaks, values kept", () => withPage(env, { path: "?v0=1&k=0.00001" }, async ({ page }) => {
  await openModels(page);
  // V0√k = 0.0032: (13)'s x_as lies before its own L; it is shown, and marked.
  const cell = page.locator('[data-readout="models.chudinov2014.xAs.error"]');
  assert.equal(await cell.textContent(), "not valid here (the formula breaks)");
  assert.equal(await page.textContent('[data-readout="models.chudinov2014.xAs"]'), fmtMeasure(SLOW_CHUDINOV.xAs));
  assert.equal(await page.textContent('[data-readout="models.chudinov2014.l"]'), fmtMeasure(SLOW_CHUDINOV.l));
  // The same wording as (13)'s own cell in the results, which says why.
  assert.match(await page.textContent('[data-readout="asymptote.formula13"]'), /^not valid here \(/);
  // Words wrap, as (13)'s do: the cell is no longer a number cell.
  assert.equal(await cell.evaluate((e) => e.parentElement.classList.contains("num")), false);
  // The Figure 4 launch (V0√k = 3) is outside Chudinov 2014's claim (k V0² <= 1.5).
  await page.fill('input[name="v0"][type="text"]', "120");
  await page.fill('input[name="k"][type="text"]', "0.000625");
  await page.keyboard.press("Enter");
  await page.waitForFunction(() => /^not valid here \(outside its claim: 1–2 % for θ0 0–70°, k V0² ≤ 1.5\)$/.test(document.querySelector('[data-readout="models.chudinov2014.claimed"]').textContent));
  assert.equal(await page.textContent('[data-readout="models.chudinov2014.l"]'), "213.2");
  assert.doesNotMatch(await page.textContent("[data-models]"), /NaN|Infinity|undefined/);
}));

test("with no air the panel says there is nothing to approximate, and shows no rows, path or map", () => withPage(env, { path: "?ball=1&rho=0&g=1.62" }, async ({ page }) => {
  await page.click('[data-action="models"]');
  await page.waitForSelector("[data-models]:not([hidden])");
  await page.waitForSelector("[data-models-noair]:not([hidden])");
  for (const part of ["[data-models-table]", "[data-models-overlay]", "[data-models-map]"]) assert.equal(await page.isVisible(part), false, part);
  assert.doesNotMatch(await page.textContent("[data-models]"), /NaN|Infinity|undefined/);
}));

test("the page's solve() returns models.<name> as the native solve does", () => withPage(env, { path: "" }, async ({ page }) => {
  const r = await page.evaluate(async (p) => (await import("./widget.js")).solve(p), LAUNCH_40.params);
  assert.deepEqual(Object.keys(r.models), Object.keys(LAUNCH_40.models));
  for (const [key, est] of Object.entries(LAUNCH_40.models)) {
    assert.deepEqual(Object.keys(r.models[key]).sort(), Object.keys(est).sort(), key);
    for (const [q, v] of Object.entries(est)) {
      if (typeof v === "number") assert.ok(Math.abs(r.models[key][q] - v) <= 1e-12 * Math.abs(v), `${key}.${q}: ${r.models[key][q]} vs ${v}`);
      else assert.deepEqual(r.models[key][q], v, `${key}.${q}`);
    }
  }
  const slow = await page.evaluate(async () => (await import("./widget.js")).solve({ v0: 1, theta0: 45, k: 0.00001 }));
  assert.deepEqual(slow.models.chudinov2014.breaks, ["xAs"]);
  // With no air there is nothing to approximate: no models.
  const vacuum = await page.evaluate(async () => (await import("./widget.js")).solve({ v0: 20, theta0: 45, air: "moon" }));
  assert.equal(vacuum.model, "vacuum");
  assert.equal(vacuum.models, undefined);
}));

/**
 * Main-thread tasks (RunTask on CrRendererMain) of a Chrome trace: how many, those whose
 * thread time is over `limit` ms, and the longest by thread time and by wall time. Thread
 * time (tdur), because the machines that run these tests are shared: there a task's wall
 * time also counts the other processes' turns, which no slicing of ours can shorten.
 */
function longTasks(trace, limit) {
  const events = JSON.parse(trace.toString("utf8")).traceEvents;
  const main = new Set(events.filter((e) => e.name === "thread_name" && e.args?.name === "CrRendererMain").map((e) => `${e.pid}:${e.tid}`));
  const tasks = events.filter((e) => e.name === "RunTask" && e.ph === "X" && main.has(`${e.pid}:${e.tid}`));
  const cpu = (e) => (e.tdur ?? e.dur) / 1000;
  // What a long task did: its longest inner events on the same thread.
  const inside = (t) => events.filter((e) => e.ph === "X" && e.pid === t.pid && e.tid === t.tid && e !== t && e.ts >= t.ts && e.ts + e.dur <= t.ts + t.dur && e.dur > 1000)
    .sort((a, b) => b.dur - a.dur).slice(0, 4).map((e) => `${e.name} ${(e.dur / 1000).toFixed(1)}`).join(", ");
  return {
    count: tasks.length,
    long: tasks.filter((e) => cpu(e) > limit).map((e) => `${cpu(e).toFixed(1)} ms (${(e.dur / 1000).toFixed(1)} ms wall: ${inside(e)})`),
    top: [...tasks].sort((a, b) => cpu(b) - cpu(a)).slice(0, 3).map((e) => `${cpu(e).toFixed(1)} ms: ${inside(e) || "script"}`).join("; "),
    worst: Math.max(0, ...tasks.map(cpu)),
    wall: Math.max(0, ...tasks.map((e) => e.dur / 1000)),
  };
}

test("the map: computed in the page with no task over 16 ms, (11)'s x_as worst cell, the launch marked, a text alternative", () => withPage(env, { path: "" }, async ({ page }) => {
  await openModels(page);
  await env.browser.startTracing(page, { categories: ["devtools.timeline", "disabled-by-default-devtools.timeline"] });
  await openMap(page);
  const { count, long, worst, wall, top } = longTasks(await env.browser.stopTracing(), 16);
  console.log(`map: ${count} main-thread tasks, the longest ${worst.toFixed(1)} ms of thread time (${wall.toFixed(1)} ms of wall time); ${await page.textContent("[data-models-map-status]")} The longest: ${top}`);
  assert.ok(count > 50, `the trace has the map's slices: ${count} tasks`);
  assert.deepEqual(long, [], "tasks over 16 ms while the map was computed and drawn");
  // The default map: (11)'s x_as, as in docs/physics.md's table: 1.683 % at θ0 = 0.5°, V0√k 0.3089.
  assert.equal(await page.inputValue("[data-models-quantity]"), "xAs");
  assert.equal(await page.inputValue("[data-models-model]"), "paper11");
  const desc = await page.textContent("[data-models-map-desc]");
  assert.match(desc, /Worst where it holds: 1\.683 % at V0√k 0\.309, θ0 0\.5°/);
  assert.match(desc, /within 1 % on 97\.7 %/);
  assert.match(desc, /The current launch \(V0√k 3, θ0 45°\), in its cell: 0\.\d{3} %/);
  // Drawn: the viridis bands, and the launch's ring (ink) near its place.
  const colours = await page.evaluate(() => {
    const c = document.querySelector("[data-models-map-canvas]");
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    for (let i = 0; i < d.length; i += 4 * 13) seen.add(`${d[i]},${d[i + 1]},${d[i + 2]}`);
    return [...seen];
  });
  for (const rgb of ["253,231,37", "93,200,99", "33,144,140"]) assert.ok(colours.includes(rgb), `band ${rgb}`);
  // Chudinov 2014's L map: another drawing and text; its claim, and where it holds.
  const before = await page.evaluate(() => document.querySelector("[data-models-map-canvas]").toDataURL());
  await page.selectOption("[data-models-quantity]", "l");
  await page.selectOption("[data-models-model]", "chudinov2014");
  await page.waitForFunction(() => document.querySelector("[data-models-map-desc]").dataset.map === "chudinov2014 l");
  assert.notEqual(await page.evaluate(() => document.querySelector("[data-models-map-canvas]").toDataURL()), before);
  assert.match(await page.textContent("[data-models-map-desc]"), /^Relative error of range L by Chudinov 2014 .*Worst where it holds: 63\.69\d % at V0√k 94\.9/);
  // The model select offers only the models that give the quantity.
  assert.deepEqual(await page.locator("[data-models-model] option").evaluateAll((os) => os.map((o) => o.value)), ["paper11", "chudinov2014", "warburton2010"]);
  await page.selectOption("[data-models-quantity]", "xAs");
  assert.deepEqual(await page.locator("[data-models-model] option").evaluateAll((os) => os.map((o) => o.value)), ["paper11", "formula12", "chudinov2014"]);
  assert.doesNotMatch(await page.textContent("[data-models]"), /NaN|Infinity|undefined/);
}));

const AXE = readFileSync(createRequire(import.meta.url).resolve("axe-core/axe.min.js"), "utf8");

for (const scheme of ["light", "dark"]) {
  test(`axe-core, WCAG 2.1 AA: no violations with the models panel open, a path drawn and the map shown (${scheme})`, () => withPage(env, { context: { colorScheme: scheme }, path: "" }, async ({ page }) => {
    await openModels(page);
    await page.check('[data-models-overlay] input[value="chudinov2014"]');
    await openMap(page);
    await page.evaluate(AXE);
    const v = await page.evaluate(async () => {
      const r = await window.axe.run(document, { runOnly: { type: "tag", values: ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"] } });
      return r.violations.map((x) => `${x.id} (${x.impact}): ${x.nodes.slice(0, 3).map((n) => n.target.join(" ")).join(", ")}`);
    });
    assert.deepEqual(v, []);
  }));
}
