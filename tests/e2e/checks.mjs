// Checks of a settled widget page, shared by the UI fuzz (tests/e2e/fuzz.mjs) and usable by any
// e2e test with a Playwright page: every [data-readout] equals the page's own formatting
// (format.js readoutText, text.js num) of solve() (widget.js) for the launch in the URL (the
// last valid state), and none is a dash (a NaN or missing value); the live region is the
// summary of that result; no NaN, Infinity, undefined, inf, null or [object on the page (text,
// aria-valuetext, aria-label, title; typed field values are not text); every visible chart
// canvas has more than one colour and a backing store of round(CSS size x devicePixelRatio); a
// text field without an inline error shows the state; an inline error is visible and non-empty
// where a field is marked invalid, and not left beside a field that shows the current valid
// value; no alert in the widget's alert area (a calculation failure).
import { built } from "./lib.mjs";

/**
 * Everything checked in the page itself, with the page's own modules: {problems, compared,
 * skipped} (compared: readouts equal to solve(); skipped: readout keys that are not solve() paths).
 */
export async function pageCheck(page) {
  await built(page); // the results panel's tables too (they are built when first seen)
  return page.evaluate(async () => {
    const imp = (p) => import(new URL(p, document.baseURI).href);
    const [api, fmt, textMod, params, readouts] = await Promise.all(
      ["widget.js", "js/format.js", "js/text.js", "js/params.js", "js/readouts.js"].map(imp),
    );
    const problems = [];
    const root = document.querySelector(".pw");
    if (document.documentElement.dataset.app !== "ready") problems.push(`html[data-app] is ${document.documentElement.dataset.app}`);
    if (!root) return { problems: [...problems, "no widget (.pw) on the page"], compared: 0, skipped: [] };
    const text = await textMod.loadText((root.lang || document.documentElement.lang || "en").toLowerCase());

    // The launch in the URL: the last valid state.
    const q = new URLSearchParams(location.search);
    // Read the page's own way (url.js readUrl; params.js launchParams where the page has it,
    // e.g. a ball in place of k), else {v0, theta0, k, g, h0}.
    const { readUrl } = await imp("js/url.js");
    const urlState = { ...api.DEFAULTS, ...readUrl(location.search, text).values };
    const launch = {};
    if (typeof params.launchParams === "function") Object.assign(launch, params.launchParams(urlState));
    else for (const n of api.PARAM_NAMES) launch[n] = urlState[n];
    for (const [n, v] of Object.entries(launch)) {
      if (params.PARAM[n] && !q.has(n)) problems.push(`the URL has no ${n}`);
      if (params.PARAM[n] && !Number.isFinite(v)) problems.push(`the URL has no valid ${n} (${JSON.stringify(q.get(n))})`);
    }
    let r = null;
    try {
      r = await api.solve(launch);
    } catch (e) {
      problems.push(`solve(${JSON.stringify(launch)}) threw: ${e && e.message}`);
    }

    // Readouts against solve(), formatted by the page's own functions.
    let compared = 0;
    const skipped = [];
    if (r) {
      for (const el of document.querySelectorAll("[data-readout]")) {
        const key = el.dataset.readout;
        if (key === "vterm" && !("k" in launch)) {
          skipped.push(key); // k is the ball's, not a parameter
          continue;
        }
        if (key !== "vterm" && !/^asymptote\.\w+\.error$/.test(key) && fmt.getPath(r, key) === undefined) {
          skipped.push(key); // not a solve() readout (the flight's clock)
          continue;
        }
        if (typeof fmt.getPath(r, key) === "boolean") {
          skipped.push(key); // a flag the page words in its own catalog (models.<key>.claimed: "not valid here (…)")
          continue;
        }
        if (/^asymptote\.\w+\.error$/.test(key) && r.asymptote === undefined) {
          // With no air solve() has no asymptote (model "vacuum"): the page hides these.
          if (el.checkVisibility()) problems.push(`readout ${key} is shown with no air`);
          skipped.push(key);
          continue;
        }
        const want = text.num(fmt.readoutText(key, r, launch.k));
        compared++;
        if (el.textContent !== want) problems.push(`readout ${key}: page ${JSON.stringify(el.textContent)}, solve() ${JSON.stringify(want)}`);
        // Where (13) is not valid, its x_as cell says so and its error cell has no number.
        else if (want === fmt.DASH && !(key === "asymptote.formula13.error" && readouts.invalid13(text, r) !== undefined)) problems.push(`readout ${key} is empty (${fmt.DASH}): solve() gives ${JSON.stringify(fmt.getPath(r, key))} for ${JSON.stringify(launch)}`);
      }
      const live = document.querySelector("[data-live]");
      const summary = text.num(readouts.liveSummary(text, r));
      if (!live || !live.textContent.trim()) problems.push("the live region is empty");
      else if (live.textContent !== summary) problems.push(`live region ${JSON.stringify(live.textContent)}, expected ${JSON.stringify(summary)}`);
    }

    // No NaN, Infinity, undefined, inf, null, [object in text or in what is read aloud.
    const BAD = /(?<![\p{L}\p{N}_])(?:NaN|Infinity|undefined|null|[Ii]nf)(?![\p{L}\p{N}_])|\[object/u;
    const where = (el) => {
      const parts = [];
      for (let e = el; e && e !== document.body && parts.length < 4; e = e.parentElement) {
        parts.unshift(e.tagName.toLowerCase() + (e.dataset && Object.keys(e.dataset).length ? `[data-${Object.keys(e.dataset)[0].replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`)}]` : ""));
      }
      return parts.join(" > ");
    };
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const p = n.parentElement;
      if (!p || p.closest("script, style, noscript, textarea")) continue;
      const m = n.data.match(BAD);
      if (m) problems.push(`"${m[0]}" on the page in ${where(p)}: ${JSON.stringify(n.data.trim().slice(0, 120))}`);
    }
    for (const el of document.querySelectorAll("[aria-valuetext], [aria-label], [title]")) {
      for (const a of ["aria-valuetext", "aria-label", "title"]) {
        const v = el.getAttribute(a);
        const m = v && v.match(BAD);
        if (m) problems.push(`"${m[0]}" in ${a} of ${where(el)}: ${JSON.stringify(v.slice(0, 120))}`);
      }
    }

    // Charts: drawn (more than one colour) at the right backing-store size.
    const dpr = window.devicePixelRatio || 1;
    document.dispatchEvent(new Event("projectile-draw-all")); // charts off screen are drawn when needed
    for (const c of document.querySelectorAll("canvas[data-chart]")) {
      const rect = c.getBoundingClientRect();
      if (rect.width < 1 || rect.height < 1) continue; // hidden
      const w = Math.max(1, Math.round(rect.width * dpr));
      const h = Math.max(1, Math.round(rect.height * dpr));
      if (c.width !== w || c.height !== h) problems.push(`canvas ${c.dataset.chart}: backing ${c.width}x${c.height}, CSS ${rect.width}x${rect.height} at dpr ${dpr} wants ${w}x${h}`);
      const { data } = c.getContext("2d").getImageData(0, 0, c.width, c.height);
      const first = data[0] | (data[1] << 8) | (data[2] << 16) | (data[3] << 24);
      let colours = 1;
      const stride = 4 * Math.max(1, Math.floor(data.length / 4 / 20000));
      for (let i = 0; i < data.length; i += stride) {
        if ((data[i] | (data[i + 1] << 8) | (data[i + 2] << 16) | (data[i + 3] << 24)) !== first) {
          colours = 2;
          break;
        }
      }
      if (colours < 2) problems.push(`canvas ${c.dataset.chart} is blank (one colour, rgba ${[...data.slice(0, 4)].join(",")})`);
    }

    // Text fields and their inline errors, against the URL (parameters beyond solve()'s,
    // such as a mode's, only when the URL holds them).
    const state = { ...launch };
    for (const n of Object.keys(params.PARAM)) if (!(n in state) && q.has(n) && Number.isFinite(Number(q.get(n)))) state[n] = Number(q.get(n));
    for (const f of root.querySelectorAll("input[type=text][name]")) {
      const name = f.name;
      if (!params.PARAM[name] || !(name in state)) continue;
      const invalid = f.getAttribute("aria-invalid") === "true";
      const box = root.querySelector(`[data-error="${name}"]`);
      const boxShown = Boolean(box && !box.hidden && box.textContent.trim());
      const canonical = text.num(fmt.fmtPlain(state[name]));
      const value = params.parseNumber(f.value, text.decimal);
      if (invalid && !boxShown) problems.push(`field ${name} is marked invalid but no message is shown`);
      if (!invalid && box && !box.hidden) problems.push(`the error beside ${name} is shown (${JSON.stringify(box.textContent)}) but the field is not marked invalid`);
      if (!invalid && value !== state[name] && f.value !== canonical) {
        problems.push(`field ${name} shows ${JSON.stringify(f.value)} without an error, but the state (URL) is ${state[name]}`);
      }
      if (invalid && f.value === canonical && document.activeElement !== f) {
        problems.push(`stale error beside ${name}: the field shows the current value ${JSON.stringify(f.value)} under ${JSON.stringify(box && box.textContent)}`);
      }
    }

    // The widget's alert area: a calculation failure or an export failure.
    const alert = root.querySelector("[data-alert]");
    if (alert && !alert.hidden && alert.textContent.trim()) problems.push(`alert shown: ${JSON.stringify(alert.textContent.trim().slice(0, 200))}`);
    return { problems, compared, skipped };
  });
}

/**
 * Two animation frames and 300 ms: the page has drawn and written its URL; then until no
 * widget owes what its first drawing deferred (the best angle: [data-deferred]).
 */
export const settle = (page) => page.evaluate(() => new Promise((ok) => {
  const done = () => (document.querySelector(".pw[data-deferred]") ? setTimeout(done, 10) : ok());
  requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(done, 300)));
}));

/** `promise`, or an error marked {hang: true} after `ms`. */
export function within(ms, promise, what) {
  let timer;
  return Promise.race([
    promise,
    new Promise((_, reject) => {
      timer = setTimeout(() => reject(Object.assign(new Error(`${what}: no answer within ${ms} ms`), { hang: true })), ms);
    }),
  ]).finally(() => clearTimeout(timer));
}
