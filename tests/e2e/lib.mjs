// Shared helpers for the browser end-to-end tests.
//
// Environment:
//   BASE_URL  served dist/, e.g. http://127.0.0.1:8123/  (cargo xtask serve --port 8123)
//   DIST_DIR  if BASE_URL is unset, a folder to serve with a tiny built-in static
//             server (default: <repo>/dist)
//   CHROMIUM  Chromium binary (default /usr/bin/chromium). Never downloads a browser.
import assert from "node:assert/strict";
import { createServer } from "node:http";
import { readFile, stat } from "node:fs/promises";
import { extname, join, normalize, resolve, sep } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const HERE = fileURLToPath(new URL(".", import.meta.url));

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

const MIME = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".wasm": "application/wasm",
  ".json": "application/json",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".ts": "text/plain; charset=utf-8",
};

/** Minimal static file server on 127.0.0.1 (random port). Resolves to {url, close}. */
export async function serveDir(dir) {
  const root = resolve(dir);
  await stat(join(root, "index.html")); // fail early with ENOENT if there is no build
  const server = createServer(async (req, res) => {
    try {
      const path = decodeURIComponent(new URL(req.url, "http://x").pathname);
      let file = normalize(join(root, path));
      if (file !== root && !file.startsWith(root + sep)) throw new Error("outside root");
      if ((await stat(file)).isDirectory()) file = join(file, "index.html");
      const body = await readFile(file);
      res.writeHead(200, { "content-type": MIME[extname(file)] || "application/octet-stream", "cache-control": "no-store" });
      res.end(body);
    } catch {
      res.writeHead(404, { "content-type": "text/plain" });
      res.end("not found");
    }
  });
  await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
  const { port } = server.address();
  return { url: `http://127.0.0.1:${port}/`, close: () => new Promise((ok) => server.close(ok)) };
}

/**
 * Set up a browser (and, without BASE_URL, a static server) for one test file.
 * Returns {browser, baseUrl, close}.
 */
export async function setup() {
  let server = null;
  let baseUrl = process.env.BASE_URL;
  if (!baseUrl) {
    const dir = process.env.DIST_DIR || join(HERE, "..", "..", "dist");
    server = await serveDir(dir);
    baseUrl = server.url;
  }
  if (!baseUrl.endsWith("/")) baseUrl += "/";
  const browser = await launch();
  return {
    browser,
    baseUrl,
    async close() {
      await browser.close();
      if (server) await server.close();
    },
  };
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

/** Navigate to `path` (relative to BASE_URL) and wait until the first result is drawn. */
export async function gotoReady(env, page, path = "") {
  await page.goto(new URL(path, env.baseUrl).href);
  await page.waitForSelector('html[data-app="ready"]', { timeout: 20000 });
}

export const readout = (page, key) => page.locator(`[data-readout="${key}"]`).first().textContent();

/** Map of every data-readout key to its text. */
export function allReadouts(page) {
  return page.$$eval("[data-readout]", (els) => Object.fromEntries(els.map((e) => [e.dataset.readout, e.textContent])));
}

/** For each chart canvas: CSS size, backing size and whether it has more than one colour. */
export function canvasInfo(page) {
  return page.$$eval("canvas[data-chart]", (cvs) =>
    cvs.map((c) => {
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
    }),
  );
}

/** A hash of every chart canvas's pixels, keyed by chart name (to see that a chart redrew). */
export function canvasHashes(page) {
  return page.$$eval("canvas[data-chart]", (cvs) =>
    Object.fromEntries(
      cvs.map((c) => {
        const { data } = c.getContext("2d").getImageData(0, 0, c.width, c.height);
        let h = 2166136261;
        for (let i = 0; i < data.length; i += 3) h = Math.imul(h ^ data[i], 16777619);
        return [c.dataset.chart, h >>> 0];
      }),
    ),
  );
}

/** Current query parameters of the page as a plain object. */
export async function queryOf(page) {
  return Object.fromEntries(new URL(page.url()).searchParams);
}
