// The fit drawn (js/lab-panel.js): the measured points on an overlay of the trajectory
// chart, placed by the widget's own flight, and the residual chart of the fit beside
// that of the drag-free fit, with its text alternative. Each takes the panel.
import { frameMap, overlayOf } from "./chart-frame.js";
import { sig } from "./lab-markup.js";

const RESIDUAL_HEIGHT = 180; // CSS px

/** The measured points on an overlay of the trajectory chart, in its frame. */
export function drawPoints(panel) {
  const main = panel.scope.$('canvas[data-chart="trajectory"]');
  if (!main || panel.scope.destroyed) return;
  const o = overlayOf(main, "lab");
  const ctx = o.getContext("2d");
  const map = panel.points && panel.result && frameMap(panel.inst.widget);
  if (!map) return;
  const { x0, h0 } = panel.result.params;
  const s = window.devicePixelRatio || 1;
  ctx.save();
  const [l, t, r, b] = map.plot;
  ctx.beginPath();
  ctx.rect(l, t, r - l, b - t);
  ctx.clip();
  ctx.strokeStyle = getComputedStyle(o).color || "#000";
  ctx.lineWidth = 1.5 * s;
  for (const p of panel.points) {
    ctx.beginPath();
    ctx.arc(map.px(p.x - x0), map.py(p.y - h0), 3.5 * s, 0, 2 * Math.PI);
    ctx.stroke();
  }
  // The chart's own legend names its curves, not these points: their key, in the plot's
  // lower left corner (below the launch, where a flight from the ground draws nothing).
  const font = 13 * s;
  ctx.font = `${font}px sans-serif`;
  ctx.fillStyle = ctx.strokeStyle;
  const x = l + 10 * s;
  const y = b - 10 * s;
  ctx.beginPath();
  ctx.arc(x + 3.5 * s, y - font / 3, 3.5 * s, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.fillText(panel.text.num(panel.t("lab.points.key", { n: panel.points.length })), x + 12 * s, y);
  ctx.restore();
}

/** The residuals of the fit and of the drag-free fit against time, and their text alternative. */
export function drawResiduals(panel) {
  const r = panel.result;
  const c = panel.canvas;
  const s = window.devicePixelRatio || 1;
  const width = Math.max(200, c.clientWidth || c.parentElement.clientWidth || 400);
  c.style.height = `${RESIDUAL_HEIGHT}px`;
  c.width = Math.round(width * s);
  c.height = Math.round(RESIDUAL_HEIGHT * s);
  const ctx = c.getContext("2d");
  ctx.clearRect(0, 0, c.width, c.height);
  const ink = getComputedStyle(c).color || "#000";
  const models = [["drag", r.residuals], ["vacuum", r.vacuum.residuals]];
  const span = Math.max(1e-12, ...models.flatMap(([, rs]) => rs.flatMap((q) => [Math.abs(q.x), Math.abs(q.y)]))) * 1.1;
  const t0 = r.residuals[0].t;
  const t1 = r.residuals[r.residuals.length - 1].t;
  const font = 12 * s;
  ctx.font = `${font}px sans-serif`;
  ctx.fillStyle = ink;
  ctx.strokeStyle = ink;
  const pad = { l: 56 * s, r: 8 * s, t: 20 * s, b: 22 * s };
  // Side by side on a wide panel, one above the other on a narrow one.
  const stacked = width < 480;
  if (stacked) {
    c.style.height = `${2 * RESIDUAL_HEIGHT}px`;
    c.height = Math.round(2 * RESIDUAL_HEIGHT * s);
    ctx.font = `${font}px sans-serif`;
    ctx.fillStyle = ink;
    ctx.strokeStyle = ink;
  }
  const w = stacked ? c.width - pad.l - pad.r : (c.width - pad.l - pad.r) / 2;
  const h = stacked ? c.height / 2 : c.height;
  models.forEach(([name, rs], i) => {
    const left = stacked ? pad.l : pad.l + i * w + (i ? 12 * s : 0);
    const right = stacked ? pad.l + w : pad.l + (i + 1) * w - (i ? 0 : 12 * s);
    const top = (stacked ? i * h : 0) + pad.t;
    const bottom = (stacked ? i * h : 0) + h - pad.b;
    const X = (t) => left + ((t - t0) / (t1 - t0 || 1)) * (right - left);
    const Y = (v) => top + ((span - v) / (2 * span)) * (bottom - top);
    ctx.lineWidth = 1 * s;
    ctx.strokeRect(left, top, right - left, bottom - top);
    ctx.beginPath();
    ctx.setLineDash([4 * s, 3 * s]);
    ctx.moveTo(left, Y(0));
    ctx.lineTo(right, Y(0));
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.textAlign = "left";
    ctx.fillText(panel.t(`lab.residuals.${name}`), left, top - 6 * s);
    if (i === 0 || stacked) {
      ctx.textAlign = "right";
      for (const v of [span / 1.1, 0, -span / 1.1]) ctx.fillText(panel.text.num(sig(v, 2)), left - 4 * s, Y(v) + font / 3);
    }
    ctx.textAlign = "center";
    ctx.fillText(panel.text.num(`${sig(t0, 3)} s`), left + 20 * s, bottom + pad.b - 6 * s);
    ctx.fillText(panel.text.num(`${sig(t1, 3)} s`), right - 20 * s, bottom + pad.b - 6 * s);
    for (const q of rs) {
      ctx.beginPath();
      ctx.arc(X(q.t), Y(q.x), 2.5 * s, 0, 2 * Math.PI);
      ctx.fill();
      ctx.strokeRect(X(q.t) - 2.5 * s, Y(q.y) - 2.5 * s, 5 * s, 5 * s);
    }
  });
  const worst = r.residuals.reduce((a, q) => Math.max(a, Math.abs(q.x), Math.abs(q.y)), 0);
  panel.resDesc.textContent = panel.text.num(panel.t("lab.residuals.desc", { n: r.points, rms: sig(r.rms, 3), worst: sig(worst, 3), vrms: sig(r.vacuum.rms, 3) }));
}
