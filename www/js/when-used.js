// What a widget (js/instance.js) wires at build but loads on first use: the zoom, the
// flight in motion, the kept flights, presentation, the lab, the models, the results panel's
// tables and the audio trace. Each sets its field of the instance (`zoom`, `flight`, `kept`,
// `presentation`, `results`) once its module is there, null until then; the press that asked
// for it is replayed (demand.js).
import { once, onFirstUse } from "./demand.js";
import { errorText } from "./dom.js";
import { getPath } from "./format.js";
import { validateParams } from "./params.js";
import { updateReadouts } from "./readouts.js";

/**
 * Zoom (zoom.js): null until first used, by its buttons, their keys, Ctrl + wheel or a
 * press on the chart. The chart's listeners are registered here, before the probe's,
 * and hand each event to the zoom once it is loaded (the first one when it arrives).
 */
export function wireZoom(inst, canvas) {
  const { scope } = inst;
  const group = scope.$("[data-zoom]");
  inst.zoom = null;
  if (!canvas || !group) return;
  let on = null; // the zoom's canvas handlers
  let waiting = null; // the chart's events while the zoom loads, handed to it in order
  const load = once(() => import("./zoom.js").then(({ Zoom }) => {
    if (inst.zoom || scope.destroyed) return;
    const zoom = new Zoom(scope, () => inst.widget, () => inst.flight?.redraw());
    zoom.wire(canvas);
    on = zoom.handlers(canvas);
    inst.zoom = zoom;
    zoom.sync();
    for (const [type, ev] of waiting || []) on[type](ev);
    waiting = null;
  }));
  const start = () => {
    waiting ||= [];
    load().catch(() => {
      waiting = null;
    });
  };
  const hand = (type) => (ev) => {
    if (on) on[type](ev);
    else if (type === "pointerdown" || (type === "wheel" && (ev.ctrlKey || ev.metaKey))) {
      if (type === "wheel") ev.preventDefault(); // a pinch: not the page's own zoom
      start();
      waiting.push([type, ev]);
    } else if (waiting) waiting.push([type, ev]);
  };
  scope.listen(canvas, "wheel", hand("wheel"), { passive: false });
  scope.listen(canvas, "pointerenter", () => load().catch(() => {}), { once: true });
  for (const type of ["pointerdown", "pointermove", "pointerup", "pointercancel", "pointerleave"]) scope.listen(canvas, type, hand(type));
  onFirstUse(scope, ["zoom-in", "zoom-out", "zoom-reset"].map((a) => scope.$(`[data-action="${a}"]`)), () => Boolean(on), load);
  scope.listen(group, "keydown", (ev) => {
    if (on || !["+", "=", "-", "0", "ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown"].includes(ev.key)) return;
    ev.preventDefault();
    load().then(() => group.dispatchEvent(new KeyboardEvent("keydown", { key: ev.key, bubbles: true })), () => {});
  });
}

/**
 * The flight in motion, the kept flights and presentation: null until their buttons are
 * first pressed, then loaded, wired and the press replayed (demand.js).
 */
export function wireOnDemand(inst) {
  const { scope, text } = inst;
  const widget = () => inst.widget;
  const buttons = (...actions) => actions.map((a) => scope.$(`[data-action="${a}"]`));
  inst.flight = null;
  onFirstUse(scope, buttons("play", "slow", "step", "animate"), () => Boolean(inst.flight), once(() => import("./flight.js").then(({ Flight }) => {
    if (inst.flight || scope.destroyed) return;
    inst.flight = new Flight(scope, text, widget, () =>
      getPath(inst.result, "impact.numeric.t") || getPath(inst.result, "vacuum.impact.t") || 0);
    inst.flight.wire(inst.canvases.trajectory);
    inst.flight.relaunch();
  })));
  inst.kept = null;
  onFirstUse(scope, buttons("keep", "clear-kept"), () => Boolean(inst.kept), once(() => Promise.all([import("./kept.js"), text.more()]).then(([{ KeptFlights }]) => {
    if (inst.kept || scope.destroyed) return;
    inst.kept = new KeptFlights(scope, text, widget);
    inst.kept.wire();
  })));
  inst.presentation = null;
  const full = scope.$('[data-action="fullscreen"]');
  if (full && typeof inst.root.requestFullscreen !== "function") {
    full.hidden = true; // no Fullscreen API (an iframe without allowfullscreen, say)
    return;
  }
  onFirstUse(scope, [full], () => Boolean(inst.presentation), once(() => import("./present.js").then(({ Presentation, presentScale }) => {
    if (inst.presentation || scope.destroyed) return;
    inst.presentScale = presentScale;
    inst.presentation = new Presentation(scope, text, () => {
      inst.surface.sizeDirty = true; // new sizes, and the charts' type scale
      inst.surface.schedule();
    });
    inst.presentation.wire();
  })));
}

/**
 * The lab (js/lab-panel.js, its words and its wasm) and the models (js/models-panel.js, on
 * the same wasm) load on the first press of their buttons.
 */
export function wireLab(inst) {
  const { scope, text } = inst;
  const open = (b, load) => b?.addEventListener("click", () => load(b).catch((e) =>
    inst.messages.alert("calc", { title: text.t(`action.${b.dataset.action}`), text: errorText(e, text), dismissible: true })));
  open(scope.$('[data-action="lab"]'), (b) => import("./lab-panel.js").then((m) => m.openLab(inst, b, validateParams)));
  open(scope.$('[data-action="models"]'), (b) => import("./models-panel.js").then((m) => m.openModels(inst, b)));
}

/** How far outside the viewport the results panel counts as seen (as the charts, lazy.js). */
const RESULTS_MARGIN = 200;

/**
 * The results panel's tables, data table and working (markup-results.js and their words,
 * i18n-more/): built when the panel first comes within RESULTS_MARGIN px of the screen, before
 * printing, on `document.dispatchEvent(new Event("projectile-build-all"))` (a script that
 * reads the tables; the tests), or at once without IntersectionObserver. Until
 * then the panel is its heading, marked [data-pending]; `inst.results` is null, then {table()}.
 */
export function wireResults(inst) {
  const { scope, text } = inst;
  const panel = scope.$("[data-results]");
  inst.results = null;
  if (!panel) return;
  panel.dataset.pending = "";
  let io = null;
  const build = once(() => Promise.all([import("./markup-results.js"), text.more()]).then(([m]) => {
    if (inst.results || scope.destroyed) return;
    io?.disconnect();
    const tpl = document.createElement("template");
    tpl.innerHTML = m.resultsBody(text);
    panel.append(tpl.content);
    const table = () => m.updateTable(scope, text, inst.widget);
    const data = scope.$('[data-section="data"]');
    scope.listen(data, "toggle", () => {
      if (data.open) table();
    });
    inst.results = { table };
    if (inst.result) updateReadouts({ $$: (s) => panel.querySelectorAll(s) }, text, inst.result, inst.state.k);
    delete panel.dataset.pending;
  }));
  const start = () => {
    build().catch(() => {}); // offline: tried again when next asked
  };
  scope.listen(document, "projectile-build-all", start);
  scope.listen(window, "beforeprint", start);
  if (typeof IntersectionObserver !== "function") {
    start();
    return;
  }
  io = new IntersectionObserver((entries) => {
    if (entries.some((e) => e.isIntersecting)) start();
  }, { rootMargin: `${RESULTS_MARGIN}px 0px` });
  io.observe(panel);
  scope.cleanups.push(() => io.disconnect());
}

/**
 * The audio trace, spoken results and the keys dialog (audio-panel.js): loaded by their
 * buttons, by `?` (the keys) and Alt+Shift+A (the trace) anywhere in the widget but a text
 * field, a menu or the dialog, or at once where spoken results were left on (speech.js's localStorage key).
 */
export function wireAudio(inst) {
  const { scope, root } = inst;
  const run = (name, arg) => import("./audio-panel.js").then((m) => m[name](inst, arg)).catch(() => {});
  const audio = scope.$('[data-action="audio"]');
  audio?.addEventListener("click", () => run("toggleAudio", audio));
  scope.$('[data-action="shortcuts"]')?.addEventListener("click", (ev) => run("showKeys", ev.currentTarget));
  scope.listen(root, "keydown", (ev) => {
    if (ev.target.type === "text" || /^(TEXTAREA|SELECT)$/.test(ev.target.tagName) || ev.target.closest("dialog")) return;
    if (ev.key === "?" && !ev.ctrlKey && !ev.altKey) run("showKeys", ev.target);
    else if (ev.code === "KeyA" && ev.altKey && ev.shiftKey && !ev.ctrlKey) run("focusAudio");
    else return;
    ev.preventDefault();
  });
  try {
    if (localStorage.getItem("projectile-widget.speech")) run("startSpeech");
  } catch {
    // no storage: spoken results start off
  }
}

/**
 * solve()'s `models` for the launch `params` (widget.js): the literature's models, from
 * js/models.js on the on-demand module, loaded on the first call (a file of its own in
 * dist/, as the panels', so that the page's solve() and the models panel share one).
 */
export const modelsOf = (params) => import("./models.js").then((m) => m.estimates(params));
