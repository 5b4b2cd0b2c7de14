// The error map of the models panel (js/models-panel.js): the relative error of one
// quantity by one model over the sliders' plane (V0√k log-spaced, θ0), computed in the
// page by the on-demand wasm module a few cells a call (js/models.js mapCells), each call
// kept under SLICE_MS and the next one in a new task, so that no frame waits for it
// (docs/physics.md, "The literature's models side by side"). Drawn on a canvas of its own
// in the five viridis bands of docs/figures/models-*.svg (chart::figures::maps BANDS),
// with its contours, the edge of the model's claim and the current launch; and its text
// alternative.
import { cellSource, mapAxes } from "./models.js";

/** The figures' grid (examples/figures.rs MAP_RATIOS × MAP_ANGLES): the same cells, the same worst case. */
export const GRID = { ratios: 64, angles: 90 };
/** A slice's budget, ms: a frame is 16 ms, and drawing needs its share. */
const SLICE_MS = 4;
/** A call's budget, ms: a slice stops when the next call would pass SLICE_MS. */
const CHUNK_MS = 1;
/** The bands' upper edges and colours (viridis, yellow = small error), as chart::figures::maps BANDS. */
export const BANDS = [[0.001, "#fde725"], [0.01, "#5dc863"], [0.05, "#21908c"], [0.2, "#3b528b"], [Infinity, "#440154"]];
/** Where the formula breaks. */
export const BROKEN = "#bdbdbd";
/** The claim's edge, as in the figures. */
export const CLAIM = "#d55e00";
const CONTOURS = [[0.001, 1], [0.01, 2], [0.05, 3.5]];

/** A new task, soon: a message to ourselves (a chain of setTimeout(0) waits 4 ms a link after the fifth). */
export function nextTask() {
  return new Promise((resolve) => {
    const { port1, port2 } = new MessageChannel();
    port1.onmessage = () => {
      port1.close();
      resolve();
    };
    port2.postMessage(0);
  });
}

/** The map's numbers: computed once per page, in slices, then read for any model and quantity. */
export class ErrorMap {
  constructor() {
    this.axes = null;
    this.data = null; // Float64Array: per cell, per model, per quantity the error code, then claimed
    this.done = 0; // cells computed
    this.ms = 0; // time spent in mapCells
    this.running = null;
  }

  get cells() {
    return GRID.ratios * GRID.angles;
  }

  /** Computes every cell in slices of at most SLICE_MS each; `progress(done, total)` after each. */
  compute(progress = () => {}) {
    this.running ||= (async () => {
      this.axes = await mapAxes(GRID.ratios, GRID.angles);
      const stride = this.axes.models.length * this.axes.perModel;
      this.stride = stride;
      this.data = new Float64Array(this.cells * stride);
      const cells = await cellSource(GRID.ratios, GRID.angles);
      let chunk = 1; // cells a call, sized to about CHUNK_MS
      let perCell = 0; // ms a cell, the slowest pace seen lately
      while (this.done < this.cells) {
        // One slice, one task: calls of a few cells while the next one still fits in SLICE_MS.
        const start = performance.now();
        let now = start;
        do {
          const n = Math.min(chunk, this.cells - this.done);
          const wrote = cells(this.done, this.data.subarray(this.done * stride, (this.done + n) * stride));
          const t = performance.now();
          perCell = Math.max((t - now) / n, 0.7 * perCell);
          now = t;
          this.done += wrote || n;
          chunk = Math.max(1, Math.min(2 * chunk, Math.floor(CHUNK_MS / Math.max(perCell, 0.005))));
        } while (this.done < this.cells && now - start + chunk * perCell < SLICE_MS);
        this.ms += now - start;
        progress(this.done, this.cells);
        await nextTask(); // the frame, and any input, may come first
      }
      return this;
    })();
    return this.running;
  }

  /** Where cell `c` (row-major: j * columns + i) is in `data`, which is in column order as mapCells gives it. */
  at(c) {
    return ((c % GRID.ratios) * GRID.angles + Math.floor(c / GRID.ratios)) * this.stride;
  }

  /** Model index `m`'s code for quantity index `q` at cell `c` (>= 0 error, -1 none, -2 breaks). */
  code(c, m, q) {
    return this.data[this.at(c) + m * this.axes.perModel + q];
  }

  claimed(c, m) {
    return this.data[this.at(c) + m * this.axes.perModel + this.axes.perModel - 1] === 1;
  }

  /** Whether model `m` gives quantity `q` anywhere. */
  gives(m, q) {
    for (let c = 0; c < this.cells; c++) if (this.code(c, m, q) !== -1) return true;
    return false;
  }

  /** The summary of one map: the shares within each contour, broken, and the worst cell where it holds. */
  summary(m, q) {
    const n = this.cells;
    const s = { within: CONTOURS.map(() => 0), broken: 0, worst: { e: 0, c: 0 } };
    for (let c = 0; c < n; c++) {
      const e = this.code(c, m, q);
      if (e === -2) s.broken++;
      if (e < 0) continue;
      CONTOURS.forEach(([level], i) => {
        if (e <= level) s.within[i]++;
      });
      if (e > s.worst.e) s.worst = { e, c };
    }
    s.within = s.within.map((w) => w / n);
    s.broken /= n;
    return s;
  }

  /** The cell nearest (V0√k, θ0), or -1 off the map. */
  cellAt(ratio, theta0) {
    const { ratios, angles } = this.axes;
    const lr = Math.log(ratio);
    const l0 = Math.log(ratios[0]);
    const dl = (Math.log(ratios[ratios.length - 1]) - l0) / (ratios.length - 1);
    const i = Math.round((lr - l0) / dl);
    const j = Math.round((theta0 - angles[0]) / (angles[1] - angles[0]));
    if (!(i >= -0.5 && i < ratios.length + 0.5) || !(theta0 >= 0 && theta0 <= 90)) return -1;
    return Math.min(angles.length - 1, Math.max(0, j)) * ratios.length + Math.min(ratios.length - 1, Math.max(0, i));
  }
}

/** The band index of an error code (BANDS.length: broken; -1: none). */
function band(e) {
  if (e === -2) return BANDS.length;
  if (e < 0) return -1;
  return BANDS.findIndex(([edge]) => e <= edge);
}

/** Sizes the map's canvas to its width (a backing store only for a new size: setting width clears it, and costs); the pixel ratio. */
export function sizeMap(canvas) {
  const s = window.devicePixelRatio || 1;
  const width = Math.max(240, canvas.clientWidth || canvas.parentElement.clientWidth || 480);
  const height = Math.round(Math.min(420, Math.max(240, width * 0.62)));
  canvas.style.height = `${height}px`;
  if (canvas.width !== Math.round(width * s)) canvas.width = Math.round(width * s);
  if (canvas.height !== Math.round(height * s)) canvas.height = Math.round(height * s);
  return s;
}

const drawing = new WeakMap(); // canvas -> {off: its offscreen twin, seq: the latest drawing}

/**
 * Draws model `m`'s map of quantity `q` on `canvas`: cells, contours, the claim's edge and
 * the launch (V0√k, θ0) as a ring and cross; `words` names the axes. In phases, each its
 * own task and rasterised there, on an offscreen twin that is then copied in one step, so
 * that no frame waits for the whole drawing (and none shows half of it). Resolves to false
 * if a later drawing of the same canvas took over.
 */
export async function drawMap(canvas, map, m, q, launch, words) {
  const s = sizeMap(canvas);
  let d = drawing.get(canvas);
  if (!d) drawing.set(canvas, (d = { off: document.createElement("canvas"), seq: 0 }));
  const seq = ++d.seq;
  const off = d.off;
  if (off.width !== canvas.width) off.width = canvas.width;
  if (off.height !== canvas.height) off.height = canvas.height;
  const ctx = off.getContext("2d");
  // The end of a phase: its pixels now (reading one forces the raster), then a new task.
  const phase = async () => {
    ctx.getImageData(0, 0, 1, 1);
    await nextTask();
    return d.seq === seq;
  };
  const css = getComputedStyle(canvas); // the twin has no style: the canvas's own colours
  const ink = css.color || "#000";
  const paper = css.backgroundColor || "#fff";
  const font = 12 * s;
  const pad = { l: 40 * s, r: 8 * s, t: 8 * s, b: 38 * s };
  const [L, T, R, B] = [pad.l, pad.t, canvas.width - pad.r, canvas.height - pad.b];
  const { ratios, angles } = map.axes;
  const n = ratios.length;
  const rows = angles.length;
  const lx0 = Math.log10(ratios[0]);
  const dx = (Math.log10(ratios[n - 1]) - lx0) / (n - 1);
  const dy = angles[1] - angles[0];
  const xmin = lx0 - dx / 2;
  const xmax = Math.log10(ratios[n - 1]) + dx / 2;
  const X = (lx) => L + ((lx - xmin) / (xmax - xmin)) * (R - L);
  const Y = (th) => B - (th / 90) * (B - T);
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  // This map's codes and claim, read once.
  const codes = new Float64Array(n * rows);
  const claimed = new Uint8Array(n * rows);
  for (let c = 0; c < n * rows; c++) {
    codes[c] = map.code(c, m, q);
    claimed[c] = map.claimed(c, m) ? 1 : 0;
  }
  const bands = codes.map(band);
  if (!(await phase())) return false;
  // Cells (each rectangle from its edges, so that neighbours meet without seams).
  const colours = [...BANDS.map(([, c]) => c), BROKEN];
  for (let j = 0; j < rows; j++) {
    const y0 = Math.round(Y(angles[j] + dy / 2));
    const y1 = Math.round(Y(Math.max(0, angles[j] - dy / 2)));
    for (let i = 0; i < n;) {
      const b = bands[j * n + i];
      const start = i;
      while (i < n && bands[j * n + i] === b) i++;
      if (b < 0) continue;
      const x0 = Math.round(X(lx0 + (start - 0.5) * dx));
      const x1 = Math.round(X(lx0 + (i - 0.5) * dx));
      ctx.fillStyle = colours[b];
      ctx.fillRect(x0, y0, x1 - x0, y1 - y0);
    }
  }
  // Edges between cells where `side` differs, as one path (no arrays: nothing for the
  // collector), stroked twice: a halo, then the line, so that it shows on every band.
  const edges = (side) => {
    ctx.beginPath();
    for (let j = 0; j < rows; j++) {
      for (let i = 0; i < n; i++) {
        const a = side(j * n + i);
        if (a === null) continue;
        if (i + 1 < n) {
          const b = side(j * n + i + 1);
          if (b !== null && b !== a) {
            ctx.moveTo(X(lx0 + (i + 0.5) * dx), Y(angles[j] - dy / 2));
            ctx.lineTo(X(lx0 + (i + 0.5) * dx), Y(angles[j] + dy / 2));
          }
        }
        if (j + 1 < rows) {
          const b = side((j + 1) * n + i);
          if (b !== null && b !== a) {
            ctx.moveTo(X(lx0 + (i - 0.5) * dx), Y(angles[j] + dy / 2));
            ctx.lineTo(X(lx0 + (i + 0.5) * dx), Y(angles[j] + dy / 2));
          }
        }
      }
    }
  };
  const stroke = (colour, w, dash = []) => {
    ctx.setLineDash(dash.map((v) => v * s));
    ctx.lineCap = "round";
    ctx.strokeStyle = paper;
    ctx.lineWidth = (w + 2) * s;
    ctx.stroke();
    ctx.strokeStyle = colour;
    ctx.lineWidth = w * s;
    ctx.stroke();
    ctx.setLineDash([]);
  };
  if (!(await phase())) return false;
  for (const [level, w] of CONTOURS) {
    edges((c) => {
      const e = codes[c];
      return e === -2 ? false : e < 0 ? null : e <= level;
    });
    stroke(ink, w);
    if (!(await phase())) return false;
  }
  edges((c) => claimed[c] === 1);
  stroke(CLAIM, 2.5, [6, 4]);
  // Axes: θ0 every 15°, V0√k at the powers of ten.
  ctx.strokeStyle = ink;
  ctx.fillStyle = ink;
  ctx.lineWidth = 1 * s;
  ctx.strokeRect(L, T, R - L, B - T);
  ctx.font = `${font}px sans-serif`;
  ctx.textAlign = "right";
  for (let th = 0; th <= 90; th += 15) {
    ctx.fillText(String(th), L - 5 * s, Y(th) + font / 3);
  }
  ctx.textAlign = "center";
  for (let p = Math.ceil(xmin); p <= xmax; p++) {
    const x = X(p);
    ctx.beginPath();
    ctx.moveTo(x, B);
    ctx.lineTo(x, B + 4 * s);
    ctx.stroke();
    ctx.fillText(words.num(String(10 ** p >= 1 ? 10 ** p : Number((10 ** p).toPrecision(1)))), x, B + 4 * s + font);
  }
  ctx.fillText(words.x, (L + R) / 2, canvas.height - 4 * s);
  ctx.save();
  ctx.translate(11 * s, (T + B) / 2);
  ctx.rotate(-Math.PI / 2);
  ctx.fillText(words.y, 0, 0);
  ctx.restore();
  // The current launch: a ring and a cross, each with its halo.
  if (launch && launch.ratio > 0) {
    const x = X(Math.log10(launch.ratio));
    const y = Y(launch.theta0);
    if (x >= L && x <= R) {
      for (const [colour, w] of [[paper, 5], [ink, 2.5]]) {
        ctx.strokeStyle = colour;
        ctx.lineWidth = w * s;
        ctx.beginPath();
        ctx.arc(x, y, 7 * s, 0, 2 * Math.PI);
        ctx.moveTo(x - 4 * s, y - 4 * s);
        ctx.lineTo(x + 4 * s, y + 4 * s);
        ctx.moveTo(x + 4 * s, y - 4 * s);
        ctx.lineTo(x - 4 * s, y + 4 * s);
        ctx.stroke();
      }
    }
  }
  if (!(await phase())) return false;
  const out = canvas.getContext("2d");
  out.clearRect(0, 0, canvas.width, canvas.height);
  out.drawImage(off, 0, 0);
  return true;
}
