// Fault injection: a wasm trap inside a draw, one that keeps
// coming back, a canvas context lost and restored, a solve slower than a frame, a module
// that cannot load or never arrives, and a getter or onChange that re-enters set(). In
// each the page stays usable and says what happened, in the catalog's words.
//
// dist/ is built without the cargo feature `test-hooks` (its Widget::panic_next_draw is for
// tests/web.rs), so the faults come from outside the wasm: a real trap is raised mid-draw
// by a canvas method that calls a one-instruction wasm module (`unreachable`), which is
// what a Rust panic is in wasm; the trap unwinds through the widget's wasm frames and
// leaves its Widget borrowed, as a panic would. The slow solve wraps the real glue
// (page.route, as stub.mjs does).
import { test } from "node:test";
import assert from "node:assert/strict";
import { copyFileSync, mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { built, canvasHashes, readout, useEnv, withPage } from "./lib.mjs";
import en from "../../www/i18n/en.js";
import { MAX_RESTARTS } from "../../www/js/wasm.js";

const env = useEnv();
const DIST = fileURLToPath(new URL("../../dist/", import.meta.url));

/**
 * An init script: `window.__pwTrap = n` makes the next n fill() calls on the `chart`
 * canvas (any chart's for "*") trap (WebAssembly.RuntimeError: unreachable, from a real wasm `unreachable`);
 * Infinity traps every time. `window.__pwTraps` counts the traps raised.
 */
function trapInDraw(chart) {
  const bytes = new Uint8Array([
    0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00, // \0asm, version 1
    0x01, 0x04, 0x01, 0x60, 0x00, 0x00, // type 0: () -> ()
    0x03, 0x02, 0x01, 0x00, // one function of type 0
    0x07, 0x08, 0x01, 0x04, 0x74, 0x72, 0x61, 0x70, 0x00, 0x00, // export "trap"
    0x0a, 0x05, 0x01, 0x03, 0x00, 0x00, 0x0b, // body: unreachable, end
  ]);
  const trap = new WebAssembly.Instance(new WebAssembly.Module(bytes)).exports.trap;
  window.__pwTrap = 0;
  window.__pwTraps = 0;
  // fill(): the charts' backend (chart::batch) paints filled shapes, the background first,
  // as one path per paint, from inside the draw.
  const fill = CanvasRenderingContext2D.prototype.fill;
  CanvasRenderingContext2D.prototype.fill = function (...args) {
    if (window.__pwTrap > 0 && this.canvas.dataset.chart && (chart === "*" || this.canvas.dataset.chart === chart)) {
      window.__pwTrap -= 1;
      window.__pwTraps += 1;
      trap();
    }
    return fill.apply(this, args);
  };
}

/** x_as by (11) for a launch, as the readout prints it (from the page's own solve()). */
const xas = (page, params) => page.evaluate(async (p) => {
  const { solve } = await import("./widget.js");
  return (await solve({ k: 0.000625, theta0: 45, ...p })).asymptote.analytic.toFixed(1);
}, params);

/** Wait until the x_as readout shows `x`. */
const readoutIs = (page, x) => page.waitForFunction((v) => document.querySelector('[data-readout="asymptote.analytic"]').textContent === v, x);

const NEVER_SHOWN = /unreachable|recursive use|RuntimeError|panicked/i;

test("a wasm trap inside a draw: the page restarts the wasm, says so, keeps the last valid launch and draws the next change", () => withPage(env, {
  before: ({ page }) => page.addInitScript(trapInDraw, "trajectory"),
  path: "",
}, async ({ page }) => {
  const before = await canvasHashes(page);
  await page.evaluate(() => {
    window.__pwTrap = 1;
  });
  await page.fill("input[type=text][name=v0]", "80");
  const alert = page.locator('.pw [data-alert][role="alert"]');
  await page.waitForFunction((t) => document.querySelector(".pw [data-alert]").textContent.includes(t), en["alert.restarted"]);
  assert.equal(await page.evaluate(() => window.__pwTraps), 1);
  assert.doesNotMatch(await page.innerText("body"), NEVER_SHOWN);
  // The launch that trapped is not kept: the last valid one is drawn again, by the fresh instance.
  await page.waitForFunction(() => document.querySelector('[data-readout="asymptote.analytic"]').textContent === "293.9");
  assert.equal(await page.inputValue("input[type=text][name=v0]"), "120");
  assert.deepEqual(await canvasHashes(page), before, "the fresh instance redrew the last valid launch");
  // The next change is computed and drawn (no "recursive use" from the trapped Widget).
  await page.fill("input[type=text][name=v0]", "100");
  await readoutIs(page, await xas(page, { v0: 100 }));
  const after = await canvasHashes(page);
  for (const [chart, h] of Object.entries(after)) {
    if (chart !== "approximation") assert.notEqual(h, before[chart], `${chart} redrew`); // f(θ) does not depend on V0
  }
  assert.match(await alert.textContent(), /restarted/);
  assert.doesNotMatch(await page.innerText("body"), NEVER_SHOWN);
  // The URL follows the new launch, and the probe, the kept flights and the table still answer.
  await page.waitForFunction(() => new URLSearchParams(location.search).get("v0") === "100");
}));

test("a trap restarts every widget on the page together: both keep their launch and their kept flights, both draw the next change", () => withPage(env, {
  // A window that holds both widgets whole: charts off screen are not drawn (js/lazy.js), and
  // A's next drawing must happen to trap
  context: { viewport: { width: 1280, height: 6000 } },
  before: ({ page }) => page.addInitScript(trapInDraw, "*"),
}, async ({ page }) => {
  await page.goto(new URL("examples/two-widgets.html", env.baseUrl).href);
  await page.waitForFunction(() => document.querySelectorAll('.pw[data-state="ready"]').length === 2, null, { timeout: 20000 });
  const b = page.locator("#widget-b");
  await b.locator('[data-action="keep"]').click();
  await b.locator("[data-kept] li").first().waitFor();
  const keptB = await b.locator("[data-kept]").innerText();
  const bReadout = await b.locator('[data-readout="asymptote.analytic"]').textContent();
  const a = page.locator("#widget-a");
  await page.evaluate(() => {
    window.__pwTrap = 1;
  });
  // Widget A traps (the first chart it draws); both widgets lose their Widget and get a fresh one.
  await a.locator("input[type=text][name=theta0]").fill("30");
  for (const w of [a, b]) {
    await w.locator("[data-alert]").filter({ hasText: en["alert.restarted"] }).waitFor();
  }
  assert.equal(await a.locator("input[type=text][name=theta0]").inputValue(), "45");
  assert.equal(await b.locator('[data-readout="asymptote.analytic"]').textContent(), bReadout);
  assert.equal(await b.locator("[data-kept]").innerText(), keptB, "B's kept flight was kept again");
  assert.doesNotMatch(await page.innerText("body"), NEVER_SHOWN);
  // Each draws its next change.
  const bBefore = await b.locator('canvas[data-chart="trajectory"]').screenshot();
  await b.locator("input[type=text][name=v0]").fill("60");
  await a.locator("input[type=text][name=theta0]").fill("30");
  await page.waitForFunction((was) => {
    const [ra, rb] = ["#widget-a", "#widget-b"].map((id) => document.querySelector(`${id} [data-readout="asymptote.analytic"]`).textContent);
    return ra !== "293.9" && rb !== was;
  }, bReadout);
  assert.notDeepEqual(await b.locator('canvas[data-chart="trajectory"]').screenshot(), bBefore);
  assert.notEqual(await b.locator('[data-readout="asymptote.analytic"]').textContent(), bReadout);
  assert.equal(await page.evaluate(() => window.__pwTraps), 1);
}));

test(`a trap that comes back every time: after ${MAX_RESTARTS} restarts the page stops, says so and disables the controls`, () => withPage(env, {
  before: ({ page }) => page.addInitScript(trapInDraw, "trajectory"),
  path: "",
}, async ({ page }) => {
  await page.evaluate(() => {
    window.__pwTrap = Infinity;
  });
  await page.fill("input[type=text][name=v0]", "80");
  await page.waitForFunction((t) => document.querySelector(".pw [data-alert]").textContent.includes(t), en["alert.restart_failed.title"], { timeout: 20000 });
  assert.equal(await page.isDisabled("input[type=range][name=v0]"), true);
  // The first trap, then one per restart (the last valid launch traps again): bounded.
  assert.equal(await page.evaluate(() => window.__pwTraps), MAX_RESTARTS + 1);
  assert.doesNotMatch(await page.innerText("body"), NEVER_SHOWN);
  await page.waitForTimeout(500);
  assert.equal(await page.evaluate(() => window.__pwTraps), MAX_RESTARTS + 1, "no more restarts");
}));

test("the offline single file recovers from a trap too (a fresh copy of its inlined glue, no request)", () => withPage(env, {
  clean: false, // file:// pages: only the console and page errors are checked
  context: { offline: true },
  before: ({ page }) => page.addInitScript(trapInDraw, "trajectory"),
}, async ({ page, problems }) => {
  const dir = mkdtempSync(join(tmpdir(), "pw-offline-"));
  copyFileSync(join(DIST, "projectile-widget.html"), join(dir, "projectile-widget.html"));
  await page.goto(pathToFileURL(join(dir, "projectile-widget.html")).href);
  await page.waitForSelector('html[data-app="ready"]', { timeout: 20000 });
  await built(page); // the results panel's tables, read below
  await page.evaluate(() => {
    window.__pwTrap = 1;
  });
  await page.fill("input[type=text][name=v0]", "80");
  await page.waitForFunction((t) => document.querySelector(".pw [data-alert]").textContent.includes(t), en["alert.restarted"]);
  await page.fill("input[type=text][name=v0]", "100");
  await page.waitForFunction(() => document.querySelector('[data-readout="asymptote.analytic"]').textContent !== "293.9");
  assert.equal(await page.inputValue("input[type=range][name=v0]"), "100");
  assert.doesNotMatch(await page.innerText("body"), NEVER_SHOWN);
  assert.deepEqual(problems.console, [], "no CSP refusal");
  assert.deepEqual(problems.page, []);
}));

test("a canvas context lost and restored: the page says so, then redraws the blank canvas", () => withPage(env, { path: "" }, async ({ page }) => {
  const before = await canvasHashes(page);
  await page.evaluate(() => {
    const c = document.querySelector('canvas[data-chart="trajectory"]');
    c.dispatchEvent(new Event("contextlost", { cancelable: true }));
  });
  const alert = page.locator('.pw [data-alert][role="alert"]');
  await alert.filter({ hasText: en["alert.context_lost"] }).waitFor();
  // Restored: the browser hands back a blank backing store.
  await page.evaluate(() => {
    const c = document.querySelector('canvas[data-chart="trajectory"]');
    c.getContext("2d").clearRect(0, 0, c.width, c.height);
    c.dispatchEvent(new Event("contextrestored"));
  });
  await page.waitForFunction(() => document.querySelector(".pw [data-alert]").hidden);
  assert.deepEqual(await canvasHashes(page), before, "every chart as it was");
  // And the widget goes on.
  await page.fill("input[type=text][name=v0]", "100");
  await readoutIs(page, await xas(page, { v0: 100 }));
}));

/** The real glue, with every Widget.set() busy for `ms` first (a slow device, a slow launch). */
const slowGlue = (ms) => `
import init, * as glue from "./projectile_widget.js?real";
export * from "./projectile_widget.js?real";
export default init;
const set = glue.Widget.prototype.set;
globalThis.__pwSets = 0;
glue.Widget.prototype.set = function (p) {
  globalThis.__pwSets += 1;
  const end = performance.now() + ${ms};
  while (performance.now() < end);
  return set.call(this, p);
};
`;

test("a solve slower than a frame: input stays live, the last value is drawn, and the page says it is slow", () => withPage(env, {
  before: ({ page }) => page.route((url) => url.pathname.endsWith("/pkg/projectile_widget.js") && !url.search, (route) =>
    route.fulfill({ status: 200, contentType: "text/javascript", body: slowGlue(50) })),
  path: "",
}, async ({ page }) => {
  await page.focus("input[type=range][name=theta0]");
  const presses = 12; // of 0.5° each (the theta0 slider's step)
  for (let i = 0; i < presses; i++) await page.keyboard.press("ArrowRight");
  // Every key press reaches the field (input is handled between the frames that solve).
  await page.waitForFunction((v) => document.querySelector("input[type=text][name=theta0]").value === v, String(45 + presses / 2));
  const expected = await page.evaluate(async () => {
    const { solve } = await import("./widget.js");
    const r = await solve({ v0: 120, theta0: 51, k: 0.000625, g: 9.81 });
    return r.asymptote.analytic.toFixed(1);
  });
  await page.waitForFunction((x) => document.querySelector('[data-readout="asymptote.analytic"]').textContent === x, expected);
  const sets = await page.evaluate(() => globalThis.__pwSets);
  assert.ok(sets <= presses + 1, `${sets} set() calls for ${presses} key presses and the first draw (at most one per frame)`);
  const note = page.locator('.pw [data-note="slow"]');
  await note.waitFor();
  assert.match(await note.textContent(), /^Each change takes about \d+ ms to calculate on this device/);
  assert.equal(await page.locator(".pw [data-alert]").isVisible(), false, "a note, not an alert: nothing failed");
}));

test("widget.js that cannot load: a notice appears by CSS within a few seconds instead of 'loading'", () => withPage(env, {
  // dist/index.html loads the page's bundle (js/page.js, xtask/npm/pack.mjs); www/ loads widget.js.
  before: ({ page }) => page.route(/\/(widget|js\/page)\.js$/, (route) => route.fulfill({ status: 404, body: "" })),
  clean: false, // the 404 is deliberate
}, async ({ page, problems }) => {
  const t0 = Date.now();
  await page.goto(env.baseUrl);
  const notice = page.locator(".load-notice [role=alert]");
  await notice.waitFor({ state: "visible", timeout: 10000 });
  const ms = Date.now() - t0;
  assert.ok(ms < 8000, `shown after ${ms} ms`);
  assert.equal(await page.getAttribute("html", "data-app"), "loading");
  assert.equal((await notice.textContent()).trim(), en["page.load_failed"]);
  assert.deepEqual(problems.page, [], "no uncaught errors");
}));

test("the notice stays hidden on a page that works, however long it is open", () => withPage(env, { path: "" }, async ({ page }) => {
  await page.waitForTimeout(5500);
  assert.equal(await page.locator(".load-notice [role=alert]").isVisible(), false);
}));

test("a wasm request that hangs: the widget says it is still loading, and the page notice stays hidden (its scripts ran)", () => withPage(env, {
  before: ({ page }) => page.route("**/pkg/projectile_widget_bg.wasm", () => {}), // never answered
  clean: false,
}, async ({ page, problems }) => {
  await page.goto(env.baseUrl, { waitUntil: "domcontentloaded" });
  const alert = page.locator('.pw [data-alert][role="alert"]');
  await alert.filter({ hasText: en["alert.slow_load.title"] }).waitFor({ timeout: 10000 });
  assert.equal(await page.getAttribute(".pw", "data-state"), "loading");
  assert.equal(await page.locator(".load-notice [role=alert]").isVisible(), false);
  assert.deepEqual(problems.page, []);
}));

test("a getter that re-enters set(), and an onChange that calls set(), get a clear error (not the wasm's 'recursive use')", () => withPage(env, { path: "" }, async ({ page }) => {
  const r = await page.evaluate(async () => {
    const { mount } = await import("./widget.js");
    const el = document.createElement("div");
    document.body.append(el);
    let fromChange = null;
    let calls = 0;
    const h = mount(el, {
      charts: ["trajectory"],
      onChange: () => {
        calls += 1;
        if (calls !== 2) return;
        try {
          h.set({ v0: 60 });
        } catch (e) {
          fromChange = { reason: e.reason, message: e.message };
        }
      },
    });
    await h.ready;
    let fromGetter = null;
    try {
      h.set({ get v0() { h.set({ v0: 50 }); return 100; } });
    } catch (e) {
      fromGetter = { reason: e.reason, param: e.param, message: e.message };
    }
    const afterGetter = h.get().v0;
    h.set({ v0: 70 });
    await new Promise((ok) => el.addEventListener("projectile-change", ok, { once: true }));
    await new Promise((ok) => setTimeout(ok, 100));
    return { fromGetter, afterGetter, fromChange, v0: h.get().v0, shown: el.innerText };
  });
  assert.deepEqual({ reason: r.fromGetter.reason, param: r.fromGetter.param }, { reason: "reentrant", param: "set" });
  assert.equal(r.fromGetter.message, en["error.set.reentrant"]);
  assert.equal(r.afterGetter, 120, "the refused set() changed nothing");
  assert.equal(r.fromChange.reason, "reentrant");
  assert.equal(r.fromChange.message, en["error.set.in_change"]);
  assert.equal(r.v0, 70, "the set() from onChange was refused; the one before it stands");
  assert.doesNotMatch(r.shown, NEVER_SHOWN);
}));

test("solve() after a trap elsewhere still answers (from the fresh instance)", () => withPage(env, {
  before: ({ page }) => page.addInitScript(trapInDraw, "trajectory"),
  path: "",
}, async ({ page }) => {
  await page.evaluate(() => {
    window.__pwTrap = 1;
  });
  await page.fill("input[type=text][name=v0]", "80");
  await page.waitForFunction((t) => document.querySelector(".pw [data-alert]").textContent.includes(t), en["alert.restarted"]);
  const x = await page.evaluate(async () => {
    const { solve } = await import("./widget.js");
    return (await solve({ v0: 120, theta0: 45, k: 0.000625 })).asymptote.exact;
  });
  assert.ok(Math.abs(x - 294.7416) < 1e-3, String(x));
  assert.equal(await readout(page, "asymptote.analytic"), "293.9");
}));

test("10,000 solve() calls each with a revoked Proxy, an `at` whose getter throws and one whose item throws: typed bad-input errors, memory flat, no restart, solve() exact after", () => withPage(env, { path: "?v0=80" }, async ({ page }) => {
  const N = 10000;
  const r = await page.evaluate(async (n) => {
    const { solve } = await import("./widget.js");
    const glue = await import("./pkg/projectile_widget.js"); // the same instance widget.js loaded
    const launch = { v0: 120, theta0: 45, k: 0.000625, at: [30, 0, -45] };
    const before = JSON.stringify(await solve(launch));
    const memory = (await glue.default()).memory; // (init again only returns the instance's exports)
    const bytes0 = memory.buffer.byteLength;
    const seen = {};
    const note = (how, e) => {
      const key = `${how} ${e && e.param}/${e && e.reason}/${e instanceof TypeError}`;
      seen[key] = (seen[key] || 0) + 1;
    };
    const revoked = () => {
      const { proxy, revoke } = Proxy.revocable({}, {});
      revoke();
      return proxy;
    };
    const getterAt = () => ({ ...launch, get at() { throw new Error("the caller's getter"); } });
    const itemAt = () => {
      const at = [30, 0];
      Object.defineProperty(at, 1, { get() { throw new Error("the caller's item"); } });
      return { ...launch, at };
    };
    const t0 = performance.now();
    for (let i = 0; i < n; i++) {
      for (const [how, make] of [["revoked", revoked], ["getter", getterAt], ["item", itemAt]]) {
        try {
          await solve(make());
          note(how, null);
        } catch (e) {
          note(how, e);
        }
      }
    }
    const ms = performance.now() - t0;
    const after = JSON.stringify(await solve(launch));
    await new Promise((ok) => setTimeout(ok, 300));
    return {
      seen,
      grown: memory.buffer.byteLength - bytes0,
      same: after === before,
      exact: JSON.parse(after).asymptote.exact,
      ms,
      state: document.querySelector(".pw").dataset.state,
      shown: document.querySelector(".pw").innerText,
    };
  }, N);
  console.log(`# ${3 * N} hostile solve() calls in ${Math.round(r.ms)} ms; wasm memory grew by ${r.grown} bytes`);
  assert.deepEqual(r.seen, {
    "revoked params/bad-input/true": N,
    "getter at/bad-input/true": N,
    "item at/bad-input/true": N,
  });
  assert.ok(r.grown < 1024 * 1024, `wasm memory grew by ${r.grown} bytes`);
  assert.ok(r.same, "a valid solve() after them answers exactly as before them, to the last digit");
  assert.ok(Math.abs(r.exact - 294.7416) < 1e-3, String(r.exact));
  assert.equal(r.state, "ready");
  assert.ok(!r.shown.includes(en["alert.restarted"]), "no widget restarted");
  assert.equal(await readout(page, "asymptote.analytic"), await xas(page, { v0: 80 }), "the page's launch (?v0=80) is still drawn");
}));
