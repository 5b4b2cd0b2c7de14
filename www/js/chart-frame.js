// What the panels loaded on first use (the lab, a task, the models) draw on the trajectory
// chart with: the chart's data-to-pixel map, read off the widget's own flight, an overlay
// canvas of their own above it, and the moments its frame may have moved.

/** The chart's data-to-pixel map, read off Widget `w`'s own flight (flight_at): linear per axis; null if none. */
export function frameMap(w) {
  if (!w) return null;
  let end;
  try {
    end = w.flight_at(1e9);
  } catch {
    return null;
  }
  if (!end) return null;
  const samples = [];
  for (let i = 0; i <= 8; i++) {
    const s = w.flight_at((end.t * i) / 8);
    if (s) samples.push(s);
  }
  const axis = (c, k) => {
    let best = null;
    for (const a of samples) for (const b of samples) if (!best || Math.abs(a[c] - b[c]) > Math.abs(best[0][c] - best[1][c])) best = [a, b];
    const [a, b] = best;
    if (!(Math.abs(a[c] - b[c]) > 0)) return null;
    const scale = (a.ball[k] - b.ball[k]) / (a[c] - b[c]);
    return (v) => a.ball[k] + (v - a[c]) * scale;
  };
  const px = axis("x", 0);
  const py = axis("y", 1);
  return px && py ? { px, py, plot: end.plot } : null;
}

/** The overlay canvas `name` over chart canvas `main` (made once), at its size and cleared. */
export function overlayOf(main, name) {
  let o = main.parentElement.querySelector(`canvas[data-overlay="${name}"]`);
  if (!o) {
    o = document.createElement("canvas");
    o.className = "overlay";
    o.dataset.overlay = name;
    o.setAttribute("aria-hidden", "true");
    main.parentElement.append(o);
  }
  if (o.width !== main.width || o.height !== main.height) {
    o.width = main.width;
    o.height = main.height;
  }
  o.getContext("2d").clearRect(0, 0, o.width, o.height);
  return o;
}

/**
 * Calls `redraw` whenever the trajectory chart's frame may have moved: a pointer, wheel or key
 * over it (zoom, pan), a resize (`onResize` then runs too), and its coming into view (off
 * screen the chart is only marked stale, js/lazy.js, and keeps the frame of the flight it
 * drew last: an overlay follows it when it is drawn). The observers go with `scope`.
 */
export function followChart(scope, redraw, onResize = () => {}) {
  const frame = scope.$('canvas[data-chart="trajectory"]');
  if (!frame) return;
  for (const ev of ["pointerup", "wheel", "keyup"]) frame.parentElement.addEventListener(ev, redraw, { passive: true });
  const watch = (o) => {
    o.observe(frame);
    scope.cleanups.push(() => o.disconnect());
  };
  if (typeof ResizeObserver === "function") watch(new ResizeObserver(() => {
    redraw();
    onResize();
  }));
  if (typeof IntersectionObserver === "function") watch(new IntersectionObserver((es) => es.some((e) => e.isIntersecting) && redraw()));
}
