// Projectile motion with quadratic drag: page logic (ES module, no dependencies).
//
// Sections: parameters & state · number parsing/validation · formatting ·
// messages · URL state · controls · readouts & descriptions · canvas sizing ·
// render loop · start-up.
//
// Rule: nothing from the URL or from an input ever becomes HTML. All text is
// written with textContent; elements are built with createElement.

// ---------------------------------------------------------------------------
// Parameters & state
// ---------------------------------------------------------------------------

/** Supported UI domain for each parameter (inclusive). */
const PARAMS = {
  v0: { label: "v0", unit: "m/s", spoken: "metres per second", min: 1, max: 300 },
  theta0: { label: "theta0", unit: "deg", spoken: "degrees", min: 0.5, max: 89.5 },
  k: { label: "k", unit: "s²/m²", spoken: "seconds squared per metre squared", min: 1e-5, max: 0.1, log: true },
  g: { label: "g", unit: "m/s²", spoken: "metres per second squared", min: 0.1, max: 100 },
};
const PARAM_NAMES = Object.keys(PARAMS);
const FLAGS = ["vacuum", "compare"];

/** Paper's Figure 4 launch. */
const DEFAULTS = Object.freeze({ v0: 120, theta0: 45, k: 0.000625, g: 9.81, vacuum: false, compare: false });

/** Paper's examples (section 5, figures 5–7). */
const PRESETS = {
  baseball: { k: 0.000625, v0: 120 },
  tennis: { k: 0.002, v0: 70 },
  badminton: { k: 0.022, v0: 117 },
};
const GRAVITY = { earth: 9.81, moon: 1.62, mars: 3.71 };

const CHARTS = ["trajectory", "angle", "approximation", "sweep"];

const state = { ...DEFAULTS };      // current valid parameters
let lastGood = { ...DEFAULTS };     // last parameters the widget accepted
let result = null;                  // last object returned by Widget.set()
let wasm = null;                    // the loaded module
let widget = null;                  // Widget instance
const canvases = {};                // name -> HTMLCanvasElement

const $ = (sel, root = document) => root.querySelector(sel);
const $$ = (sel, root = document) => Array.from(root.querySelectorAll(sel));

// ---------------------------------------------------------------------------
// Number parsing and validation
// ---------------------------------------------------------------------------

const NUMBER_RE = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;

/** Strictly parse a decimal number; returns NaN for anything else. */
function parseNumber(text) {
  if (typeof text !== "string") return NaN;
  const t = text.trim();
  if (!NUMBER_RE.test(t)) return NaN;
  return Number(t);
}

function rangeText(name) {
  const p = PARAMS[name];
  return `between ${fmtPlain(p.min)} and ${fmtPlain(p.max)} ${p.unit}`;
}

/** Returns null if `value` is acceptable for parameter `name`, else a message. */
function checkValue(name, value, raw) {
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

// ---------------------------------------------------------------------------
// Formatting (defensive: never NaN / Infinity / undefined)
// ---------------------------------------------------------------------------

const DASH = "—";
const isNum = (x) => typeof x === "number" && Number.isFinite(x);

function noNegZero(s) {
  return /^-0(?:\.0*)?$/.test(s) ? s.slice(1) : s;
}

/** Plain short number for messages and input fields (up to 6 significant digits). */
function fmtPlain(x) {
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
function readoutText(key, r) {
  if (key === "vterm") return fmtVterm(state.k);
  if (!r) return DASH;
  const err = key.match(/^asymptote\.(\w+)\.error$/);
  if (err) return fmtPercent(relError(r, err[1]));
  const v = getPath(r, key);
  if (key.startsWith("working.")) return key === "working.theta1" ? fmtAngle(v) : fmtCoef(v);
  if (key.endsWith(".theta")) return fmtAngle(v);
  return fmtMeasure(v);
}

// ---------------------------------------------------------------------------
// Messages: inline field errors, the page alert banner, the live summary
// ---------------------------------------------------------------------------

function setFieldError(name, message) {
  const box = $(`#${name}-error`);
  const field = numberField(name);
  if (!box || !field) return;
  if (message) {
    box.textContent = message;
    box.hidden = false;
    field.setAttribute("aria-invalid", "true");
  } else {
    box.textContent = "";
    box.hidden = true;
    field.removeAttribute("aria-invalid");
  }
}

const appMessages = new Map(); // key -> {title, items}

/** Show (or with null, clear) one message in the page alert area. */
function setAppMessage(key, message) {
  if (message) appMessages.set(key, message);
  else appMessages.delete(key);
  renderAppMessages();
}

function renderAppMessages() {
  const box = $("#app-alert");
  box.replaceChildren();
  for (const [key, msg] of appMessages) {
    const wrap = document.createElement("div");
    wrap.className = "banner-item";
    const p = document.createElement("p");
    const strong = document.createElement("strong");
    strong.textContent = msg.title;
    p.append(strong);
    if (msg.text) p.append(" ", msg.text);
    wrap.append(p);
    if (msg.items && msg.items.length) {
      const ul = document.createElement("ul");
      for (const item of msg.items) {
        const li = document.createElement("li");
        li.textContent = item;
        ul.append(li);
      }
      wrap.append(ul);
    }
    if (msg.dismissible) {
      const b = document.createElement("button");
      b.type = "button";
      b.textContent = "Dismiss";
      b.addEventListener("click", () => setAppMessage(key, null));
      wrap.append(b);
    }
    box.append(wrap);
  }
  box.hidden = appMessages.size === 0;
}

let liveTimer = 0;
function scheduleLiveSummary() {
  clearTimeout(liveTimer);
  liveTimer = setTimeout(() => {
    const r = result;
    if (!r) return;
    $("#live-summary").textContent =
      `Asymptote ${readoutText("asymptote.analytic", r)} m by formula (11), ` +
      `${readoutText("asymptote.exact", r)} m exact. ` +
      `Height ${readoutText("apex.exact.y", r)} m, range ${readoutText("impact.exact.x", r)} m, ` +
      `flight time ${readoutText("impact.exact.t", r)} s.`;
  }, 500);
}

// ---------------------------------------------------------------------------
// URL state
// ---------------------------------------------------------------------------

function parseFlag(text) {
  const t = text.trim().toLowerCase();
  if (t === "1" || t === "true" || t === "on" || t === "yes" || t === "") return true;
  if (t === "0" || t === "false" || t === "off" || t === "no") return false;
  return null;
}

/** Read query parameters into `state`. Returns the list of ignored ones (name — reason). */
function readUrl() {
  const ignored = [];
  let params;
  try {
    params = new URLSearchParams(window.location.search);
  } catch {
    return ignored;
  }
  for (const name of PARAM_NAMES) {
    if (!params.has(name)) continue;
    const raw = params.get(name);
    const value = parseNumber(raw);
    const problem = checkValue(name, value, raw);
    if (problem) {
      const why = raw.trim() === "" ? "empty" : Number.isNaN(value) ? "not a number" : `not ${rangeText(name)}`;
      ignored.push(`${name}: ${why}, using ${fmtPlain(DEFAULTS[name])}`);
    } else {
      state[name] = value;
    }
  }
  for (const name of FLAGS) {
    if (!params.has(name)) continue;
    const v = parseFlag(params.get(name));
    if (v === null) ignored.push(`${name}: expected 1 or 0, using ${DEFAULTS[name] ? 1 : 0}`);
    else state[name] = v;
  }
  if (params.has("embed")) {
    const v = parseFlag(params.get("embed"));
    if (v === null) ignored.push("embed: expected 1 or 0");
    else document.documentElement.classList.toggle("embed", v);
  }
  return ignored;
}

let urlTimer = 0;
function scheduleUrlSync() {
  clearTimeout(urlTimer);
  urlTimer = setTimeout(writeUrl, 250);
}

function writeUrl() {
  try {
    const params = new URLSearchParams(window.location.search);
    for (const name of PARAM_NAMES) params.set(name, String(lastGood[name]));
    for (const name of FLAGS) {
      if (lastGood[name]) params.set(name, "1");
      else params.delete(name);
    }
    const url = `${window.location.pathname}?${params.toString()}${window.location.hash}`;
    if (url !== `${window.location.pathname}${window.location.search}${window.location.hash}`) {
      history.replaceState(history.state, "", url);
    }
  } catch {
    // e.g. sandboxed iframe with an opaque origin: the URL simply stays as it is.
  }
}

// ---------------------------------------------------------------------------
// Controls
// ---------------------------------------------------------------------------

const numberField = (name) => $(`input[type=number][name=${name}]`);
const slider = (name) => $(`input[type=range][name=${name}]`);
const checkbox = (name) => $(`input[type=checkbox][name=${name}]`);

function sliderValueOf(name, value) {
  return PARAMS[name].log ? Math.log10(value) : value;
}

function valueFromSlider(name, el) {
  const v = Number(el.value);
  // log slider: keep k to 3 significant digits so the field reads cleanly
  return PARAMS[name].log ? Number((10 ** v).toPrecision(3)) : v;
}

function valueText(name, value) {
  const p = PARAMS[name];
  let t = `${fmtPlain(value)} ${p.spoken}`;
  if (name === "k") t += `, terminal speed ${fmtVterm(value)} metres per second`;
  return t;
}

/** Copy state into the controls. `skipField` is a number field the user is typing in. */
function syncControls(skipField = null) {
  for (const name of PARAM_NAMES) {
    const field = numberField(name);
    if (field !== skipField) field.value = fmtPlain(state[name]);
    const s = slider(name);
    s.value = String(sliderValueOf(name, state[name]));
    s.setAttribute("aria-valuetext", valueText(name, state[name]));
  }
  for (const name of FLAGS) checkbox(name).checked = Boolean(state[name]);
  const vterm = $('[data-readout="vterm"]');
  if (vterm) vterm.textContent = readoutText("vterm", null);
  syncPresetButtons();
}

function syncPresetButtons() {
  for (const b of $$("[data-preset]")) {
    const p = PRESETS[b.dataset.preset];
    b.setAttribute("aria-pressed", String(Boolean(p) && p.k === state.k && p.v0 === state.v0));
  }
  for (const b of $$("[data-gravity]")) {
    b.setAttribute("aria-pressed", String(GRAVITY[b.dataset.gravity] === state.g));
  }
}

/** Apply a set of valid values (from a preset, reset, …) and redraw. */
function applyValues(values) {
  for (const [name, v] of Object.entries(values)) {
    state[name] = v;
    if (PARAMS[name]) setFieldError(name, null);
  }
  syncControls();
  requestRender();
}

function wireControls() {
  for (const name of PARAM_NAMES) {
    slider(name).addEventListener("input", (ev) => {
      const v = valueFromSlider(name, ev.currentTarget);
      if (checkValue(name, v) !== null) return;
      state[name] = v;
      setFieldError(name, null);
      syncControls();
      requestRender();
    });
    numberField(name).addEventListener("input", (ev) => {
      const field = ev.currentTarget;
      const raw = field.value;
      const value = parseNumber(raw);
      // Chromium reports unparsable text (e.g. "1e400", "1e") as "" with badInput.
      const problem = field.validity && field.validity.badInput
        ? `${PARAMS[name].label} must be a number ${rangeText(name)}.`
        : checkValue(name, value, raw);
      setFieldError(name, problem);
      if (problem) return; // keep the last valid state drawn
      state[name] = value;
      syncControls(field);
      requestRender();
    });
    numberField(name).addEventListener("change", (ev) => {
      // on commit (Enter / blur) show the canonical form of a valid value
      if (!ev.currentTarget.hasAttribute("aria-invalid")) ev.currentTarget.value = fmtPlain(state[name]);
    });
  }
  for (const name of FLAGS) {
    checkbox(name).addEventListener("change", (ev) => {
      state[name] = ev.currentTarget.checked;
      requestRender();
    });
  }
  for (const b of $$("[data-preset]")) {
    b.addEventListener("click", () => {
      const p = PRESETS[b.dataset.preset];
      if (p) applyValues(p);
    });
  }
  for (const b of $$("[data-gravity]")) {
    b.addEventListener("click", () => {
      const g = GRAVITY[b.dataset.gravity];
      if (g) applyValues({ g });
    });
  }
  $("#reset").addEventListener("click", () => {
    applyValues({ ...DEFAULTS });
    setAppMessage("calc", null);
  });
  $("#download-csv").addEventListener("click", downloadCsv);
  $("#controls").addEventListener("submit", (ev) => ev.preventDefault());
}

function setControlsDisabled(disabled) {
  for (const el of $$("#controls input, #controls button")) el.disabled = disabled;
}

function downloadCsv() {
  if (!widget) return;
  let text;
  try {
    text = widget.csv();
  } catch (e) {
    setAppMessage("calc", { title: "CSV export failed:", text: errorText(e), dismissible: true });
    return;
  }
  const blob = new Blob([text], { type: "text/csv" });
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url;
  a.download = `trajectory_v0-${fmtPlain(lastGood.v0)}_theta0-${fmtPlain(lastGood.theta0)}_k-${fmtPlain(lastGood.k)}_g-${fmtPlain(lastGood.g)}.csv`;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

// ---------------------------------------------------------------------------
// Readouts and text alternatives for the charts
// ---------------------------------------------------------------------------

function updateReadouts(r) {
  for (const el of $$("[data-readout]")) {
    el.textContent = readoutText(el.dataset.readout, r);
  }
}

function updateDescriptions(r) {
  const t = (key) => readoutText(key, r);
  const p = r && r.params ? r.params : lastGood;
  const desc = {
    trajectory:
      `Trajectory for V0 = ${fmtPlain(p.v0)} m/s, θ0 = ${fmtPlain(p.theta0)}°: ` +
      `asymptote by (11) ${t("asymptote.analytic")} m, RK4 ${t("asymptote.numeric")} m, exact ${t("asymptote.exact")} m; ` +
      `apex ${t("apex.analytic.y")} m at x = ${t("apex.analytic.x")} m; ` +
      `lands at L = ${t("impact.analytic.x")} m after ${t("impact.analytic.t")} s.` +
      (lastGood.vacuum ? " The vacuum parabola is overlaid." : "") +
      (lastGood.compare ? " Trajectories for θ0 = 20°, 50° and 80° are overlaid." : ""),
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
  for (const name of CHARTS) {
    const el = $(`[data-desc="${name}"]`);
    if (el) el.textContent = desc[name];
  }
}

// ---------------------------------------------------------------------------
// Canvas sizing (ResizeObserver + devicePixelRatio)
// ---------------------------------------------------------------------------

let pixelRatio = 0;
let sizeDirty = true;

/** Match each canvas's backing store to its CSS size × dpr. Returns true if anything changed. */
function resizeCanvases() {
  const dpr = window.devicePixelRatio || 1;
  let changed = false;
  for (const cv of Object.values(canvases)) {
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
  if (dpr !== pixelRatio) {
    pixelRatio = dpr;
    if (widget) widget.set_pixel_ratio(dpr);
    changed = true;
  }
  return changed;
}

function watchSizes() {
  if (typeof ResizeObserver === "function") {
    const ro = new ResizeObserver(() => {
      sizeDirty = true;
      schedule();
    });
    for (const cv of Object.values(canvases)) ro.observe(cv);
  }
  window.addEventListener("resize", () => {
    sizeDirty = true;
    schedule();
  });
  watchPixelRatio();
}

function watchPixelRatio() {
  if (typeof window.matchMedia !== "function") return;
  const mq = window.matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
  const onChange = () => {
    sizeDirty = true;
    schedule();
    watchPixelRatio(); // re-arm for the new ratio
  };
  if (typeof mq.addEventListener === "function") mq.addEventListener("change", onChange, { once: true });
}

// ---------------------------------------------------------------------------
// Render loop: every change schedules at most one frame
// ---------------------------------------------------------------------------

let frameRequested = false;
let paramsDirty = true;

function requestRender() {
  paramsDirty = true;
  schedule();
}

function schedule() {
  if (frameRequested) return;
  frameRequested = true;
  requestAnimationFrame(frame);
}

function frame() {
  frameRequested = false;
  if (!widget) return;
  let resized = false;
  if (sizeDirty) {
    sizeDirty = false;
    resized = resizeCanvases();
  }
  if (paramsDirty) {
    paramsDirty = false;
    compute();
  } else if (resized) {
    try {
      widget.redraw();
    } catch (e) {
      reportCalcError(e);
    }
  }
}

function errorText(e) {
  if (e && typeof e.message === "string" && e.message) return e.message;
  const s = String(e);
  return s && s !== "[object Object]" ? s : "unknown error";
}

function reportCalcError(e) {
  const text = errorText(e);
  const param = PARAM_NAMES.find((n) => text.startsWith(`${n} `));
  if (param) setFieldError(param, text);
  else setAppMessage("calc", {
    title: "The calculation failed:",
    text: `${text}. The last valid result is still shown; change a value or press Reset.`,
    dismissible: true,
  });
}

/** Push the current state to the widget; on failure restore the last good state. */
function compute() {
  const params = {
    v0: state.v0, theta0: state.theta0, k: state.k, g: state.g,
    vacuum: Boolean(state.vacuum), compare: Boolean(state.compare),
  };
  let r;
  try {
    r = widget.set(params);
  } catch (e) {
    reportCalcError(e);
    Object.assign(state, lastGood);
    syncControls(document.activeElement && document.activeElement.type === "number" ? document.activeElement : null);
    return;
  }
  result = r;
  lastGood = { ...params };
  setAppMessage("calc", null);
  updateReadouts(r);
  updateDescriptions(r);
  syncPresetButtons();
  scheduleUrlSync();
  scheduleLiveSummary();
  document.documentElement.dataset.app = "ready";
}

// ---------------------------------------------------------------------------
// Start-up
// ---------------------------------------------------------------------------

async function loadWasm() {
  if (typeof WebAssembly !== "object" || typeof WebAssembly.instantiate !== "function") {
    throw new Error("this browser does not support WebAssembly");
  }
  const mod = await import("./pkg/projectile_widget.js");
  await mod.default();
  return mod;
}

async function main() {
  const ignored = readUrl();
  if (ignored.length) {
    setAppMessage("url", {
      title: "Some URL parameters were ignored:",
      text: "they were not valid numbers in the supported range, so defaults are used.",
      items: ignored,
      dismissible: true,
    });
  }
  syncControls();
  wireControls();
  for (const name of CHARTS) {
    const cv = $(`canvas[data-chart="${name}"]`);
    if (cv) canvases[name] = cv;
  }

  try {
    wasm = await loadWasm();
    widget = new wasm.Widget(canvases);
  } catch (e) {
    document.documentElement.dataset.app = "error";
    setAppMessage("load", {
      title: "The simulation could not be started.",
      text: `WebAssembly failed to load (${errorText(e)}). Please try a current version of Firefox, Chrome, Edge or Safari, and reload the page.`,
    });
    setControlsDisabled(true);
    for (const el of $$("[data-desc]")) el.textContent = "Chart unavailable: the simulation did not load.";
    return;
  }

  watchSizes();
  sizeDirty = false;
  resizeCanvases();      // backing stores and pixel ratio before the first draw
  paramsDirty = false;
  compute();
  if (!result) document.documentElement.dataset.app = "error";
  writeUrl();            // replace hostile/invalid query parameters right away
}

main();
