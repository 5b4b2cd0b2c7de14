// Browser benchmark for `cargo xtask bench [--port N]` (not part of `node --test`);
// by hand: cargo xtask serve --port 8123 & BASE_URL=http://127.0.0.1:8123/ node tests/e2e/bench.mjs
//
// Measures, in headless Chromium (1280x900 window, devicePixelRatio 2) on the served dist/,
// every figure of docs/performance.md's Browser section, medians over the runs (p90 beside them where there are many):
//   1. page load, the widget's page and a blank page of the same origin (the machine's
//      baseline), interleaved: wall time from navigation to the first complete render
//      (html[data-app] set to ready, seen by a MutationObserver, with the readouts
//      filled) or, for the blank page, to the end of its load event; the main-thread task time from CDP
//      Performance.getMetrics (TaskDuration); the cumulative layout shift
//      (PerformanceObserver 'layout-shift', Lighthouse's session windows, 1 s after ready);
//   2. the main-thread CPU of the first render from a Chromium trace: the thread time
//      (tdur) of the top-level tasks (RunTask) of the renderer main threads, from the
//      navigation to the first complete render (the task that sets the mark "bench-ready": the
//      deferred best angle after it is not counted);
//   3. on the real page, input -> rasterised for a V0 slider step and a theta0 slider
//      step: the slider moves one step and an `input` event is dispatched on it; the
//      time ends in the next requestAnimationFrame callback after the widget's (its
//      frame draws the charts), once every canvas has been read back (getImageData
//      forces the drawing to be rasterised). Reported as the wall time (it includes
//      the wait for the frame) and as the main-thread work (the input handlers plus
//      the frame);
//   4. canvas 2D calls per redraw (methods of CanvasRenderingContext2D.prototype and
//      its property sets, counted by wrappers from an init script, on a separate page
//      so that the wrappers do not slow the timed ones) for a V0 and a theta0 step,
//      and for the first render;
//   5. the wasm alone: Widget.set() on detached canvases of the page's sizes, and solve();
//   6. an animation frame of the flight (one clock step of the simulator, until the
//      overlay is rasterised).
// Prints Markdown tables and the budgets. Runs in about a minute.
import { chromium } from "playwright-core";
import { CHROMIUM_ARGS } from "./lib.mjs";

const LOADS = 7; // page loads of each kind, interleaved
const TRACES = 3; // traced loads of each kind
const PAGE_STEPS = 60; // slider steps on the real page, per slider
const COUNT_STEPS = 5; // steps counted for canvas calls, per slider
const STEPS = 60; // wasm-only updates and flight frames
const VIEW = { viewport: { width: 1280, height: 900 }, deviceScaleFactor: 2 };
const BLANK = "bench-blank.html"; // served by page.route(), never by dist/

const median = (a) => {
  const s = [...a].sort((x, y) => x - y);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
const pct = (a, p) => {
  const s = [...a].sort((x, y) => x - y);
  return s[Math.min(s.length - 1, Math.floor(p * s.length))];
};

// Installed in every page: when html[data-app] becomes "ready" (the first complete
// render), and the layout shifts, for the cumulative layout shift.
// A user-timing mark "bench-ready" there (and at the end of the blank page's load event)
// ends the traced CPU: what runs after it (the widget's deferred best angle) is not counted.
function observeShifts() {
  window.__readyAt = 0;
  new MutationObserver(() => {
    if (!window.__readyAt && document.documentElement?.dataset.app === "ready") {
      window.__readyAt = performance.now();
      performance.mark("bench-ready");
    }
  }).observe(document, { attributes: true, subtree: true, attributeFilter: ["data-app"] });
  addEventListener("load", () => setTimeout(() => {
    if (document.title === "blank") performance.mark("bench-ready");
  }));
  window.__shifts = [];
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) if (!e.hadRecentInput) window.__shifts.push([e.startTime, e.value]);
    }).observe({ type: "layout-shift", buffered: true });
  } catch {
    window.__shifts = null;
  }
}

// Installed only in the counting page: wrappers that count canvas 2D calls.
function countCanvasCalls() {
  const counter = { calls: 0, sets: 0, by: {} };
  window.__canvas = counter;
  const proto = CanvasRenderingContext2D.prototype;
  for (const name of Object.getOwnPropertyNames(proto)) {
    const d = Object.getOwnPropertyDescriptor(proto, name);
    if (name === "constructor") continue;
    if (typeof d.value === "function") {
      const f = d.value;
      proto[name] = function (...args) {
        counter.calls++;
        counter.by[name] = (counter.by[name] || 0) + 1;
        return f.apply(this, args);
      };
    } else if (d.set) {
      const set = d.set;
      Object.defineProperty(proto, name, {
        ...d,
        set(v) {
          counter.sets++;
          counter.by[`${name}=`] = (counter.by[`${name}=`] || 0) + 1;
          set.call(this, v);
        },
      });
    }
  }
}

// The cumulative layout shift as Lighthouse defines it: the largest sum over a
// session window (shifts less than 1 s apart, at most 5 s long).
const clsOf = (shifts) => {
  if (!shifts) return NaN;
  let best = 0;
  let sum = 0;
  let start = -Infinity;
  let last = -Infinity;
  for (const [t, v] of shifts) {
    if (t - last > 1000 || t - start > 5000) {
      sum = 0;
      start = t;
    }
    sum += v;
    last = t;
    best = Math.max(best, sum);
  }
  return best;
};

const widgetReady = () =>
  // the trajectory's text alternative holds this launch's numbers (the results panel's tables are built when first seen)
  window.__readyAt && /\d/.test(document.querySelector('[data-desc="trajectory"]')?.textContent || "")
    ? window.__readyAt
    : false;
const blankReady = () => performance.getEntriesByType("navigation")[0]?.loadEventEnd || false;
// Polled on a timer, not on animation frames (a page whose frames are throttled
// would never answer); the times are the page's own.
const POLL = { polling: 10, timeout: 20000 };

let url = process.env.BASE_URL;
if (!url) throw new Error("BASE_URL is not set: run `cargo xtask bench`, or serve dist/ and set it (see the top of this file)");
if (!url.endsWith("/")) url += "/";
// The e2e browser, and no throttling of pages in the background or hidden windows.
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: [
    ...CHROMIUM_ARGS,
    "--disable-background-timer-throttling",
    "--disable-renderer-backgrounding",
    "--disable-backgrounding-occluded-windows",
  ],
});
const env = { close: () => browser.close() };
const started = Date.now();

/** A fresh context (empty cache) and page, with the blank page routed. */
async function freshPage(init = []) {
  const context = await browser.newContext(VIEW);
  await context.route(url + BLANK, (route) =>
    route.fulfill({ contentType: "text/html", body: "<!doctype html><html lang=en><title>blank</title><p>blank</p></html>" }),
  );
  for (const script of [observeShifts, ...init]) await context.addInitScript(script);
  const page = await context.newPage();
  return { context, page };
}

/** One page load: wall time (ms), main-thread task time (ms, CDP), layout shift. */
async function load(blank) {
  const { context, page } = await freshPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send("Performance.enable");
  const before = await cdp.send("Performance.getMetrics");
  await page.goto(blank ? url + BLANK : url, { waitUntil: "domcontentloaded" });
  const t = await page.waitForFunction(blank ? blankReady : widgetReady, null, POLL);
  const wall = await t.jsonValue();
  const after = await cdp.send("Performance.getMetrics");
  const task = (m) => m.metrics.find((x) => x.name === "TaskDuration")?.value ?? NaN;
  await page.waitForTimeout(1000);
  const cls = clsOf(await page.evaluate(() => window.__shifts));
  await context.close();
  return { wall, task: (task(after) - task(before)) * 1000, cls };
}

/** One traced load: the main-thread CPU (ms) of the page's renderer until ready. */
async function traced(blank) {
  const { context, page } = await freshPage();
  await browser.startTracing(page, { categories: ["devtools.timeline", "disabled-by-default-devtools.timeline", "blink.user_timing"] });
  await page.goto(blank ? url + BLANK : url, { waitUntil: "domcontentloaded" });
  await page.waitForFunction(blank ? blankReady : widgetReady, null, POLL);
  const events = JSON.parse((await browser.stopTracing()).toString()).traceEvents;
  await context.close();
  // Every renderer main thread of the trace (the page's, and the initial
  // about:blank's if it had its own process), from the start of the trace (just
  // before the navigation) to the task that set the mark "bench-ready" (the first
  // complete render), that task included.
  const mark = events.find((e) => e.name === "bench-ready");
  if (!mark) throw new Error("the trace has no bench-ready mark");
  const mains = new Set(
    events.filter((e) => e.name === "thread_name" && e.args?.name === "CrRendererMain").map((e) => `${e.pid}:${e.tid}`),
  );
  const tasks = events
    .filter((e) => e.ph === "X" && e.name === "RunTask" && mains.has(`${e.pid}:${e.tid}`))
    .sort((a, b) => a.ts - b.ts);
  let cpu = 0;
  let until = -Infinity;
  for (const e of tasks) {
    if (e.ts > mark.ts) break;
    if (e.ts < until) continue; // nested in a task already counted
    cpu += (e.tdur ?? e.dur) / 1000;
    until = e.ts + e.dur;
  }
  return cpu;
}

// In the page: move `name`'s slider one step per iteration (up for the first
// half, then back down), dispatching `input`, and time it to rasterised.
async function sliderSteps(page, name, steps, count) {
  return page.evaluate(
    async ({ name, steps, count }) => {
      const slider = document.querySelector(`input[type="range"][name="${name}"]`);
      const contexts = [...document.querySelectorAll("canvas")].filter((c) => c.width > 0).map((c) => c.getContext("2d"));
      const frame = () => new Promise((r) => requestAnimationFrame(r));
      const out = { wall: [], work: [], calls: [], sets: [] };
      await frame();
      for (let i = 0; i < steps; i++) {
        let frameStart = NaN;
        requestAnimationFrame(() => {
          frameStart = performance.now();
        });
        if (i < steps / 2) slider.stepUp();
        else slider.stepDown();
        const c = window.__canvas;
        const [calls0, sets0] = c ? [c.calls, c.sets] : [0, 0];
        const t0 = performance.now();
        slider.dispatchEvent(new Event("input", { bubbles: true }));
        const handled = performance.now();
        const [t1, calls, sets] = await new Promise((resolve) =>
          requestAnimationFrame(() => {
            const counted = c ? [c.calls - calls0, c.sets - sets0] : [0, 0];
            for (const ctx of contexts) ctx.getImageData(0, 0, 1, 1);
            resolve([performance.now(), ...counted]);
          }),
        );
        out.wall.push(t1 - t0);
        out.work.push(handled - t0 + (t1 - frameStart));
        if (count) {
          out.calls.push(calls);
          out.sets.push(sets);
        }
        await frame(); // let the rest of the frame (readouts, idle work) run
      }
      return out;
    },
    { name, steps, count },
  );
}

try {
  // 1. Loads, interleaved so that both kinds see the same noise.
  const loads = { widget: [], blank: [] };
  for (let i = 0; i < LOADS; i++) {
    loads.blank.push(await load(true));
    loads.widget.push(await load(false));
  }
  // 2. Traced loads.
  const cpu = { widget: [], blank: [] };
  for (let i = 0; i < TRACES; i++) {
    cpu.blank.push(await traced(true));
    cpu.widget.push(await traced(false));
  }

  // 3. Slider steps on the real page.
  const { context: stepContext, page } = await freshPage();
  await page.goto(url);
  await page.waitForFunction(widgetReady, null, POLL);
  const steps = {
    theta0: await sliderSteps(page, "theta0", PAGE_STEPS, false),
    v0: await sliderSteps(page, "v0", PAGE_STEPS, false),
  };

  // 5. The wasm alone on detached canvases of the page's sizes, and solve().
  const wasm = await page.evaluate(async ({ STEPS }) => {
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
      canvases[s.name] = c;
    }
    const en = (await import(new URL("i18n/en.js", location.href).href)).default;
    const w = new mod.Widget(canvases, en);
    w.set_pixel_ratio(dpr);
    const base = { v0: 120, theta0: 45, k: 0.000625, g: 9.81 };
    w.set(base); // warm-up, and the sweep for (v0, k, g)
    const contexts = Object.values(canvases).map((c) => c.getContext("2d"));
    const time = (params) =>
      params.map((p) => {
        const t0 = performance.now();
        w.set(p);
        for (const ctx of contexts) ctx.getImageData(0, 0, 1, 1);
        return performance.now() - t0;
      });
    const theta = time(Array.from({ length: STEPS }, (_, i) => ({ ...base, theta0: 20 + (i % 60) })));
    const v0 = time(Array.from({ length: STEPS }, (_, i) => ({ ...base, v0: 60 + i })));
    const solve = Array.from({ length: STEPS }, (_, i) => {
      const t0 = performance.now();
      mod.solve({ ...base, theta0: 20 + (i % 60) });
      return performance.now() - t0;
    });
    w.free?.();
    return { sizes, dpr, theta, v0, solve };
  }, { STEPS });

  // 6. An animation frame of the flight: one step of its clock, until the overlay is rasterised
  // (after a first step, which loads the flight's code: js/demand.js).
  const frames = await page.evaluate(async ({ STEPS }) => {
    const step = document.querySelector('[data-action="step"]');
    const overlay = document.querySelector('canvas[data-overlay="trajectory"]')?.getContext("2d");
    const clock = document.querySelector('[data-readout="clock"]');
    if (!step || !overlay || !clock) return [];
    step.click();
    await new Promise((ok) => {
      const seen = () => (/[1-9]/.test(clock.textContent) ? ok() : setTimeout(seen, 5));
      seen();
    });
    const out = [];
    for (let i = 0; i < STEPS; i++) {
      const t0 = performance.now();
      step.click();
      overlay.getImageData(0, 0, 1, 1);
      out.push(performance.now() - t0);
    }
    return out;
  }, { STEPS });
  await stepContext.close();

  // 4. Canvas calls, on a page with the counting wrappers.
  const { context: countContext, page: countPage } = await freshPage([countCanvasCalls]);
  await countPage.goto(url);
  await countPage.waitForFunction(widgetReady, null, POLL);
  const firstRender = await countPage.evaluate(() => ({ ...window.__canvas, by: { ...window.__canvas.by } }));
  const byBefore = firstRender.by;
  const counted = {
    theta0: await sliderSteps(countPage, "theta0", COUNT_STEPS, true),
    v0: await sliderSteps(countPage, "v0", COUNT_STEPS, true),
  };
  const byAfter = await countPage.evaluate(() => ({ ...window.__canvas.by }));
  await countContext.close();
  const perStep = Object.entries(byAfter)
    .map(([name, n]) => [name, (n - (byBefore[name] || 0)) / (2 * COUNT_STEPS)])
    .filter(([name]) => name !== "getImageData" && name !== "getContext")
    .sort((a, b) => b[1] - a[1]);

  // Report.
  const ms = (x) => (Number.isFinite(x) ? x.toFixed(2) : "—");
  const col = (list, key) => list.map((r) => r[key]);
  const wallW = median(col(loads.widget, "wall"));
  const wallB = median(col(loads.blank, "wall"));
  const taskW = median(col(loads.widget, "task"));
  const taskB = median(col(loads.blank, "task"));
  const clsW = Math.max(...col(loads.widget, "cls"));
  console.log(`canvases (backing px, DPR ${wasm.dpr}): ` + wasm.sizes.map((s) => `${s.name} ${s.w}x${s.h}`).join(", "));
  console.log("");
  console.log("| browser measurement | median | p90 | samples | budget (issues 13, 21) |");
  console.log("|---|---:|---:|---:|---|");
  const row = (name, list, n, budget, unit = "ms") =>
    console.log(`| ${name} | ${ms(median(list))} ${unit} | ${ms(pct(list, 0.9))} ${unit} | ${n} | ${budget} |`);
  row("first complete render, wall (navigation → ready)", col(loads.widget, "wall"), LOADS, `≤ 2 × blank = ${ms(2 * wallB)} ms`);
  row("blank page, wall (navigation → load event end)", col(loads.blank, "wall"), LOADS, "baseline");
  row("first render, main-thread tasks (CDP TaskDuration)", col(loads.widget, "task"), LOADS, "—");
  row("blank page, main-thread tasks (CDP TaskDuration)", col(loads.blank, "task"), LOADS, "baseline");
  row("first render, main-thread CPU (trace, tdur of top-level tasks)", cpu.widget, TRACES, "—");
  row("blank page, main-thread CPU (trace)", cpu.blank, TRACES, "baseline");
  const overBlank = cpu.widget.map((c, i) => c - cpu.blank[i]); // the pairs were traced one after the other
  const cpuVerdict = median(overBlank) <= 80 ? "met" : "**missed**";
  row("first render minus the blank page, main-thread CPU (trace, pairwise)", overBlank, TRACES, `≤ 80 ms: ${cpuVerdict}`);
  row("θ0 slider step, input → rasterised, wall", steps.theta0.wall, PAGE_STEPS, "— (waits for a frame)");
  row("θ0 slider step, main-thread work (handlers + frame)", steps.theta0.work, PAGE_STEPS, "≤ 8 ms");
  row("V0 slider step, input → rasterised, wall", steps.v0.wall, PAGE_STEPS, "— (waits for a frame)");
  row("V0 slider step, main-thread work (handlers + frame)", steps.v0.work, PAGE_STEPS, "≤ 8 ms");
  row("wasm alone: Widget.set() + raster, θ0 steps (detached canvases)", wasm.theta, STEPS, "—");
  row("wasm alone: Widget.set() + raster, V0 steps (sweep recomputed)", wasm.v0, STEPS, "—");
  row("solve()", wasm.solve, STEPS, "—");
  row("animation frame of the flight (overlay)", frames, frames.length, "≤ 2 ms");
  console.log("");
  console.log(`ratios: first render / blank page, wall ${(wallW / wallB).toFixed(2)}×, main-thread tasks ${(taskW / taskB).toFixed(2)}×;` +
    ` V0 step / θ0 step (wall) ${(median(steps.v0.wall) / median(steps.theta0.wall)).toFixed(2)}×`);
  console.log(`cumulative layout shift (session windows, worst of ${LOADS} loads): ${clsW.toFixed(4)} (budget ≤ 0.02);` +
    ` per load: ${col(loads.widget, "cls").map((x) => x.toFixed(3)).join(", ")}; blank page: ${Math.max(...col(loads.blank, "cls")).toFixed(4)}`);
  console.log("");
  console.log("| canvas 2D calls | methods | property sets |");
  console.log("|---|---:|---:|");
  console.log(`| first render (all charts) | ${firstRender.calls} | ${firstRender.sets} |`);
  console.log(`| per θ0 step (median of ${COUNT_STEPS}) | ${median(counted.theta0.calls)} | ${median(counted.theta0.sets)} |`);
  console.log(`| per V0 step (median of ${COUNT_STEPS}) | ${median(counted.v0.calls)} | ${median(counted.v0.sets)} |`);
  console.log("most frequent per step (mean over both sliders): " +
    perStep.slice(0, 10).map(([name, n]) => `${name} ${n.toFixed(0)}`).join(", "));
  console.log(`(browser bench: ${((Date.now() - started) / 1000).toFixed(0)} s)`);
} finally {
  await env.close();
}
