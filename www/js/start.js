// One widget's start (Instance.start()): the wasm loaded (or the failure said), then the
// first drawing in short tasks of its own, the trajectory first with the readouts, so that no
// task of the start is long (docs/performance.md, "The start in short tasks").
import { newWidget, wasmFailed, wasmLost, wasmRestarted } from "./after-trap.js";
import { afterFrame, errorText, nextTask } from "./dom.js";
import { loadWasm, watchWasm } from "./wasm.js";

/** After this long without the wasm, the widget says it is still loading (ms). */
export const SLOW_LOAD_MS = 4000;

/** Loads the wasm for `inst` (an Instance, js/instance.js) and draws its first launch. */
export async function startWidget(inst) {
  const { text } = inst;
  // A module that never arrives (a request that hangs) is said, not left at "loading".
  const slow = inst.scope.later(() => inst.messages.alert("load", { title: text.t("alert.slow_load.title"), text: text.t("alert.slow_load.text") }), SLOW_LOAD_MS);
  try {
    const laidOut = afterFrame(); // the DOM just built is laid out by the browser's own frame
    const wasm = await loadWasm(text);
    await laidOut;
    await nextTask(); // the wasm's instantiation and the Widget in tasks of their own
    if (inst.destroyed) return;
    inst.scope.cancel(slow);
    inst.messages.alert("load", null);
    inst.widget = newWidget(inst, wasm);
    inst.starting = true; // until the first drawing: frames wait for it (frame())
    await nextTask();
    if (inst.destroyed) return;
  } catch (e) {
    if (inst.destroyed) return;
    inst.scope.cancel(slow);
    inst.root.dataset.state = "error";
    inst.messages.alert("load", { title: text.t("alert.load.title"), text: text.t("alert.load.text", { error: errorText(e, text) }) });
    inst.controls.setDisabled(true);
    for (const el of inst.scope.$$("[data-desc]")) el.textContent = text.t("chart.unavailable");
    inst.readyResolve(false);
    return;
  }
  inst.unwatch = watchWasm({
    lost: () => wasmLost(inst),
    restarted: (mod) => wasmRestarted(inst, mod),
    failed: () => wasmFailed(inst),
  });
  inst.scope.cleanups.push(() => inst.unwatch());
  inst.watchContexts();
  inst.surface.watch();
  inst.surface.sizeDirty = false;
  inst.surface.resize(); // backing stores and pixel ratio before the first draw
  inst.widget.set_pixel_ratio(inst.surface.pixelRatio);
  inst.lazy.watch(); // the first drawing is of the charts on screen
  inst.paramsDirty = false;
  // The first drawing is of what the first screen shows: the best angle and the charts
  // that need the x_as(θ0) sweep come after it is painted (or after a second, unpainted).
  inst.deferred = true;
  inst.root.dataset.deferred = "";
  inst.widget.defer();
  // The first set() computes and draws nothing; each chart on screen is then drawn in a
  // task of its own, the trajectory first with the readouts, and `ready` comes with it.
  const onScreen = inst.charts.filter((c) => inst.lazy.seen.get(c)).sort((a, b) => (b === "trajectory") - (a === "trajectory"));
  for (const c of onScreen) inst.lazy.hide(c);
  const show = inst.compute(true);
  if (!show) inst.root.dataset.state = "error";
  else {
    // The first chart, then the readouts, in one task (one paint): the canvases draw on a
    // layout the readouts have not changed yet (a canvas font reads the styles).
    let shown = false;
    for (const c of onScreen) {
      await nextTask();
      if (inst.destroyed) return;
      if (!inst.widget) break; // the wasm restarts (after-trap.js draws again)
      firstDraw(inst, c);
      if (!shown) {
        shown = true;
        show();
        inst.readyResolve(true);
      }
    }
    if (!shown) show();
  }
  inst.readyResolve(Boolean(inst.result));
  inst.starting = false;
  if (inst.missed !== undefined) inst.frame(inst.missed); // a change or a resize while starting
  requestAnimationFrame(() => inst.scope.later(() => inst.settle(), 0));
  inst.scope.later(() => inst.settle(), 1000);
}

/** The first drawing of chart `c`, on screen (startWidget()): what lazy.js would draw, an error said. */
function firstDraw(inst, c) {
  try {
    inst.widget.set_visible(c, inst.lazy.seen.get(c) !== false);
  } catch (e) {
    inst.reportCalcError(e);
  }
}
