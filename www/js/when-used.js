// What a widget (js/instance.js) wires at build but loads on first use: the zoom, the
// flight in motion, the kept flights, presentation and the lab. Each sets its field of the
// instance (`zoom`, `flight`, `kept`, `presentation`) once its module is there, null until
// then; the press that asked for it is replayed (demand.js).
import { once, onFirstUse } from "./demand.js";
import { errorText } from "./dom.js";
import { getPath } from "./format.js";
import { validateParams } from "./params.js";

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
  onFirstUse(scope, buttons("play", "slow", "step"), () => Boolean(inst.flight), once(() => import("./flight.js").then(({ Flight }) => {
    if (inst.flight || scope.destroyed) return;
    inst.flight = new Flight(scope, text, widget, () =>
      getPath(inst.result, "impact.numeric.t") || getPath(inst.result, "vacuum.impact.t") || 0);
    inst.flight.wire(inst.canvases.trajectory);
    inst.flight.relaunch();
  })));
  inst.kept = null;
  onFirstUse(scope, buttons("keep", "clear-kept"), () => Boolean(inst.kept), once(() => import("./kept.js").then(({ KeptFlights }) => {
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

/**
 * solve()'s `models` for the launch `params` (widget.js): the literature's models, from
 * js/models.js on the on-demand module, loaded on the first call (a file of its own in
 * dist/, as the panels', so that the page's solve() and the models panel share one).
 */
export const modelsOf = (params) => import("./models.js").then((m) => m.estimates(params));
