// Where the first render's time goes (not a test), against a served dist/:
//   cargo xtask serve --port 8123 &
//   BASE_URL=http://127.0.0.1:8123/ node tests/e2e/profile-load.mjs
// Records a Chromium trace of one page load at devicePixelRatio 2 and sums the
// main thread's top-level events by name, up to the moment the trajectory's text alternative
// holds the launch's numbers (the first view's readouts are filled then).
import { setup } from "./lib.mjs";

const env = await setup();
try {
  const page = await env.browser.newPage({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 2 });
  await env.browser.startTracing(page, { categories: ["devtools.timeline", "v8.execute", "disabled-by-default-devtools.timeline"] });
  await page.goto(env.baseUrl, { waitUntil: "commit" });
  const ready = await page.waitForFunction(
    () => (/\d/.test(document.querySelector('[data-desc="trajectory"]')?.textContent || "") ? performance.now() : false),
    null,
    { polling: "raf" },
  );
  const readyMs = await ready.jsonValue();
  const trace = JSON.parse((await env.browser.stopTracing()).toString());
  const events = trace.traceEvents;
  const nav = events.find((e) => e.name === "navigationStart" || e.name === "NavigationTimingInfo") || events.find((e) => e.name === "TracingStartedInBrowser");
  const main = events.find((e) => e.name === "thread_name" && e.args?.name === "CrRendererMain");
  const t0 = events.filter((e) => e.name === "navigationStart").map((e) => e.ts).sort((a, b) => b - a)[0] ?? nav.ts;
  const sums = new Map();
  for (const e of events) {
    if (e.ph !== "X" || !e.dur || (main && e.pid !== main.pid) || (main && e.tid !== main.tid)) continue;
    if (e.ts < t0 || e.ts > t0 + readyMs * 1000) continue;
    // Top-level tasks only, by their first child's kind: count the named phases.
    if (["RunTask", "ThreadControllerImpl::RunTask"].includes(e.name)) continue;
    sums.set(e.name, (sums.get(e.name) || 0) + e.dur / 1000);
  }
  console.log(`first complete render: ${readyMs.toFixed(0)} ms after navigation start`);
  console.log("| main-thread event (nested events overlap) | ms |");
  console.log("|---|---:|");
  for (const [name, ms] of [...sums].sort((a, b) => b[1] - a[1]).slice(0, 14)) {
    console.log(`| ${name} | ${ms.toFixed(1)} |`);
  }
} finally {
  await env.close();
}
