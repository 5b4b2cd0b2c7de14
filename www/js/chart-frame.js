// What the panels loaded on first use (the lab, the models) draw on the trajectory chart
// with: the chart's data-to-pixel map, read off the widget's own flight, and an overlay
// canvas of their own above it.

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
