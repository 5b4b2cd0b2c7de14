// mount(), solve() and fit(): the public API's functions (www/widget.js re-exports them and
// defines <projectile-widget>). The page imports this module, not widget.js, so the
// element's code (js/element.js) stays out of the page's first load.
import { Instance, stateOf } from "./instance.js";
import { chooseLocale } from "./locale.js";
import { CHARTS, DEFAULTS, FLAGS, PARAM_NAMES, validateCharts, validateParams } from "./params.js";
import { ownCopy } from "./own.js";
import { lockOf, lockedChange } from "./task.js";
import { english } from "./text.js";
import { isTrap, loadWasm, restartWasm } from "./wasm.js";
import { modelsOf } from "./when-used.js";

/** The handle's hook that shows a problem {param, reason, …} in the widget (js/element.js). */
export const SHOW_PROBLEM = Symbol("show a problem");

/**
 * solve(params) -> Promise of the solve() object (the schema of src/solution.rs): the
 * three models of one launch, no drawing, and with air `models.<name>`, the literature's
 * models (from the on-demand module, js/models.js, loaded on the first call; not in the
 * self-contained builds, which carry no such module). Rejects with the typed errors of the wasm.
 */
export async function solve(params) {
  // Read in plain JS first: a caller's exception is a typed `bad-input` error, never a trap.
  const input = ownCopy(params);
  const wasm = await loadWasm(english);
  let r;
  try {
    r = wasm.solve(input);
  } catch (e) {
    if (!isTrap(e)) throw e;
    // A trap (a bug): the page gets a fresh instance; this call is not retried.
    restartWasm(wasm, english).catch(() => {});
    throw Object.assign(new Error(english.t("error.solve.restarted")), { param: "solve", reason: "restarted" });
  }
  if (r.model === "drag") {
    try {
      r.models = await modelsOf(r.params);
    } catch (e) {
      if (!e || e.reason !== "unavailable") throw e; // a self-contained build has no on-demand module, so no models
    }
  }
  return r;
}

/**
 * fit({points: [{t, x, y}, …], free: ["v0", "theta0", "k"], fixed: {g, h0}}) -> Promise of the
 * fitted flight (docs/lab.md): params, sigma, correlation, rms, residuals, iterations, vacuum,
 * comparison. Loads the lab's own module on its first call; rejects with typed errors.
 */
export const fit = (question) => import("./lab.js").then((m) => m.fit(question));

export { CHARTS, DEFAULTS, FLAGS, PARAM_NAMES };

/**
 * Build a widget inside `element`.
 *
 * options: {v0, theta0, k, g, h0, vacuum, compare, twoterm, charts, locale, onChange, task, lock}
 *   charts    subset of CHARTS (default: all)
 *   locale    a language of js/locales.js ("ru", "de-AT", …); an unknown one is
 *             ignored and the browser's languages decide, then English
 *   onChange  called with {params, result} after every successful recompute
 *             (the element also receives a "projectile-change" CustomEvent)
 *   task      a challenge, {task: "hit" | "predict" | "best-angle", seed, tries, …} or its
 *             query ("hit&seed=7"); each answer raises "projectile-score" (docs/challenges.md)
 *   lock      parameters fixed at their values: ["v0", "g"] or "v0,g"
 *
 * Returns a handle {set(params), get(), destroy(), ready, element}:
 *   set(params)  validates (throws an Error with param, reason, value, min, max
 *                and a message naming the parameter; state kept), then redraws
 *   get()        the current parameters {v0, theta0, k, g, h0, vacuum, compare, twoterm}
 *   destroy()    removes the DOM, listeners and the wasm instance
 *   ready        Promise<boolean>: true once the first result is drawn,
 *                false if WebAssembly could not be loaded
 */
export function mount(element, options = {}) {
  // An Element (nodeType 1, from any frame): not null, a text node or a plain object.
  if (!element || typeof element !== "object" || element.nodeType !== 1 || typeof element.appendChild !== "function") {
    throw Object.assign(new TypeError("mount: element must be a DOM element"), { param: "element", reason: "wrong-type" });
  }
  if (element.classList.contains("pw")) {
    throw Object.assign(new Error("mount: this element already holds a widget; destroy() it first"), { param: "element", reason: "in-use" });
  }
  if (options === null || typeof options !== "object") {
    throw Object.assign(new TypeError("mount: options must be an object (or left out)"), { param: "options", reason: "wrong-type" });
  }
  const text = english; // API errors are thrown at once, in English
  const given = options;
  options = ownCopy(options); // own names only, each read once
  const values = validateParams(options, text, ["charts", "onChange", "locale", "task", "lock"]);
  const charts = validateCharts(options.charts, text);
  const { code } = chooseLocale({ option: options.locale, languages: navigator.languages || [] });
  const locked = lockOf(options.lock);
  const inst = new Instance(element, { values, charts, onChange: options.onChange, locale: code, locked,
    // a task's settings object, copied as the options are (ownCopy empties nested objects)
    task: typeof options.task === "object" ? ownCopy(Object.getOwnPropertyDescriptor(given, "task").value) : options.task });
  let reading = false; // inside validateParams: a getter of `params` runs caller code
  const reentrant = (key) => Object.assign(new Error(text.t(key)), { param: "set", reason: "reentrant" });
  return Object.freeze({
    element,
    locale: code,
    locked: inst.locked,
    ready: inst.ready,
    set(params) {
      if (inst.destroyed) throw Object.assign(new Error("set: the widget was destroyed"), { param: "widget", reason: "destroyed" });
      // A getter that calls set() again, or an onChange (a projectile-change listener) that
      // calls it: refused with a clear error, so that one set() never runs inside another.
      if (reading) throw reentrant("error.set.reentrant");
      if (inst.notifying) throw reentrant("error.set.in_change");
      let values;
      reading = true;
      try {
        values = validateParams(params, text);
      } finally {
        reading = false;
      }
      const refused = lockedChange(values, inst.locked, inst.state);
      if (refused) throw refused;
      inst.applyValues(values);
      return { ...inst.state };
    },
    get: () => stateOf(inst.state),
    /** fit(question) with this widget's g unless given. */
    fit: (q) => fit({ ...q, fixed: { g: inst.state.g, ...(q && q.fixed) } }),
    destroy: () => inst.destroy(),
    /** Show a problem {param, reason, …} as a bad typed value would be (for <projectile-widget>). */
    [SHOW_PROBLEM]: (p) => inst.showProblem(p),
  });
}

