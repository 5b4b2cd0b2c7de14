// Lighthouse (pinned in ./package.json) over the served page, for `cargo xtask bench`
// (the last step of its browser part); by hand:
//   cargo xtask serve --port 8123 &
//   (cd tests/lighthouse && npm ci --ignore-scripts) && BASE_URL=http://127.0.0.1:8123/ node tests/lighthouse/lighthouse.mjs
//
// Lighthouse's defaults: the mobile form factor (Moto G Power, 412 x 823 at DPR 1.75),
// simulated throttling (150 ms RTT, 1.6 Mbit/s, CPU slowed 4x), the four categories.
// Chromium is the system one (CHROMIUM, default /usr/bin/chromium), headless, with
// background networking off: the machine has no internet, and an update or sync
// request would only wait. LIGHTHOUSE_RUNS runs (default 3) in a row; prints each
// run's scores and, for the run with the median performance score, the metrics and
// the audits that lost points. The reports (JSON and HTML) of every run go to
// LIGHTHOUSE_OUT (default target/lighthouse/).
import { spawnSync } from "node:child_process";
import { mkdirSync, readFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const BASE_URL = process.env.BASE_URL;
if (!BASE_URL) {
  console.error("BASE_URL is not set: serve dist/ (cargo xtask serve --port 8123) and set BASE_URL=http://127.0.0.1:8123/");
  process.exit(2);
}
const CHROMIUM = process.env.CHROMIUM || "/usr/bin/chromium";
const RUNS = Math.max(1, Number(process.env.LIGHTHOUSE_RUNS || 3));
const OUT = resolve(process.env.LIGHTHOUSE_OUT || join(here, "../../target/lighthouse"));
const CLI = join(here, "node_modules/lighthouse/cli/index.js");
const CHROME_FLAGS = [
  "--headless=new",
  "--no-sandbox",
  "--disable-gpu",
  "--disable-background-networking",
  "--disable-component-update",
  "--no-first-run",
  "--disable-sync",
].join(" ");
const CATEGORIES = ["performance", "accessibility", "best-practices", "seo"];
const METRICS = [
  ["first-contentful-paint", "FCP"],
  ["largest-contentful-paint", "LCP"],
  ["total-blocking-time", "TBT"],
  ["cumulative-layout-shift", "CLS"],
  ["speed-index", "Speed Index"],
  ["interactive", "TTI"],
];

mkdirSync(OUT, { recursive: true });
const reports = [];
for (let run = 1; run <= RUNS; run++) {
  const base = join(OUT, `run-${run}`);
  const args = [
    CLI,
    BASE_URL,
    "--quiet",
    "--output=json",
    "--output=html",
    `--output-path=${base}`,
    `--chrome-flags=${CHROME_FLAGS}`,
  ];
  const t0 = Date.now();
  const r = spawnSync(process.execPath, args, {
    env: { ...process.env, CHROME_PATH: CHROMIUM },
    stdio: ["ignore", "inherit", "inherit"],
  });
  if (r.status !== 0) {
    console.error(`lighthouse run ${run} failed (exit ${r.status}${r.signal ? `, ${r.signal}` : ""})`);
    process.exit(1);
  }
  const lhr = JSON.parse(readFileSync(`${base}.report.json`, "utf8"));
  if (lhr.runtimeError) {
    console.error(`lighthouse run ${run}: ${lhr.runtimeError.code}: ${lhr.runtimeError.message}`);
    process.exit(1);
  }
  reports.push(lhr);
  const scores = CATEGORIES.map((c) => `${c} ${fmtScore(lhr.categories[c]?.score)}`).join(", ");
  console.log(`lighthouse run ${run}/${RUNS} (${((Date.now() - t0) / 1000).toFixed(0)} s): ${scores}`);
}

function fmtScore(s) {
  return s == null ? "n/a" : s.toFixed(2);
}

const median = (a) => {
  const s = [...a].sort((x, y) => x - y);
  return s[(s.length - 1) >> 1];
};
const byPerf = [...reports].sort((a, b) => a.categories.performance.score - b.categories.performance.score);
const mid = byPerf[(byPerf.length - 1) >> 1];
const first = reports[0];

console.log(`\n## Lighthouse ${first.lighthouseVersion} (${first.configSettings.formFactor}, ${first.configSettings.throttlingMethod} throttling, CPU × ${first.configSettings.throttling.cpuSlowdownMultiplier}) on ${BASE_URL}`);
console.log(`${first.environment?.hostUserAgent || first.userAgent}; benchmarkIndex ${reports.map((r) => r.environment?.benchmarkIndex).join(", ")}`);
console.log("\n| category | " + reports.map((_, i) => `run ${i + 1}`).join(" | ") + " | median |");
console.log("|---|" + reports.map(() => "---:|").join("") + "---:|");
for (const c of CATEGORIES) {
  const v = reports.map((r) => r.categories[c]?.score ?? NaN);
  console.log(`| ${c} | ${v.map(fmtScore).join(" | ")} | ${fmtScore(median(v))} |`);
}
console.log("\n| metric | " + reports.map((_, i) => `run ${i + 1}`).join(" | ") + " | median |");
console.log("|---|" + reports.map(() => "---:|").join("") + "---:|");
for (const [id, name] of METRICS) {
  const v = reports.map((r) => r.audits[id]?.numericValue ?? NaN);
  const unit = id === "cumulative-layout-shift" ? (x) => x.toFixed(3) : (x) => `${Math.round(x)} ms`;
  console.log(`| ${name} | ${v.map(unit).join(" | ")} | ${unit(median(v))} |`);
}

// The audits that lost points in the median run, weighted ones first; then the
// opportunities and diagnostics that Lighthouse reports with savings or a value.
const weights = Object.fromEntries(
  Object.values(mid.categories).flatMap((c) => c.auditRefs.map((ref) => [ref.id, [c.id, ref.weight]])),
);
const lost = Object.values(mid.audits)
  .filter((a) => a.score !== null && a.score < 1 && !["notApplicable", "manual", "informative"].includes(a.scoreDisplayMode))
  .map((a) => ({ a, cat: weights[a.id]?.[0] ?? "-", weight: weights[a.id]?.[1] ?? 0 }))
  .sort((x, y) => y.weight - x.weight || x.a.score - y.a.score);
console.log(`\nAudits below 1 in the median run (performance ${fmtScore(mid.categories.performance.score)}):`);
for (const { a, cat, weight } of lost) {
  const savings = a.details?.overallSavingsMs ? `, saves ≈ ${Math.round(a.details.overallSavingsMs)} ms` : "";
  const bytes = a.details?.overallSavingsBytes ? `, ${Math.round(a.details.overallSavingsBytes / 1024)} KiB` : "";
  console.log(`  ${a.id} [${cat}${weight ? `, weight ${weight}` : ""}]: score ${a.score.toFixed(2)}${a.displayValue ? `, ${a.displayValue}` : ""}${savings}${bytes}`);
}
const informative = Object.values(mid.audits).filter(
  (a) => a.scoreDisplayMode === "informative" && a.displayValue && weights[a.id]?.[0] === "performance",
);
console.log("Diagnostics (informative):");
for (const a of informative) console.log(`  ${a.id}: ${a.displayValue}`);
const breakdown = mid.audits["mainthread-work-breakdown"]?.details?.items ?? [];
if (breakdown.length) {
  console.log("Main-thread work (simulated, CPU × 4): " + breakdown.map((i) => `${i.groupLabel} ${Math.round(i.duration)} ms`).join(", "));
}
const tasks = mid.audits["long-tasks"]?.details?.items ?? [];
if (tasks.length) {
  console.log("Long tasks: " + tasks.slice(0, 5).map((t) => `${Math.round(t.duration)} ms at ${Math.round(t.startTime)} ms (${t.url?.replace(BASE_URL, "") || "?"})`).join("; "));
}
// Lighthouse 12.2.3's trace engine predates this Chromium: audits that need the
// trace's screenshots (layout-shifts, render-blocking-resources, the LCP element)
// fail with "Cannot read properties of undefined (reading 'frame_sequence')". The
// scores do not use them (weight 0); they are listed so that their absence is seen.
const errored = Object.values(mid.audits).filter((a) => a.scoreDisplayMode === "error");
if (errored.length) {
  const messages = [...new Set(errored.map((a) => a.errorMessage.replace(/^.*exception: /, "")))];
  console.log(`Audits that could not run (${errored.length}): ${errored.map((a) => a.id).join(", ")}: ${messages.join("; ")}`);
}
const warnings = [...new Set(reports.flatMap((r) => r.runWarnings))];
for (const w of warnings) console.log(`warning: ${w}`);
console.log(`Reports: ${OUT}/run-N.report.{json,html}`);
