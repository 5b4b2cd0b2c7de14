// A 2D canvas can lose its backing store (GPU memory reclaimed, a driver reset): the
// browser fires contextlost, then contextrestored with the canvas blank. Say so while
// it is lost, and redraw every chart once it is back.

/** Watch every canvas of `canvases`; `redraw()` once all are back. */
export function watchContexts(scope, canvases, text, messages, redraw) {
  const lost = new Set();
  for (const [chart, canvas] of Object.entries(canvases)) {
    if (!canvas) continue;
    scope.listen(canvas, "contextlost", () => {
      lost.add(chart);
      messages.alert("context", { title: text.t("alert.context_lost") });
    });
    scope.listen(canvas, "contextrestored", () => {
      lost.delete(chart);
      if (lost.size === 0) messages.alert("context", null);
      redraw();
    });
  }
}
