// Browser benchmark for `cargo xtask bench` (not part of `node --test`).
//
// Measures, in headless Chromium on the served dist/:
//   1. navigation -> first complete render (all four charts drawn and the
//      readouts filled), median of RUNS page loads;
//   2. one full update (recompute + redraw all four charts) at
//      devicePixelRatio 2 on canvases of the page's size, over STEPS slider
//      steps, separately for theta0 steps and for v0 steps: median and p90;
//   3. solve(): median.
// Prints a Markdown table and the budgets from issue 5.
import { setup } from "./lib.mjs";

const RUNS = 7;
const STEPS = 120;

const median = (a) => {
  const s = [...a].sort((x, y) => x - y);
  return s[Math.floor(s.length / 2)];
};
const pct = (a, p) => {
  const s = [...a].sort((x, y) => x - y);
  return s[Math.min(s.length - 1, Math.floor(p * s.length))];
};

const env = await setup();
const { browser, baseUrl: url } = env;
try {
  // 1. First complete render.
  const loads = [];
  for (let i = 0; i < RUNS; i++) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 2 });
    await page.goto(url, { waitUntil: "commit" });
    const t = await page.waitForFunction(
      () => {
        const el = document.querySelector('[data-readout="asymptote.analytic"]');
        const drawn = [...document.querySelectorAll("canvas[data-chart]")].every((c) => c.width > 0);
        return el && /\d/.test(el.textContent) && drawn ? performance.now() : false;
      },
      null,
      { polling: "raf", timeout: 20000 },
    );
    loads.push(await t.jsonValue());
    await page.close();
  }

  // 2 and 3. Updates and solve(), driving the wasm directly on canvases
  // sized like the page's (CSS size x 2).
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 2 });
  await page.goto(url);
  await page.waitForFunction(() => /\d/.test(document.querySelector('[data-readout="asymptote.analytic"]')?.textContent || ""));
  const result = await page.evaluate(async ({ STEPS }) => {
    const mod = await import(new URL("pkg/projectile_widget.js", location.href).href);
    await mod.default();
    const dpr = window.devicePixelRatio;
    const sizes = [...document.querySelectorAll("canvas[data-chart]")].map((c) => {
      const r = c.getBoundingClientRect();
      return { name: c.dataset.chart, w: Math.round(r.width * dpr), h: Math.round(r.height * dpr) };
    });
    const canvases = {};
    for (const s of sizes) {
      const c = document.createElement("canvas");
      c.width = s.w;
      c.height = s.h;
      document.body.append(c);
      canvases[s.name] = c;
    }
    const en = (await import(new URL("i18n/en.js", location.href).href)).default;
    const w = new mod.Widget(canvases, en);
    w.set_pixel_ratio(dpr);
    const base = { v0: 120, theta0: 45, k: 0.000625, g: 9.81 };
    w.set(base); // warm-up, and the sweep for (v0, k, g)
    // Reading one pixel back from each canvas forces the drawing to be
    // rasterised, so the time includes painting, not only issuing commands.
    const contexts = Object.values(canvases).map((c) => c.getContext("2d"));
    const time = (params) => {
      const out = [];
      for (const p of params) {
        const t0 = performance.now();
        w.set(p);
        for (const ctx of contexts) ctx.getImageData(0, 0, 1, 1);
        out.push(performance.now() - t0);
      }
      return out;
    };
    const theta = time(Array.from({ length: STEPS }, (_, i) => ({ ...base, theta0: 20 + (i % 60) })));
    const v0 = time(Array.from({ length: STEPS }, (_, i) => ({ ...base, v0: 60 + i })));
    const solve = [];
    for (let i = 0; i < STEPS; i++) {
      const t0 = performance.now();
      mod.solve({ ...base, theta0: 20 + (i % 60) });
      solve.push(performance.now() - t0);
    }
    return { sizes, dpr, theta, v0, solve };
  }, { STEPS });
  // 4. An animation frame of the flight in motion, on the real page: one step of the
  // clock (what each requestAnimationFrame does), timed until the overlay is rasterised.
  const frames = await page.evaluate(async ({ STEPS }) => {
    const step = document.querySelector('[data-action="step"]');
    const overlay = document.querySelector('canvas[data-overlay="trajectory"]').getContext("2d");
    const out = [];
    for (let i = 0; i < STEPS; i++) {
      const t0 = performance.now();
      step.click();
      overlay.getImageData(0, 0, 1, 1);
      out.push(performance.now() - t0);
    }
    return out;
  }, { STEPS });
  result.frames = frames;
  await page.close();

  const rows = [
    ["first complete render after navigation", median(loads), pct(loads, 0.9), RUNS, "≤ 300 ms"],
    ["full update, theta0 steps (DPR 2)", median(result.theta), pct(result.theta, 0.9), STEPS, "≤ 8 ms"],
    ["full update, v0 steps (DPR 2)", median(result.v0), pct(result.v0, 0.9), STEPS, "≤ 8 ms"],
    ["solve()", median(result.solve), pct(result.solve, 0.9), STEPS, "—"],
    ["animation frame of the flight (DPR 2, overlay)", median(result.frames), pct(result.frames, 0.9), STEPS, "≤ 2 ms"],
  ];
  console.log(`canvases (backing px, DPR ${result.dpr}): ` + result.sizes.map((s) => `${s.name} ${s.w}x${s.h}`).join(", "));
  console.log("");
  console.log("| browser measurement | median, ms | p90, ms | samples | budget |");
  console.log("|---|---:|---:|---:|---|");
  for (const [name, med, p90, n, budget] of rows) {
    console.log(`| ${name} | ${med.toFixed(2)} | ${p90.toFixed(2)} | ${n} | ${budget} |`);
  }
} finally {
  await env.close();
}
