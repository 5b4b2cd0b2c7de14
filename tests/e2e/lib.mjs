// Shared helpers for the browser end-to-end tests.
//
// Environment (both set by `cargo xtask test`, which builds and serves dist/):
//   BASE_URL  served dist/, e.g. http://127.0.0.1:8123/ (cargo xtask serve --port 8123). Required.
//   CHROMIUM  Chromium binary (default /usr/bin/chromium). Never downloads a browser.
import assert from "node:assert/strict";
import { after, before } from "node:test";
import { chromium } from "playwright-core";

export const CHROMIUM_ARGS = [
  "--headless=new",
  "--no-sandbox",
  "--disable-gpu",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
];

export function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    args: CHROMIUM_ARGS,
  });
}

const NO_BASE_URL = `BASE_URL is not set: tests/e2e runs against a served dist/. Run the suite with
  cargo xtask test
or serve dist/ yourself and point BASE_URL at it (from the repository root):
  cargo xtask serve --port 8123 &
  BASE_URL=http://127.0.0.1:8123/ node --test --test-concurrency=1 tests/e2e/*.test.mjs
(the scripts likewise, e.g. BASE_URL=http://127.0.0.1:8123/ node tests/e2e/screenshots.mjs)`;

/**
 * Launch a browser for one test file (or script), against the dist/ served at BASE_URL.
 * Returns {browser, baseUrl, close}. Throws at once if BASE_URL is unset.
 */
export async function setup() {
  let baseUrl = process.env.BASE_URL;
  if (!baseUrl) throw new Error(NO_BASE_URL);
  if (!baseUrl.endsWith("/")) baseUrl += "/";
  const browser = await launch();
  return { browser, baseUrl, close: () => browser.close() };
}

/**
 * The environment of one test file: setup() in a before() hook, close in after().
 * Returns an object that is filled in ({browser, baseUrl, close}) before the first test runs.
 */
export function useEnv() {
  const env = {};
  before(async () => {
    Object.assign(env, await setup());
  });
  after(async () => {
    await env.close?.();
  });
  return env;
}

/**
 * New context + page that records console errors, page errors, failed requests,
 * requests to other origins and dialogs. Options go to browser.newContext().
 */
export async function openPage(env, options = {}) {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 900 }, ...options });
  const page = await context.newPage();
  const origin = new URL(env.baseUrl).origin;
  const problems = { console: [], page: [], requests: [], foreign: [], dialogs: [] };
  page.on("console", (msg) => {
    if (msg.type() === "error") problems.console.push(msg.text());
  });
  page.on("pageerror", (err) => problems.page.push(String(err)));
  page.on("requestfailed", (req) => problems.requests.push(`${req.url()} ${req.failure()?.errorText}`));
  page.on("response", (res) => {
    if (res.status() >= 400) problems.requests.push(`${res.url()} HTTP ${res.status()}`);
  });
  page.on("request", (req) => {
    const u = req.url();
    if (!u.startsWith("data:") && !u.startsWith("blob:") && new URL(u).origin !== origin) problems.foreign.push(u);
  });
  page.on("dialog", async (d) => {
    problems.dialogs.push(`${d.type()}: ${d.message()}`);
    await d.dismiss().catch(() => {});
  });
  return {
    context,
    page,
    problems,
    /** Assert that nothing went wrong on the page so far. */
    assertClean() {
      assert.deepEqual(problems.page, [], "page errors");
      assert.deepEqual(problems.console, [], "console errors");
      assert.deepEqual(problems.requests, [], "failed requests");
      assert.deepEqual(problems.foreign, [], "requests to other origins");
      assert.deepEqual(problems.dialogs, [], "dialogs");
    },
    close: () => context.close(),
  };
}

/**
 * Navigate to `path` (relative to BASE_URL) and wait until the first result is drawn and
 * what it deferred (the best angle, the charts that need the sweep: [data-deferred]) is in,
 * and the results panel's tables are built (built()).
 */
export async function gotoReady(env, page, path = "") {
  await gotoFirstView(env, page, path);
  await built(page);
}

/** gotoReady() without built(): the page as its first view leaves it. */
export async function gotoFirstView(env, page, path = "") {
  await page.goto(new URL(path, env.baseUrl).href);
  await page.waitForSelector('html[data-app="ready"]', { timeout: 20000 });
  await page.waitForFunction(() => !document.querySelector(".pw[data-deferred]"), null, { timeout: 20000 });
}

/** Wait until no widget on the page still owes what its first drawing deferred (js/instance.js settle()), then built(). */
export const settled = async (page) => {
  await page.waitForFunction(() => !document.querySelector(".pw[data-deferred]"), null, { timeout: 20000 });
  await built(page);
};

/**
 * What a widget builds when it first nears the screen, built now: the results panel's tables
 * (js/when-used.js wireResults; the event `projectile-build-all` asks every widget for them).
 */
export async function built(page) {
  const pending = await page.evaluate(() => {
    const some = document.querySelector(".pw [data-results][data-pending]") !== null;
    if (some) document.dispatchEvent(new Event("projectile-build-all"));
    return some;
  });
  if (pending) await page.waitForFunction(() => !document.querySelector(".pw [data-results][data-pending]"), null, { timeout: 20000 });
}

/**
 * Run `fn(s)` on a fresh page, s = openPage(env, options.context) = {context, page, problems}.
 * Options:
 *   context  options for browser.newContext() (viewport, colorScheme, deviceScaleFactor, …)
 *   before   async (s) => …, run before navigating (page.route() stubs, init scripts, permissions)
 *   path     if given (even ""), gotoReady(env, page, path) before fn; omit it to navigate in fn
 *   clean    false to skip s.assertClean() after fn (tests that expect errors check s.problems)
 * The context is always closed.
 */
export async function withPage(env, options, fn) {
  const { context, before: prepare, path, clean = true } = options;
  const s = await openPage(env, context);
  try {
    if (prepare) await prepare(s);
    if (path !== undefined) await gotoReady(env, s.page, path);
    const result = await fn(s);
    if (clean) s.assertClean();
    return result;
  } finally {
    await s.close();
  }
}

export const readout = async (page, key) => {
  await built(page);
  return page.locator(`[data-readout="${key}"]`).first().textContent();
};

/** Map of every data-readout key to its text. */
export async function allReadouts(page) {
  await built(page);
  return page.$$eval("[data-readout]", (els) => Object.fromEntries(els.map((e) => [e.dataset.readout, e.textContent])));
}

/**
 * For each chart canvas: CSS size, backing size and whether it has more than one colour.
 * Charts off screen are drawn first (the page draws only what is seen: js/lazy.js).
 */
export function canvasInfo(page) {
  return page.$$eval("canvas[data-chart]", (cvs) => {
    document.dispatchEvent(new Event("projectile-draw-all"));
    return cvs.map((c) => {
      const r = c.getBoundingClientRect();
      let colours = 0;
      try {
        const ctx = c.getContext("2d");
        const { data } = ctx.getImageData(0, 0, c.width, c.height);
        const seen = new Set();
        for (let i = 0; i < data.length && seen.size < 50; i += 4 * 7) {
          seen.add((data[i] << 24) | (data[i + 1] << 16) | (data[i + 2] << 8) | data[i + 3]);
        }
        colours = seen.size;
      } catch {
        colours = -1;
      }
      return { chart: c.dataset.chart, cssWidth: r.width, cssHeight: r.height, width: c.width, height: c.height, colours };
    });
  });
}

/** A hash of every chart canvas's pixels, keyed by chart name (to see that a chart redrew). */
export function canvasHashes(page) {
  return page.$$eval("canvas[data-chart]", (cvs) => {
    document.dispatchEvent(new Event("projectile-draw-all")); // charts off screen too
    return Object.fromEntries(
      cvs.map((c) => {
        const { data } = c.getContext("2d").getImageData(0, 0, c.width, c.height);
        let h = 2166136261;
        for (let i = 0; i < data.length; i += 3) h = Math.imul(h ^ data[i], 16777619);
        return [c.dataset.chart, h >>> 0];
      }),
    );
  });
}

/** Current query parameters of the page as a plain object. */
export async function queryOf(page) {
  return Object.fromEntries(new URL(page.url()).searchParams);
}
