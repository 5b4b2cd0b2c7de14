// Draw what is seen first: a chart off screen is not drawn (the wasm only marks it
// stale) until it scrolls into view, so a slider step costs the charts one can see.
// Printing, a PNG and anything else that reads a chart's pixels draw the stale ones
// first: `document.dispatchEvent(new Event("projectile-draw-all"))` asks every widget.

/** How far outside the viewport a chart counts as seen (drawn just before it scrolls in). */
const MARGIN = 200;

export class LazyCharts {
  /** `widget()` returns the wasm Widget or null. */
  constructor(scope, canvases, widget) {
    this.scope = scope;
    this.canvases = canvases;
    this.widget = widget;
    this.seen = new Map(); // chart -> on screen
  }

  /** Start: say now which charts are on screen (the first drawing skips the rest), then watch. */
  watch() {
    const { scope } = this;
    scope.listen(window, "beforeprint", () => this.drawAll());
    scope.listen(document, "projectile-draw-all", () => this.drawAll());
    if (typeof IntersectionObserver !== "function") return; // every chart is drawn at once
    for (const [chart, canvas] of Object.entries(this.canvases)) {
      if (canvas) this.tell(chart, LazyCharts.onScreen(canvas));
    }
    const byCanvas = new Map(Object.entries(this.canvases).map(([chart, cv]) => [cv, chart]));
    const io = new IntersectionObserver((entries) => {
      for (const e of entries) this.tell(byCanvas.get(e.target), e.isIntersecting);
    }, { rootMargin: `${MARGIN}px 0px` });
    for (const canvas of byCanvas.keys()) if (canvas) io.observe(canvas);
    scope.cleanups.push(() => io.disconnect());
  }

  static onScreen(canvas) {
    const r = canvas.getBoundingClientRect();
    return r.width > 0 && r.bottom > -MARGIN && r.top < window.innerHeight + MARGIN;
  }

  tell(chart, visible) {
    if (!chart) return;
    this.seen.set(chart, visible);
    const w = this.widget();
    if (!w) return;
    try {
      w.set_visible(chart, visible);
    } catch {
      // a chart that cannot be drawn is reported by the next full redraw
    }
  }

  /** Draw `chart` nothing for now, whatever is on screen (the next tell() or show() draws it). */
  hide(chart) {
    try {
      this.widget()?.set_visible(chart, false);
    } catch {
      // as above
    }
  }

  /** A fresh Widget (after a restart): tell it what is on screen. */
  apply() {
    for (const [chart, visible] of this.seen) this.tell(chart, visible);
  }

  /** Draw every stale chart, seen or not. */
  drawAll() {
    const w = this.widget();
    if (!w) return;
    try {
      w.draw_stale();
    } catch {
      // as above
    }
  }
}
