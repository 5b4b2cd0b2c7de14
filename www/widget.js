// Projectile motion with quadratic drag: the embeddable widget (ES module, no dependencies).
//
//   import { mount } from "./widget.js";
//   const w = mount(document.querySelector("#here"), { v0: 120, theta0: 45, charts: ["trajectory", "sweep"] });
//   w.set({ theta0: 60 });  w.get();  w.destroy();
//
// Every widget builds its own DOM inside its element and owns its own wasm
// `Widget`, so several can live on one page. Nothing here uses global ids:
// elements are found through classes and data attributes scoped to the root,
// and label/aria ids are generated per instance.
//
// Rule: nothing from the URL, an input or the caller ever becomes HTML. The
// markup template below is constant text (plus generated ids); all values are
// written with textContent.

// ---------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------

/** Supported UI domain for each parameter (inclusive). */
export const PARAMS = Object.freeze({
  v0: { label: "v0", unit: "m/s", spoken: "metres per second", min: 1, max: 300 },
  theta0: { label: "theta0", unit: "deg", spoken: "degrees", min: 0.5, max: 89.5 },
  k: { label: "k", unit: "s²/m²", spoken: "seconds squared per metre squared", min: 1e-5, max: 0.1, log: true },
  g: { label: "g", unit: "m/s²", spoken: "metres per second squared", min: 0.1, max: 100 },
});
export const PARAM_NAMES = Object.keys(PARAMS);
export const FLAGS = Object.freeze(["vacuum", "compare"]);
export const CHARTS = Object.freeze(["trajectory", "angle", "approximation", "sweep"]);

/** Paper's Figure 4 launch. */
export const DEFAULTS = Object.freeze({ v0: 120, theta0: 45, k: 0.000625, g: 9.81, vacuum: false, compare: false });

/** Paper's examples (section 5, figures 5–7). */
const PRESETS = {
  baseball: { k: 0.000625, v0: 120 },
  tennis: { k: 0.002, v0: 70 },
  badminton: { k: 0.022, v0: 117 },
};
const GRAVITY = { earth: 9.81, moon: 1.62, mars: 3.71 };

/** Lowest probe angle (the trajectory only approaches −90° asymptotically). */
const PROBE_MIN = -89;
const TABLE_ROWS = 25;

// ---------------------------------------------------------------------------
// Number parsing and validation
// ---------------------------------------------------------------------------

const NUMBER_RE = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;

/** Strictly parse a decimal number; returns NaN for anything else. */
export function parseNumber(text) {
  if (typeof text !== "string") return NaN;
  const t = text.trim();
  if (!NUMBER_RE.test(t)) return NaN;
  return Number(t);
}

export function rangeText(name) {
  const p = PARAMS[name];
  return `between ${fmtPlain(p.min)} and ${fmtPlain(p.max)} ${p.unit}`;
}

/** Returns null if `value` is acceptable for parameter `name`, else a message naming it. */
export function checkValue(name, value, raw) {
  const p = PARAMS[name];
  if (raw !== undefined && raw.trim() === "") {
    return `${p.label} is required: enter a number ${rangeText(name)}.`;
  }
  if (typeof value !== "number" || Number.isNaN(value)) {
    return `${p.label} must be a number ${rangeText(name)}.`;
  }
  if (!Number.isFinite(value)) {
    return `${p.label} must be a finite number ${rangeText(name)}.`;
  }
  if (value < p.min || value > p.max) {
    return `${p.label} must be ${rangeText(name)}, got ${fmtPlain(value)}.`;
  }
  return null;
}

export function parseFlag(text) {
  const t = String(text).trim().toLowerCase();
  if (t === "1" || t === "true" || t === "on" || t === "yes" || t === "") return true;
  if (t === "0" || t === "false" || t === "off" || t === "no") return false;
  return null;
}

// ---------------------------------------------------------------------------
// Formatting (defensive: never NaN / Infinity / undefined)
// ---------------------------------------------------------------------------

const DASH = "—";
const isNum = (x) => typeof x === "number" && Number.isFinite(x);

function noNegZero(s) {
  return /^-0(?:\.0*)?$/.test(s) ? s.slice(1) : s;
}

/** Plain short number for messages and input fields (up to 6 significant digits). */
export function fmtPlain(x) {
  if (!isNum(x)) return DASH;
  return String(Number(x.toPrecision(6)));
}

/** Lengths and times: at least 4 significant digits, at least 1 decimal, at most 4. */
function fmtMeasure(x) {
  if (!isNum(x)) return DASH;
  const a = Math.abs(x);
  const mag = a === 0 ? 0 : Math.floor(Math.log10(a));
  const dec = Math.min(4, Math.max(1, 3 - mag));
  return noNegZero(x.toFixed(dec));
}

/** Terminal speed 1/sqrt(k) to 0.1 m/s (the paper quotes 40 and 6.7 m/s). */
function fmtVterm(k) {
  return isNum(k) && k > 0 ? (1 / Math.sqrt(k)).toFixed(1) : DASH;
}

function fmtAngle(x) {
  if (!isNum(x)) return DASH;
  return noNegZero(x.toFixed(2));
}

/** Relative error in percent, signed. */
function fmtPercent(x) {
  if (!isNum(x)) return DASH;
  const a = Math.abs(x);
  if (a === 0) return "0.00";
  if (a < 0.01) return (x < 0 ? "-" : "+") + a.toExponential(1);
  return (x < 0 ? "-" : "+") + a.toFixed(2);
}

/** Coefficients: 6 significant digits, exponent form for very small/large. */
function fmtSig(x) {
  if (!isNum(x)) return DASH;
  const a = Math.abs(x);
  if (a !== 0 && (a < 1e-4 || a >= 1e9)) {
    const [m, e] = x.toExponential(5).split("e");
    return `${m.replace(/\.?0+$/, "")}e${e.replace("+", "")}`;
  }
  return fmtPlain(x);
}

/** Real number or {re, im}. Purely imaginary values read "1.234 i". */
function fmtCoef(v) {
  if (isNum(v)) return fmtSig(v);
  if (v instanceof Map) v = { re: v.get("re"), im: v.get("im") };
  if (!v || typeof v !== "object" || !isNum(v.re) || !isNum(v.im)) return DASH;
  const scale = Math.max(Math.abs(v.re), Math.abs(v.im));
  if (scale === 0) return "0";
  if (Math.abs(v.re) <= 1e-9 * scale) return `${fmtSig(v.im)} i`;
  if (Math.abs(v.im) <= 1e-9 * scale) return fmtSig(v.re);
  return `${fmtSig(v.re)} ${v.im < 0 ? "-" : "+"} ${fmtSig(Math.abs(v.im))} i`;
}

function getPath(obj, path) {
  let cur = obj;
  for (const part of path.split(".")) {
    if (cur instanceof Map) {
      cur = cur.get(part); // in case the bindings ever hand back Maps
      continue;
    }
    if (cur === null || typeof cur !== "object" || !Object.prototype.hasOwnProperty.call(cur, part)) return undefined;
    cur = cur[part];
  }
  return cur;
}

function relError(r, model) {
  const v = getPath(r, `asymptote.${model}`);
  const ref = getPath(r, "asymptote.exact");
  if (!isNum(v) || !isNum(ref) || ref === 0) return NaN;
  return ((v - ref) / Math.abs(ref)) * 100;
}

/** Text for one `data-readout` key. */
function readoutText(key, r, k) {
  if (key === "vterm") return fmtVterm(k);
  if (!r) return DASH;
  const err = key.match(/^asymptote\.(\w+)\.error$/);
  if (err) return fmtPercent(relError(r, err[1]));
  const v = getPath(r, key);
  if (key.startsWith("working.")) return key === "working.theta1" ? fmtAngle(v) : fmtCoef(v);
  if (key.endsWith(".theta")) return fmtAngle(v);
  return fmtMeasure(v);
}

function errorText(e) {
  if (e && typeof e.message === "string" && e.message) return e.message;
  const s = String(e);
  return s && s !== "[object Object]" ? s : "unknown error";
}

// ---------------------------------------------------------------------------
// Markup (constant text; `id()` adds the instance prefix)
// ---------------------------------------------------------------------------

const CHART_TEXT = {
  trajectory: {
    title: "Trajectory <i>y</i>(<i>x</i>)",
    name: "trajectory",
    caption: "Analytic formulas (10) against RK4, with the vertical asymptote (Fig. 4, right).",
  },
  angle: {
    title: "<i>x</i>(<i>θ</i>)",
    name: "x(θ)",
    caption: "Horizontal distance as the slope angle falls from <i>θ</i><sub>0</sub> to −90° (Fig. 4, left).",
  },
  approximation: {
    title: "Approximating <i>f</i>(<i>θ</i>)",
    name: "f(θ) approximation",
    caption: "<i>f</i>(<i>θ</i>) with <i>f</i><sub>2</sub> (4) on [<i>θ</i><sub>1</sub>, <i>θ</i><sub>0</sub>] and <i>f</i><sub>3</sub> on (−90°, <i>θ</i><sub>1</sub>] (Fig. 3).",
  },
  sweep: {
    title: "Asymptote vs launch angle",
    name: "asymptote",
    caption: "<i>x</i><sub>as</sub>(<i>θ</i><sub>0</sub>) by the exact quadrature and formulas (11), (12), (13) (Figs. 5–7).",
  },
};

function paramMarkup(id, name) {
  const f = {
    v0: { label: "Launch speed <i>V</i><sub>0</sub>", hidden: "in m/s", step: "1", unit: "m/s", aria: "Launch speed V0 in m/s" },
    theta0: { label: "Launch angle <i>θ</i><sub>0</sub>", hidden: "in degrees", step: "0.5", unit: "deg", aria: "Launch angle theta0 in degrees" },
    k: { label: "Drag factor <i>k</i>", hidden: "in s²/m²", step: "0.01", unit: "s²/m²", aria: "Drag factor k, logarithmic scale, in s²/m²" },
    g: { label: "Gravity <i>g</i>", hidden: "in m/s²", step: "0.01", unit: "m/s²", aria: "Gravity g in m/s²" },
  }[name];
  const p = PARAMS[name];
  const smin = p.log ? Math.log10(p.min) : p.min;
  const smax = p.log ? Math.log10(p.max) : p.max;
  const describedBy = name === "k" ? `${id("k-error")} ${id("k-vterm")}` : id(`${name}-error`);
  const vterm = name === "k"
    ? `<p class="hint" id="${id("k-vterm")}">Log scale. Terminal speed <i>V</i><sub>term</sub> = 1/√<i>k</i> = <output data-readout="vterm" for="${id("k-number")}">—</output> m/s</p>`
    : "";
  return `
    <div class="param" data-param="${name}">
      <div class="param-head">
        <label for="${id(`${name}-number`)}">${f.label} <span class="visually-hidden">${f.hidden}</span></label>
        <span class="param-input">
          <input id="${id(`${name}-number`)}" type="number" name="${name}" min="${fmtPlain(p.min)}" max="${fmtPlain(p.max)}" step="any" inputmode="decimal" aria-describedby="${describedBy}">
          <span class="unit">${f.unit}</span>
        </span>
      </div>
      <input type="range" name="${name}" min="${smin}" max="${smax}" step="${f.step}" aria-label="${f.aria}">
      ${vterm}
      <p id="${id(`${name}-error`)}" class="field-error" role="alert" data-error="${name}" hidden></p>
    </div>`;
}

function chartMarkup(id, name) {
  const c = CHART_TEXT[name];
  const probe = name !== "trajectory" ? "" : `
        <div class="probe" data-probe-panel>
          <div class="probe-control">
            <label for="${id("probe")}">Probe angle θ, deg</label>
            <output for="${id("probe")}" data-probe-angle>—</output>
          </div>
          <input id="${id("probe")}" type="range" name="probe" min="${PROBE_MIN}" max="45" step="0.5" value="0" aria-describedby="${id("probe-help")}">
          <p class="hint" id="${id("probe-help")}">Point at the chart (or drag a finger across it) or use this slider to read one point of the flight.</p>
          <div class="table-wrap">
            <table class="readouts probe-table" data-probe-table>
              <caption class="visually-hidden">Probe point <span data-probe-status></span></caption>
              <thead><tr><th scope="col"><span class="visually-hidden">Method</span></th><th scope="col" class="num"><i>t</i>, s</th><th scope="col" class="num"><i>x</i>, m</th><th scope="col" class="num"><i>y</i>, m</th><th scope="col" class="num"><i>V</i>, m/s</th></tr></thead>
              <tbody>
                <tr><th scope="row">RK4</th><td class="num" data-probe="t">—</td><td class="num" data-probe="x">—</td><td class="num" data-probe="y">—</td><td class="num" data-probe="v">—</td></tr>
                <tr><th scope="row">(10)</th><td class="num" data-probe="analytic.t">—</td><td class="num" data-probe="analytic.x">—</td><td class="num" data-probe="analytic.y">—</td><td class="num" data-probe="analytic.v">—</td></tr>
              </tbody>
            </table>
          </div>
        </div>`;
  return `
      <figure class="chart" data-figure="${name}" aria-labelledby="${id(`${name}-heading`)}">
        <div class="chart-head">
          <h3 id="${id(`${name}-heading`)}">${c.title}</h3>
          <button type="button" class="small" data-action="export-png" data-target="${name}" aria-label="Save PNG of the ${c.name} chart">Save PNG</button>
        </div>
        <div class="canvas-frame"><canvas data-chart="${name}" role="img" aria-labelledby="${id(`${name}-heading`)}" aria-describedby="${id(`${name}-desc`)}" width="600" height="450"></canvas></div>
        <figcaption>${c.caption}</figcaption>
        ${probe}
        <p id="${id(`${name}-desc`)}" class="chart-desc" data-desc="${name}">Loading…</p>
      </figure>`;
}

const WORKING = [
  ["alpha1", "<i>α</i><sub>1</sub>", "(5)"],
  ["alpha2", "<i>α</i><sub>2</sub>", "(5)"],
  ["theta1", "<i>θ</i><sub>1</sub> = −<i>θ</i><sub>0</sub>/2 − 45°", "(§4)"],
  ["beta0", "<i>β</i><sub>0</sub>", "(9)"],
  ["beta1", "<i>β</i><sub>1</sub>", "(9)"],
  ["beta2", "<i>β</i><sub>2</sub>", "(9)"],
  ["b1", "<i>b</i><sub>1</sub>", "(6)"],
  ["b2", "<i>b</i><sub>2</sub> = <i>α</i><sub>2</sub>/<i>α</i><sub>1</sub>", "(6)"],
  ["b3", "<i>b</i><sub>3</sub> = √(−1 − 4<i>b</i><sub>1</sub><i>b</i><sub>2</sub>)", "(6)"],
  ["b4", "<i>b</i><sub>4</sub> = √(−1 + 4<i>b</i><sub>1</sub><i>b</i><sub>2</sub>)", "(6)"],
  ["d0", "<i>d</i><sub>0</sub>", "(§4)"],
  ["d1", "<i>d</i><sub>1</sub> = <i>β</i><sub>2</sub>/<i>β</i><sub>1</sub>", "(§4)"],
  ["d2", "<i>d</i><sub>2</sub> = √(4<i>d</i><sub>0</sub><i>d</i><sub>1</sub> − 1)", "(§4)"],
  ["A1", "<i>A</i><sub>1</sub> = 2/(<i>gkα</i><sub>1</sub><i>b</i><sub>3</sub>)", "(6)"],
  ["A2", "<i>A</i><sub>2</sub> = 2/(<i>gkα</i><sub>1</sub><i>b</i><sub>4</sub>)", "(6)"],
  ["A3", "<i>A</i><sub>3</sub> = 2/(<i>gkβ</i><sub>1</sub><i>d</i><sub>2</sub>)", "(§4)"],
  ["B1", "<i>B</i><sub>1</sub> = 1/(<i>kgα</i><sub>2</sub><i>b</i><sub>3</sub>)", "(7)"],
  ["B2", "<i>B</i><sub>2</sub> = 1/(2<i>kgα</i><sub>2</sub>)", "(7)"],
  ["B3", "<i>B</i><sub>3</sub> = 1/(<i>kgα</i><sub>2</sub><i>b</i><sub>4</sub>)", "(7)"],
];

function widgetMarkup(id, charts) {
  return `
  <div class="banner banner-error" role="alert" data-alert hidden></div>
  <div class="layout">
    <section class="panel controls" aria-labelledby="${id("controls-heading")}">
      <h2 id="${id("controls-heading")}">Launch</h2>
      <form class="controls-form" data-controls novalidate>
        ${PARAM_NAMES.map((n) => paramMarkup(id, n)).join("")}
        <fieldset class="presets">
          <legend>Projectile (paper's examples)</legend>
          <div class="button-row">
            <button type="button" data-preset="baseball" aria-pressed="false">Baseball</button>
            <button type="button" data-preset="tennis" aria-pressed="false">Tennis ball</button>
            <button type="button" data-preset="badminton" aria-pressed="false">Shuttlecock</button>
          </div>
        </fieldset>
        <fieldset class="presets">
          <legend>Gravity</legend>
          <div class="button-row">
            <button type="button" data-gravity="earth" aria-pressed="false">Earth 9.81</button>
            <button type="button" data-gravity="moon" aria-pressed="false">Moon 1.62</button>
            <button type="button" data-gravity="mars" aria-pressed="false">Mars 3.71</button>
          </div>
        </fieldset>
        <fieldset class="toggles">
          <legend>Overlays</legend>
          <label class="check"><input type="checkbox" name="vacuum"><span>Vacuum parabola (<i>k</i> = 0)</span></label>
          <label class="check"><input type="checkbox" name="compare"><span>Compare <i>θ</i><sub>0</sub> = 20°, 50°, 80° (Fig. 2)</span></label>
        </fieldset>
        <div class="button-row actions">
          <button type="button" data-action="reset">Reset to Fig. 4 launch</button>
          <button type="button" data-action="export-csv">Download CSV</button>
        </div>
      </form>
    </section>

    <div class="content">
      <section class="charts" aria-label="Charts">
        ${charts.map((c) => chartMarkup(id, c)).join("")}
      </section>
      <section class="panel results" aria-labelledby="${id("results-heading")}">
        <h2 id="${id("results-heading")}">Results</h2>
        <div class="tables">
          <div class="table-wrap">
            <table class="readouts">
              <caption>Vertical asymptote <i>x</i><sub>as</sub> (trajectory's limit as <i>θ</i> → −90°)</caption>
              <thead>
                <tr><th scope="col">Method</th><th scope="col" class="num">x<sub>as</sub>, m</th><th scope="col" class="num">Error vs exact, %</th></tr>
              </thead>
              <tbody>
                <tr><th scope="row">Analytic, formula (11)</th><td class="num" data-readout="asymptote.analytic">—</td><td class="num" data-readout="asymptote.analytic.error">—</td></tr>
                <tr><th scope="row">Numerical, RK4</th><td class="num" data-readout="asymptote.numeric">—</td><td class="num" data-readout="asymptote.numeric.error">—</td></tr>
                <tr><th scope="row">Exact quadrature</th><td class="num" data-readout="asymptote.exact">—</td><td class="num" data-readout="asymptote.exact.error">—</td></tr>
                <tr><th scope="row">Heuristic, formula (12)</th><td class="num" data-readout="asymptote.formula12">—</td><td class="num" data-readout="asymptote.formula12.error">—</td></tr>
                <tr><th scope="row">Approximate, formula (13)</th><td class="num" data-readout="asymptote.formula13">—</td><td class="num" data-readout="asymptote.formula13.error">—</td></tr>
              </tbody>
            </table>
          </div>
          <div class="table-wrap">
            <table class="readouts">
              <caption>Apex and impact</caption>
              <thead>
                <tr><th scope="col">Quantity</th><th scope="col" class="num">Analytic <span class="sub-label">(6)–(8)</span></th><th scope="col" class="num">RK4</th><th scope="col" class="num">Exact</th></tr>
              </thead>
              <tbody>
                <tr><th scope="row"><abbr title="maximum height">H</abbr>, m</th><td class="num" data-readout="apex.analytic.y">—</td><td class="num" data-readout="apex.numeric.y">—</td><td class="num" data-readout="apex.exact.y">—</td></tr>
                <tr><th scope="row"><i>x</i><sub>a</sub>, m <span class="sub-label">apex abscissa</span></th><td class="num" data-readout="apex.analytic.x">—</td><td class="num" data-readout="apex.numeric.x">—</td><td class="num" data-readout="apex.exact.x">—</td></tr>
                <tr><th scope="row"><i>t</i><sub>a</sub>, s <span class="sub-label">time to apex</span></th><td class="num" data-readout="apex.analytic.t">—</td><td class="num" data-readout="apex.numeric.t">—</td><td class="num" data-readout="apex.exact.t">—</td></tr>
                <tr><th scope="row"><i>L</i>, m <span class="sub-label">range</span></th><td class="num" data-readout="impact.analytic.x">—</td><td class="num" data-readout="impact.numeric.x">—</td><td class="num" data-readout="impact.exact.x">—</td></tr>
                <tr><th scope="row"><i>T</i>, s <span class="sub-label">flight time</span></th><td class="num" data-readout="impact.analytic.t">—</td><td class="num" data-readout="impact.numeric.t">—</td><td class="num" data-readout="impact.exact.t">—</td></tr>
                <tr><th scope="row"><i>θ</i><sub>d</sub>, deg <span class="sub-label">impact angle</span></th><td class="num" data-readout="impact.analytic.theta">—</td><td class="num" data-readout="impact.numeric.theta">—</td><td class="num" data-readout="impact.exact.theta">—</td></tr>
              </tbody>
            </table>
          </div>
        </div>

        <details class="data-view" data-section="data">
          <summary>Data table: points of the trajectory, RK4 and analytic</summary>
          <div class="table-wrap">
            <table class="readouts data-table">
              <caption>About ${TABLE_ROWS} points along the RK4 trajectory (launch to the end of the computed fall), with the analytic (10) values at the same slope angle θ</caption>
              <thead>
                <tr>
                  <th scope="col" class="num"><i>t</i>, s</th><th scope="col" class="num"><i>x</i>, m</th><th scope="col" class="num"><i>y</i>, m</th>
                  <th scope="col" class="num"><i>V</i>, m/s</th><th scope="col" class="num"><i>θ</i>, deg</th>
                  <th scope="col" class="num">Analytic <i>x</i>, m</th><th scope="col" class="num">Analytic <i>y</i>, m</th><th scope="col" class="num">Analytic <i>t</i>, s</th>
                </tr>
              </thead>
              <tbody data-points></tbody>
            </table>
          </div>
        </details>

        <details class="working" data-section="working">
          <summary>Working: coefficients behind formula (11)</summary>
          <p class="hint">With these values a student can evaluate (11) on a calculator. Angles in degrees; “i” marks imaginary values (√ of a negative number).</p>
          <dl class="working-list">
            ${WORKING.map(([k, dt, ref]) => `<div><dt>${dt} <span class="ref">${ref}</span></dt><dd data-readout="working.${k}">—</dd></div>`).join("")}
          </dl>
          <p class="formula">(11): <i>x</i><sub>as</sub> = <i>A</i><sub>1</sub> arctan(<i>b</i><sub>3</sub> / (2<i>b</i><sub>1</sub> cot <i>θ</i><sub>0</sub> − 1)) + <i>A</i><sub>2</sub> arctan(<i>b</i><sub>4</sub> / (1 − 2<i>b</i><sub>1</sub> cot <i>θ</i><sub>1</sub>)) + <i>A</i><sub>3</sub> arccot((1 − 2<i>d</i><sub>1</sub> tan <i>θ</i><sub>1</sub>) / <i>d</i><sub>2</sub>)</p>
        </details>
      </section>
    </div>
  </div>
  <p class="visually-hidden" role="status" aria-live="polite" aria-atomic="true" data-live></p>`;
}

// ---------------------------------------------------------------------------
// Shared wasm module and stylesheet
// ---------------------------------------------------------------------------

let wasmPromise = null;

function loadWasm() {
  if (!wasmPromise) {
    wasmPromise = (async () => {
      if (typeof WebAssembly !== "object" || typeof WebAssembly.instantiate !== "function") {
        throw new Error("this browser does not support WebAssembly");
      }
      const mod = await import("./pkg/projectile_widget.js");
      await mod.default();
      return mod;
    })();
    // a failed load may be retried by a later mount()
    wasmPromise.catch(() => {
      wasmPromise = null;
    });
  }
  return wasmPromise;
}

const STYLE_URL = new URL("./widget.css", import.meta.url).href;

function ensureStylesheet() {
  for (const link of document.querySelectorAll('link[rel="stylesheet"]')) {
    if (link.href === STYLE_URL) return;
  }
  const link = document.createElement("link");
  link.rel = "stylesheet";
  link.href = STYLE_URL;
  document.head.append(link);
}

let instanceCount = 0;

// ---------------------------------------------------------------------------
// One widget instance
// ---------------------------------------------------------------------------

class Instance {
  constructor(element, options) {
    this.root = element;
    this.options = options;
    this.charts = options.charts;
    this.uid = `pw${++instanceCount}`;
    this.state = { ...DEFAULTS, ...options.values };
    this.lastGood = { ...this.state };
    this.result = null;
    this.widget = null;
    this.canvases = {};
    this.destroyed = false;
    this.frameRequested = false;
    this.paramsDirty = true;
    this.sizeDirty = true;
    this.pixelRatio = 0;
    this.messages = new Map();
    this.timers = new Set();
    this.cleanups = [];
    this.probeTheta = 0;     // degrees (starts at the apex), or null when no probe is shown
    this.pendingPointer = null;
    this.readyResolve = null;
    this.ready = new Promise((ok) => {
      this.readyResolve = ok;
    });
    this.build();
  }

  // ----- helpers -----
  $(sel) {
    return this.root.querySelector(sel);
  }
  $$(sel) {
    return Array.from(this.root.querySelectorAll(sel));
  }
  id(name) {
    return `${this.uid}-${name}`;
  }
  numberField(name) {
    return this.$(`input[type=number][name=${name}]`);
  }
  slider(name) {
    return this.$(`input[type=range][name=${name}]`);
  }
  checkbox(name) {
    return this.$(`input[type=checkbox][name=${name}]`);
  }
  listen(target, type, fn, opts) {
    target.addEventListener(type, fn, opts);
    this.cleanups.push(() => target.removeEventListener(type, fn, opts));
  }
  later(fn, ms) {
    const t = setTimeout(() => {
      this.timers.delete(t);
      if (!this.destroyed) fn();
    }, ms);
    this.timers.add(t);
    return t;
  }
  cancel(t) {
    if (t) {
      clearTimeout(t);
      this.timers.delete(t);
    }
  }

  // ----- DOM -----
  build() {
    ensureStylesheet();
    this.root.classList.add("pw");
    this.root.dataset.state = "loading";
    const tpl = document.createElement("template");
    tpl.innerHTML = widgetMarkup((n) => this.id(n), this.charts);
    this.root.replaceChildren(tpl.content);
    for (const name of this.charts) this.canvases[name] = this.$(`canvas[data-chart="${name}"]`);
    this.syncControls();
    this.wireControls();
    this.wireProbe();
    this.start();
  }

  async start() {
    let wasm;
    try {
      wasm = await loadWasm();
      if (this.destroyed) return;
      this.widget = new wasm.Widget(this.canvases);
    } catch (e) {
      if (this.destroyed) return;
      this.root.dataset.state = "error";
      this.setMessage("load", {
        title: "The simulation could not be started.",
        text: `WebAssembly failed to load (${errorText(e)}). Please try a current version of Firefox, Chrome, Edge or Safari, and reload the page.`,
      });
      this.setControlsDisabled(true);
      for (const el of this.$$("[data-desc]")) el.textContent = "Chart unavailable: the simulation did not load.";
      this.readyResolve(false);
      return;
    }
    this.watchTheme();
    this.watchSizes();
    this.sizeDirty = false;
    this.resizeCanvases(); // backing stores and pixel ratio before the first draw
    this.paramsDirty = false;
    this.compute();
    if (!this.result) this.root.dataset.state = "error";
    this.readyResolve(Boolean(this.result));
  }

  destroy() {
    if (this.destroyed) return;
    this.destroyed = true;
    for (const t of this.timers) clearTimeout(t);
    this.timers.clear();
    for (const f of this.cleanups.splice(0)) f();
    if (this.resizeObserver) this.resizeObserver.disconnect();
    if (this.widget) {
      try {
        this.widget.free();
      } catch {
        // already freed
      }
      this.widget = null;
    }
    this.root.replaceChildren();
    this.root.classList.remove("pw");
    delete this.root.dataset.state;
  }

  // ----- messages -----
  setFieldError(name, message) {
    const box = this.$(`[data-error="${name}"]`);
    const field = this.numberField(name);
    if (!box || !field) return;
    if (message) {
      if (box.textContent !== message) box.textContent = message;
      box.hidden = false;
      field.setAttribute("aria-invalid", "true");
    } else {
      box.textContent = "";
      box.hidden = true;
      field.removeAttribute("aria-invalid");
    }
  }

  /** Show (or with null, clear) one message in the widget's alert area. */
  setMessage(key, message) {
    if (message) this.messages.set(key, message);
    else if (this.messages.has(key)) this.messages.delete(key);
    else return;
    const box = this.$("[data-alert]");
    box.replaceChildren();
    for (const [k, msg] of this.messages) {
      const wrap = document.createElement("div");
      wrap.className = "banner-item";
      const p = document.createElement("p");
      const strong = document.createElement("strong");
      strong.textContent = msg.title;
      p.append(strong);
      if (msg.text) p.append(" ", msg.text);
      wrap.append(p);
      if (msg.dismissible) {
        const b = document.createElement("button");
        b.type = "button";
        b.textContent = "Dismiss";
        b.addEventListener("click", () => this.setMessage(k, null));
        wrap.append(b);
      }
      box.append(wrap);
    }
    box.hidden = this.messages.size === 0;
  }

  scheduleLiveSummary() {
    this.cancel(this.liveTimer);
    this.liveTimer = this.later(() => {
      const r = this.result;
      if (!r) return;
      const t = (key) => readoutText(key, r);
      this.$("[data-live]").textContent =
        `Asymptote ${t("asymptote.analytic")} m by formula (11), ${t("asymptote.exact")} m exact. ` +
        `Height ${t("apex.exact.y")} m, range ${t("impact.exact.x")} m, flight time ${t("impact.exact.t")} s.`;
    }, 500);
  }

  // ----- controls -----
  sliderValueOf(name, value) {
    return PARAMS[name].log ? Math.log10(value) : value;
  }

  valueFromSlider(name, el) {
    const v = Number(el.value);
    // log slider: keep k to 3 significant digits so the field reads cleanly
    return PARAMS[name].log ? Number((10 ** v).toPrecision(3)) : v;
  }

  valueText(name, value) {
    let t = `${fmtPlain(value)} ${PARAMS[name].spoken}`;
    if (name === "k") t += `, terminal speed ${fmtVterm(value)} metres per second`;
    return t;
  }

  /** Copy state into the controls. `skipField` is a number field the user is typing in. */
  syncControls(skipField = null) {
    for (const name of PARAM_NAMES) {
      const field = this.numberField(name);
      if (field !== skipField) field.value = fmtPlain(this.state[name]);
      const s = this.slider(name);
      s.value = String(this.sliderValueOf(name, this.state[name]));
      s.setAttribute("aria-valuetext", this.valueText(name, this.state[name]));
    }
    for (const name of FLAGS) this.checkbox(name).checked = Boolean(this.state[name]);
    const vterm = this.$('[data-readout="vterm"]');
    if (vterm) vterm.textContent = fmtVterm(this.state.k);
    this.syncPresetButtons();
  }

  syncPresetButtons() {
    for (const b of this.$$("[data-preset]")) {
      const p = PRESETS[b.dataset.preset];
      b.setAttribute("aria-pressed", String(Boolean(p) && p.k === this.state.k && p.v0 === this.state.v0));
    }
    for (const b of this.$$("[data-gravity]")) {
      b.setAttribute("aria-pressed", String(GRAVITY[b.dataset.gravity] === this.state.g));
    }
  }

  /** Apply a set of valid values (from a preset, reset, set(), …) and redraw. */
  applyValues(values) {
    for (const [name, v] of Object.entries(values)) {
      this.state[name] = v;
      if (PARAMS[name]) this.setFieldError(name, null);
    }
    this.syncControls();
    this.requestRender();
  }

  wireControls() {
    for (const name of PARAM_NAMES) {
      this.slider(name).addEventListener("input", (ev) => {
        const v = this.valueFromSlider(name, ev.currentTarget);
        if (checkValue(name, v) !== null) return;
        this.state[name] = v;
        this.setFieldError(name, null);
        this.syncControls();
        this.requestRender();
      });
      const field = this.numberField(name);
      field.addEventListener("input", () => {
        const raw = field.value;
        const value = parseNumber(raw);
        // Chromium reports unparsable text (e.g. "1e400", "1e") as "" with badInput.
        const problem = field.validity && field.validity.badInput
          ? `${PARAMS[name].label} must be a number ${rangeText(name)}.`
          : checkValue(name, value, raw);
        this.setFieldError(name, problem);
        if (problem) return; // keep the last valid state drawn
        this.state[name] = value;
        this.syncControls(field);
        this.requestRender();
      });
      field.addEventListener("change", () => {
        // on commit (Enter / blur) show the canonical form of a valid value
        if (!field.hasAttribute("aria-invalid")) field.value = fmtPlain(this.state[name]);
      });
    }
    for (const name of FLAGS) {
      this.checkbox(name).addEventListener("change", (ev) => {
        this.state[name] = ev.currentTarget.checked;
        this.requestRender();
      });
    }
    for (const b of this.$$("[data-preset]")) {
      b.addEventListener("click", () => {
        const p = PRESETS[b.dataset.preset];
        if (p) this.applyValues(p);
      });
    }
    for (const b of this.$$("[data-gravity]")) {
      b.addEventListener("click", () => {
        const g = GRAVITY[b.dataset.gravity];
        if (g) this.applyValues({ g });
      });
    }
    this.$('[data-action="reset"]').addEventListener("click", () => {
      this.applyValues({ ...DEFAULTS });
      this.setMessage("calc", null);
    });
    this.$('[data-action="export-csv"]').addEventListener("click", () => this.exportCsv());
    for (const b of this.$$('[data-action="export-png"]')) {
      b.addEventListener("click", () => this.exportPng(b.dataset.target));
    }
    this.$("[data-controls]").addEventListener("submit", (ev) => ev.preventDefault());
    const data = this.$('[data-section="data"]');
    data.addEventListener("toggle", () => {
      if (data.open) this.updateTable();
    });
  }

  setControlsDisabled(disabled) {
    for (const el of this.$$("input, button")) el.disabled = disabled;
  }

  // ----- export -----
  fileStem() {
    let name = "";
    try {
      if (this.widget && typeof this.widget.csv_name === "function") name = String(this.widget.csv_name());
    } catch {
      name = "";
    }
    if (!/^[\w.-]+\.csv$/.test(name)) {
      const safe = (x) => fmtPlain(x).replace(/[^\w.-]/g, "_");
      name = `trajectory-v0-${safe(this.lastGood.v0)}-theta0-${safe(this.lastGood.theta0)}.csv`;
    }
    return name.replace(/\.csv$/, "");
  }

  download(blob, filename) {
    const url = URL.createObjectURL(blob);
    const a = document.createElement("a");
    a.href = url;
    a.download = filename;
    a.hidden = true;
    this.root.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10000);
  }

  exportCsv() {
    if (!this.widget) return;
    let text;
    try {
      text = this.widget.csv();
    } catch (e) {
      this.setMessage("calc", { title: "CSV export failed:", text: errorText(e), dismissible: true });
      return;
    }
    this.download(new Blob([text], { type: "text/csv" }), `${this.fileStem()}.csv`);
  }

  exportPng(chart) {
    const cv = this.canvases[chart];
    if (!cv || !this.widget) return;
    // "trajectory-v0-120-theta0-45" -> "<chart>-v0-120-theta0-45"
    const name = `${chart}${this.fileStem().replace(/^[^-]*/, "")}.png`;
    const fail = (why) => this.setMessage("calc", { title: "PNG export failed:", text: why, dismissible: true });
    try {
      cv.toBlob((blob) => {
        if (blob) this.download(blob, name);
        else fail("the browser could not encode the chart");
      }, "image/png");
    } catch (e) {
      fail(errorText(e));
    }
  }

  // ----- probe -----
  wireProbe() {
    const cv = this.canvases.trajectory;
    const slider = this.slider("probe");
    if (!cv || !slider) return;
    const onPointer = (ev) => {
      if (!this.widget || typeof this.widget.probe_at !== "function") return;
      const rect = cv.getBoundingClientRect();
      if (rect.width < 1 || rect.height < 1) return;
      this.pendingPointer = {
        px: (ev.clientX - rect.left) * (cv.width / rect.width),
        py: (ev.clientY - rect.top) * (cv.height / rect.height),
      };
      this.schedule();
    };
    cv.addEventListener("pointermove", onPointer);
    cv.addEventListener("pointerdown", onPointer);
    slider.addEventListener("input", () => {
      const v = Number(slider.value);
      if (Number.isFinite(v)) this.setProbe(v);
    });
    slider.addEventListener("keydown", (ev) => {
      if (ev.key === "Escape" && this.probeTheta !== null) {
        ev.preventDefault();
        this.setProbe(null);
      }
    });
  }

  /** Probe the RK4 point at slope angle `theta` (degrees); null clears the probe. */
  setProbe(theta) {
    if (!this.widget || typeof this.widget.probe !== "function") return;
    let p;
    try {
      p = this.widget.probe(theta === null ? undefined : theta);
    } catch {
      p = undefined;
    }
    this.probeTheta = theta === null || !p ? null : theta;
    this.showProbe(p);
  }

  showProbe(p) {
    const panel = this.$("[data-probe-panel]");
    if (!panel) return;
    const slider = this.slider("probe");
    const ok = p && typeof p === "object";
    const val = (key) => (ok ? getPath(p, key) : undefined);
    const fmt = {
      t: () => fmtMeasure(val("t")),
      x: () => fmtMeasure(val("x")),
      y: () => fmtMeasure(val("y")),
      v: () => fmtMeasure(val("v")),
      "analytic.t": () => fmtMeasure(val("analytic.t")),
      "analytic.x": () => fmtMeasure(val("analytic.x")),
      "analytic.y": () => fmtMeasure(val("analytic.y")),
      "analytic.v": () => fmtMeasure(val("analytic.v")),
    };
    for (const el of panel.querySelectorAll("[data-probe]")) {
      const f = fmt[el.dataset.probe];
      if (f) el.textContent = f();
    }
    const status = panel.querySelector("[data-probe-status]");
    status.textContent = ok ? `at θ = ${fmtAngle(val("theta"))}°` : "(not set)";
    panel.querySelector("[data-probe-angle]").textContent = ok ? `θ = ${fmtAngle(val("theta"))}°` : "off";
    panel.classList.toggle("active", Boolean(ok));
    if (ok) {
      const th = val("theta");
      if (isNum(th) && document.activeElement !== slider) slider.value = String(th);
      slider.setAttribute("aria-valuetext",
        `${fmtAngle(th)} degrees: t ${fmtMeasure(val("t"))} s, x ${fmtMeasure(val("x"))} m, ` +
        `y ${fmtMeasure(val("y"))} m, speed ${fmtMeasure(val("v"))} metres per second`);
    } else {
      slider.setAttribute("aria-valuetext", `${fmtAngle(Number(slider.value))} degrees, no probe shown`);
    }
  }

  applyPointerProbe() {
    const pt = this.pendingPointer;
    this.pendingPointer = null;
    if (!pt || !this.widget) return;
    let theta;
    try {
      theta = this.widget.probe_at(pt.px, pt.py);
    } catch {
      theta = undefined;
    }
    if (isNum(theta)) this.setProbe(theta);
  }

  // ----- readouts, descriptions, data table -----
  updateReadouts(r) {
    for (const el of this.$$("[data-readout]")) el.textContent = readoutText(el.dataset.readout, r, this.state.k);
  }

  updateDescriptions(r) {
    const t = (key) => readoutText(key, r);
    const p = r && r.params ? r.params : this.lastGood;
    const lg = this.lastGood;
    const desc = {
      trajectory:
        `Trajectory for V0 = ${fmtPlain(p.v0)} m/s, θ0 = ${fmtPlain(p.theta0)}°: ` +
        `asymptote by (11) ${t("asymptote.analytic")} m, RK4 ${t("asymptote.numeric")} m, exact ${t("asymptote.exact")} m; ` +
        `apex ${t("apex.analytic.y")} m at x = ${t("apex.analytic.x")} m; ` +
        `lands at L = ${t("impact.analytic.x")} m after ${t("impact.analytic.t")} s.` +
        (lg.vacuum ? " The vacuum parabola is overlaid." : "") +
        (lg.compare ? " Trajectories for θ0 = 20°, 50° and 80° are overlaid." : "") +
        " The data table under Results lists the points.",
      angle:
        `x(θ) as the slope falls from ${fmtPlain(p.theta0)}° through 0° (apex, x = ${t("apex.analytic.x")} m) ` +
        `and ${t("impact.analytic.theta")}° (impact, x = ${t("impact.analytic.x")} m) towards −90°, ` +
        `where x approaches ${t("asymptote.analytic")} m by (11) and ${t("asymptote.numeric")} m by RK4.`,
      approximation:
        `f(θ) = sinθ/cos²θ + ln tan(θ/2 + 45°) with f2 (α1 = ${t("working.alpha1")}, α2 = ${t("working.alpha2")}) ` +
        `from θ0 = ${fmtPlain(p.theta0)}° down to θ1 = ${t("working.theta1")}°, ` +
        `and f3 (β0 = ${t("working.beta0")}, β1 = ${t("working.beta1")}, β2 = ${t("working.beta2")}) below θ1.`,
      sweep:
        `Asymptote x_as against launch angle θ0 from 0° to 90° for V0 = ${fmtPlain(p.v0)} m/s, k = ${fmtPlain(p.k)} s²/m², ` +
        `by the exact quadrature and formulas (11), (12), (13). At θ0 = ${fmtPlain(p.theta0)}°: (11) ${t("asymptote.analytic")} m, ` +
        `(12) ${t("asymptote.formula12")} m, (13) ${t("asymptote.formula13")} m, exact ${t("asymptote.exact")} m.`,
    };
    for (const name of this.charts) {
      const el = this.$(`[data-desc="${name}"]`);
      if (el && el.textContent !== desc[name]) el.textContent = desc[name];
    }
  }

  updateTable() {
    const details = this.$('[data-section="data"]');
    if (!details || !details.open || !this.widget || typeof this.widget.points !== "function") return;
    let pts;
    try {
      pts = this.widget.points(TABLE_ROWS);
    } catch {
      pts = [];
    }
    const rows = [];
    for (const p of Array.isArray(pts) ? pts : []) {
      const tr = document.createElement("tr");
      for (const [key, f] of [["t", fmtMeasure], ["x", fmtMeasure], ["y", fmtMeasure], ["v", fmtMeasure], ["theta", fmtAngle],
        ["analytic_x", fmtMeasure], ["analytic_y", fmtMeasure], ["analytic_t", fmtMeasure]]) {
        const td = document.createElement("td");
        td.className = "num";
        td.textContent = f(getPath(p, key));
        tr.append(td);
      }
      rows.push(tr);
    }
    this.$("[data-points]").replaceChildren(...rows);
  }

  // ----- theme -----
  watchTheme() {
    if (typeof window.matchMedia !== "function") return;
    const mq = window.matchMedia("(prefers-color-scheme: dark)");
    const apply = () => {
      if (!this.widget || typeof this.widget.set_dark !== "function") return;
      try {
        this.widget.set_dark(Boolean(mq.matches));
      } catch {
        // older build: charts stay light
      }
    };
    apply();
    const onChange = () => {
      apply();
      this.redrawAll();
    };
    if (typeof mq.addEventListener === "function") this.listen(mq, "change", onChange);
  }

  redrawAll() {
    if (!this.widget) return;
    try {
      this.widget.redraw();
    } catch (e) {
      this.reportCalcError(e);
      return;
    }
    if (this.probeTheta !== null) this.setProbe(this.probeTheta);
  }

  // ----- canvas sizing (ResizeObserver + devicePixelRatio) -----
  resizeCanvases() {
    const dpr = window.devicePixelRatio || 1;
    let changed = false;
    for (const cv of Object.values(this.canvases)) {
      const rect = cv.getBoundingClientRect();
      if (rect.width < 1 || rect.height < 1) continue; // hidden: keep the old size
      const w = Math.max(1, Math.round(rect.width * dpr));
      const h = Math.max(1, Math.round(rect.height * dpr));
      if (cv.width !== w || cv.height !== h) {
        cv.width = w;
        cv.height = h;
        changed = true;
      }
    }
    if (dpr !== this.pixelRatio) {
      this.pixelRatio = dpr;
      if (this.widget) this.widget.set_pixel_ratio(dpr);
      changed = true;
    }
    return changed;
  }

  watchSizes() {
    const dirty = () => {
      this.sizeDirty = true;
      this.schedule();
    };
    if (typeof ResizeObserver === "function") {
      this.resizeObserver = new ResizeObserver(dirty);
      for (const cv of Object.values(this.canvases)) this.resizeObserver.observe(cv);
    }
    this.listen(window, "resize", dirty);
    this.watchPixelRatio();
  }

  watchPixelRatio() {
    if (typeof window.matchMedia !== "function" || this.destroyed) return;
    const mq = window.matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    const onChange = () => {
      if (this.destroyed) return;
      this.sizeDirty = true;
      this.schedule();
      this.watchPixelRatio(); // re-arm for the new ratio
    };
    if (typeof mq.addEventListener === "function") this.listen(mq, "change", onChange, { once: true });
  }

  // ----- render loop: every change schedules at most one frame -----
  requestRender() {
    this.paramsDirty = true;
    this.schedule();
  }

  schedule() {
    if (this.frameRequested || this.destroyed) return;
    this.frameRequested = true;
    requestAnimationFrame(() => this.frame());
  }

  frame() {
    this.frameRequested = false;
    if (!this.widget || this.destroyed) return;
    let resized = false;
    if (this.sizeDirty) {
      this.sizeDirty = false;
      resized = this.resizeCanvases();
    }
    if (this.paramsDirty) {
      this.paramsDirty = false;
      this.compute();
    } else if (resized) {
      this.redrawAll();
    }
    if (this.pendingPointer) this.applyPointerProbe();
  }

  reportCalcError(e) {
    const text = errorText(e);
    const param = PARAM_NAMES.find((n) => text.startsWith(`${n} `));
    if (param) this.setFieldError(param, text);
    else this.setMessage("calc", {
      title: "The calculation failed:",
      text: `${text}. The last valid result is still shown; change a value or press Reset.`,
      dismissible: true,
    });
  }

  /** Push the current state to the widget; on failure restore the last good state. */
  compute() {
    const s = this.state;
    const params = {
      v0: s.v0, theta0: s.theta0, k: s.k, g: s.g,
      vacuum: Boolean(s.vacuum), compare: Boolean(s.compare),
    };
    let r;
    try {
      r = this.widget.set(params);
    } catch (e) {
      this.reportCalcError(e);
      Object.assign(this.state, this.lastGood);
      const active = document.activeElement;
      this.syncControls(active && active.type === "number" && this.root.contains(active) ? active : null);
      return;
    }
    this.result = r;
    this.lastGood = { ...params };
    this.setMessage("calc", null);
    this.updateReadouts(r);
    this.updateDescriptions(r);
    this.syncPresetButtons();
    const probe = this.slider("probe");
    if (probe) probe.max = String(params.theta0);
    if (this.probeTheta !== null) this.setProbe(Math.min(this.probeTheta, params.theta0));
    else this.showProbe(undefined);
    this.updateTable();
    this.scheduleLiveSummary();
    this.root.dataset.state = "ready";
    const detail = { params: { ...this.lastGood }, result: r };
    if (typeof this.options.onChange === "function") {
      try {
        this.options.onChange(detail);
      } catch (e) {
        // a caller's bug must not break the widget; report it like any uncaught error
        setTimeout(() => {
          throw e;
        });
      }
    }
    this.root.dispatchEvent(new CustomEvent("projectile-change", { detail }));
  }
}

// ---------------------------------------------------------------------------
// Public API
// ---------------------------------------------------------------------------

/** Validate a params object; returns {values} or throws an Error naming the bad parameter. */
function validateParams(params, { allowOptions = false } = {}) {
  if (params === undefined || params === null) return {};
  if (typeof params !== "object") throw new TypeError("params must be an object");
  const values = {};
  for (const [key, value] of Object.entries(params)) {
    if (PARAMS[key]) {
      const problem = checkValue(key, value);
      if (problem) throw new RangeError(problem);
      values[key] = value;
    } else if (FLAGS.includes(key)) {
      if (typeof value !== "boolean") throw new TypeError(`${key} must be true or false`);
      values[key] = value;
    } else if (!(allowOptions && (key === "charts" || key === "onChange"))) {
      throw new TypeError(`unknown parameter ${key}: expected one of ${[...PARAM_NAMES, ...FLAGS].join(", ")}`);
    }
  }
  return values;
}

function validateCharts(charts) {
  if (charts === undefined) return [...CHARTS];
  if (!Array.isArray(charts)) throw new TypeError(`charts must be an array, a subset of ${CHARTS.join(", ")}`);
  for (const c of charts) {
    if (!CHARTS.includes(c)) throw new RangeError(`charts: unknown chart ${String(c)}, expected a subset of ${CHARTS.join(", ")}`);
  }
  // keep the canonical order, drop duplicates
  return CHARTS.filter((c) => charts.includes(c));
}

/**
 * Build a widget inside `element`.
 *
 * options: {v0, theta0, k, g, vacuum, compare, charts, onChange}
 *   charts    subset of ["trajectory", "angle", "approximation", "sweep"] (default: all)
 *   onChange  called with {params, result} after every successful recompute
 *             (the element also receives a "projectile-change" CustomEvent)
 *
 * Returns a handle {set(params), get(), destroy(), ready, element}:
 *   set(params)  validates (throws an Error naming the parameter; state kept), then redraws
 *   get()        the current parameters {v0, theta0, k, g, vacuum, compare}
 *   destroy()    removes the DOM, listeners and the wasm instance
 *   ready        Promise<boolean>: true once the first result is drawn,
 *                false if WebAssembly could not be loaded
 */
export function mount(element, options = {}) {
  if (!element || typeof element.appendChild !== "function") throw new TypeError("mount: element must be a DOM element");
  if (element.classList.contains("pw")) throw new Error("mount: this element already holds a widget; destroy() it first");
  const values = validateParams(options, { allowOptions: true });
  const charts = validateCharts(options.charts);
  const inst = new Instance(element, { values, charts, onChange: options.onChange });
  const handle = {
    element,
    ready: inst.ready,
    set(params) {
      if (inst.destroyed) throw new Error("set: the widget was destroyed");
      const v = validateParams(params);
      inst.applyValues(v);
      return { ...inst.state };
    },
    get() {
      const s = inst.state;
      return { v0: s.v0, theta0: s.theta0, k: s.k, g: s.g, vacuum: Boolean(s.vacuum), compare: Boolean(s.compare) };
    },
    destroy() {
      inst.destroy();
    },
  };
  return Object.freeze(handle);
}
