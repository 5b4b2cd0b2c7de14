// The first render's main-thread CPU of two builds of the page, A/B (not a test):
//   BASE_URL=http://127.0.0.1:8123/ BASE_URL_B=http://127.0.0.1:8123/main/ node tests/e2e/profile-ab.mjs [pairs]
// (serve this branch's dist/ with main's dist/ copied into it as main/, so that one server
// serves both). For each of `pairs` rounds (10 by default): a blank page, then A and B in
// turn, the order swapped every round (the second load of a pair measured about 25 ms more
// on this machine when the order was fixed). Each load as tests/e2e/bench.mjs traced() counts
// it: a fresh context at 1280 x 900, devicePixelRatio 2, traced; the thread time (tdur) of the
// renderer main threads' top-level tasks up to the mark "bench-ready" (html[data-app] set to
// ready), the trajectory's text alternative filled. Prints the medians, the first render minus
// the blank page pairwise, and the parts: trace events on the main thread by name (nested
// events of one name counted once), the top-level tasks by what they hold, and
// wasm.CompileLazy (V8 compiling a wasm function at its first call).
import { setup } from "./lib.mjs";

const env = await setup();
const other = process.env.BASE_URL_B;
if (!other) throw new Error("set BASE_URL_B to the other build's page");
const PAIRS = Number(process.argv[2] || 10);
const VIEW = { viewport: { width: 1280, height: 900 }, deviceScaleFactor: 2 };
const BLANK = `${env.baseUrl}profile-ab-blank.html`; // served by context.route(), never by dist/
const NAMES = ["EvaluateScript", "v8.evaluateModule", "ParseHTML", "UpdateLayoutTree", "Layout", "PrePaint", "Paint", "v8.wasm.compileConsume", "wasm.CompileLazy"];

function mark() {
  new MutationObserver(() => {
    if (!window.__ready && document.documentElement?.dataset.app === "ready") {
      window.__ready = true;
      performance.mark("bench-ready");
    }
  }).observe(document, { attributes: true, subtree: true, attributeFilter: ["data-app"] });
  addEventListener("load", () => setTimeout(() => {
    if (document.title === "blank") performance.mark("bench-ready");
  }));
}
const ready = () => document.title === "blank"
  ? performance.getEntriesByType("navigation")[0]?.loadEventEnd > 0
  : window.__ready && /\d/.test(document.querySelector('[data-desc="trajectory"]')?.textContent || "");

/** Thread time (ms) of the events of `list`, an event nested in one already counted skipped. */
function sum(list) {
  let ms = 0;
  let until = -Infinity;
  for (const e of list) {
    if (e.ts < until) continue;
    ms += (e.tdur ?? e.dur) / 1000;
    until = e.ts + e.dur;
  }
  return ms;
}

async function traced(url) {
  const context = await env.browser.newContext(VIEW);
  await context.route(BLANK, (r) => r.fulfill({ contentType: "text/html", body: "<!doctype html><html lang=en><title>blank</title><p>blank</p></html>" }));
  await context.addInitScript(mark);
  const page = await context.newPage();
  await env.browser.startTracing(page, { categories: ["devtools.timeline", "disabled-by-default-devtools.timeline", "blink.user_timing", "v8.wasm"] });
  await page.goto(url, { waitUntil: "domcontentloaded" });
  await page.waitForFunction(ready, null, { polling: 20, timeout: 30000 });
  const events = JSON.parse((await env.browser.stopTracing()).toString()).traceEvents;
  await context.close();
  const end = events.find((e) => e.name === "bench-ready");
  if (!end) throw new Error("the trace has no bench-ready mark");
  const mains = new Set(events.filter((e) => e.name === "thread_name" && e.args?.name === "CrRendererMain").map((e) => `${e.pid}:${e.tid}`));
  const main = events.filter((e) => e.ph === "X" && mains.has(`${e.pid}:${e.tid}`) && e.ts <= end.ts).sort((a, b) => a.ts - b.ts);
  const tasks = main.filter((e) => e.name === "RunTask");
  const parts = Object.fromEntries(NAMES.map((n) => [n, sum(main.filter((e) => e.name === n))]));
  let until = -Infinity;
  for (const t of tasks) {
    if (t.ts < until) continue;
    until = t.ts + t.dur;
    const holds = (name) => main.some((e) => e.name === name && e.ts >= t.ts && e.ts <= t.ts + t.dur);
    const kind = holds("wasm.AsyncInstantiate") || holds("wasm.SyncInstantiate") ? "task: wasm instantiated, first set()"
      : holds("v8.evaluateModule") ? "task: modules evaluated, DOM built" : "tasks: the others";
    parts[kind] = (parts[kind] || 0) + (t.tdur ?? t.dur) / 1000;
  }
  return { cpu: sum(tasks), parts };
}

const median = (a) => {
  const s = [...a].sort((x, y) => x - y);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

try {
  const runs = { blank: [], A: [], B: [] };
  const urls = { blank: BLANK, A: env.baseUrl, B: other };
  for (let i = 0; i < PAIRS; i++) {
    for (const k of i % 2 ? ["blank", "B", "A"] : ["blank", "A", "B"]) runs[k].push(await traced(urls[k]));
  }
  console.log(`A = ${env.baseUrl}, B = ${other}, ${PAIRS} rounds`);
  console.log("| main-thread CPU (median ms) | A | B |");
  console.log("|---|---:|---:|");
  console.log(`| first render | ${median(runs.A.map((r) => r.cpu)).toFixed(1)} | ${median(runs.B.map((r) => r.cpu)).toFixed(1)} |`);
  console.log(`| blank page | ${median(runs.blank.map((r) => r.cpu)).toFixed(1)} | |`);
  const minus = (k) => median(runs[k].map((r, i) => r.cpu - runs.blank[i].cpu)).toFixed(1);
  console.log(`| first render minus the blank page (pairwise) | ${minus("A")} | ${minus("B")} |`);
  const names = [...new Set([...runs.A, ...runs.B].flatMap((r) => Object.keys(r.parts)))];
  for (const n of names) {
    const m = (k) => median(runs[k].map((r) => r.parts[n] || 0)).toFixed(1);
    console.log(`| ${n} | ${m("A")} | ${m("B")} |`);
  }
} finally {
  await env.close();
}
