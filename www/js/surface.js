// The drawing surface: canvas backing stores sized to CSS size x devicePixelRatio,
// the colour scheme, and one requestAnimationFrame per burst of changes.

export class Surface {
  /**
   * `canvases` by chart name; `on`: {frame({resized}), dark(isDark)}, called at most
   * once per animation frame and when the colour scheme changes.
   */
  constructor(scope, canvases, on) {
    this.scope = scope;
    this.canvases = canvases;
    this.on = on;
    this.pixelRatio = 0;
    this.sizeDirty = true;
    this.frameRequested = false;
    this.resizeObserver = null;
  }

  /** Match every visible canvas to its CSS size; returns whether anything changed. */
  resize() {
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
      changed = true;
    }
    return changed;
  }

  /** Start watching sizes, the pixel ratio and the colour scheme. */
  watch() {
    const { scope } = this;
    const dirty = () => {
      this.sizeDirty = true;
      this.schedule();
    };
    if (typeof ResizeObserver === "function") {
      this.resizeObserver = new ResizeObserver(dirty);
      for (const cv of Object.values(this.canvases)) this.resizeObserver.observe(cv);
      scope.cleanups.push(() => this.resizeObserver.disconnect());
    }
    scope.listen(window, "resize", dirty);
    this.watchPixelRatio();
    if (typeof window.matchMedia === "function") {
      const mq = window.matchMedia("(prefers-color-scheme: dark)");
      this.on.dark(Boolean(mq.matches), false);
      if (typeof mq.addEventListener === "function") scope.listen(mq, "change", () => this.on.dark(Boolean(mq.matches), true));
    }
  }

  watchPixelRatio() {
    if (typeof window.matchMedia !== "function" || this.scope.destroyed) return;
    const mq = window.matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    const onChange = () => {
      if (this.scope.destroyed) return;
      this.sizeDirty = true;
      this.schedule();
      this.watchPixelRatio(); // re-arm for the new ratio
    };
    if (typeof mq.addEventListener === "function") this.scope.listen(mq, "change", onChange, { once: true });
  }

  /** Ask for one frame (several calls before it runs make one frame). */
  schedule() {
    if (this.frameRequested || this.scope.destroyed) return;
    this.frameRequested = true;
    requestAnimationFrame(() => this.frame());
  }

  frame() {
    this.frameRequested = false;
    if (this.scope.destroyed) return;
    let resized = false;
    if (this.sizeDirty) {
      this.sizeDirty = false;
      resized = this.resize();
    }
    this.on.frame({ resized });
  }
}
