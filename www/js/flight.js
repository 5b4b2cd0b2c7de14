// The flight in motion: a ball along the RK4 trajectory in real time (or x0.25), with
// its velocity vector and components, timing dots every 0.1 s (larger every 1 s) and a
// clock. It draws on its own overlay canvas over the trajectory chart, so a frame costs
// a wasm lookup and a few canvas calls, never a redraw of the chart; the sliders stay
// free while it runs. Everything is clipped to the chart's plotting area (`plot` of
// flight_at), in a colour of its own (widget.css: the overlay's `color` and --pw-ball).
// Nothing starts by itself. Under prefers-reduced-motion: reduce, Play shows the end state
// at once (every timing dot, the ball at the impact, the clock at T) and nothing moves,
// unless the user presses "Animate anyway" (data-action="animate", shown only then).
import { fmtAngle } from "./format.js";

const STEP = 0.1; // s: the single step, and the small timing dots
const MAX_DOTS = 600;

export class Flight {
  /** `widget()` returns the wasm Widget or null; `end()` the impact time T (s). */
  constructor(scope, text, widget, end) {
    Object.assign(this, { scope, text, widget, end });
    this.t = 0;
    this.playing = false;
    this.slow = false;
    this.last = 0;
    this.raf = 0;
  }

  wire(canvas) {
    const { scope } = this;
    this.canvas = canvas;
    this.overlay = scope.$('canvas[data-overlay="trajectory"]');
    this.clock = scope.$('[data-readout="clock"]');
    this.playButton = scope.$('[data-action="play"]');
    if (!canvas || !this.overlay || !this.playButton) return;
    this.playButton.addEventListener("click", () => (this.playing ? this.pause() : this.play()));
    scope.$('[data-action="slow"]').addEventListener("click", (ev) => {
      this.slow = !this.slow;
      ev.currentTarget.setAttribute("aria-pressed", String(this.slow));
    });
    this.animate = false;
    scope.$('[data-action="animate"]')?.addEventListener("click", (ev) => {
      this.animate = !this.animate;
      ev.currentTarget.setAttribute("aria-pressed", String(this.animate));
    });
    scope.$('[data-action="step"]').addEventListener("click", () => {
      this.pause();
      this.t = Math.min(this.t + STEP, this.end());
      this.draw();
    });
    scope.cleanups.push(() => cancelAnimationFrame(this.raf));
  }

  play() {
    if (!this.animate && matchMedia("(prefers-reduced-motion: reduce)").matches) {
      this.t = this.end(); // the whole flight at once, no motion
      this.draw();
      return;
    }
    if (this.t >= this.end()) this.t = 0; // at the end: play again from the launch
    this.playing = true;
    this.last = performance.now();
    this.playButton.setAttribute("aria-pressed", "true");
    this.playButton.textContent = this.text.t("action.pause");
    this.raf = requestAnimationFrame((now) => this.tick(now));
  }

  pause() {
    this.playing = false;
    cancelAnimationFrame(this.raf);
    if (this.playButton) {
      this.playButton.setAttribute("aria-pressed", "false");
      this.playButton.textContent = this.text.t("action.play");
    }
  }

  tick(now) {
    if (!this.playing || this.scope.destroyed) return;
    const dt = Math.min(0.1, (now - this.last) / 1000); // a hidden tab does not jump
    this.last = now;
    this.t = Math.min(this.t + dt * (this.slow ? 0.25 : 1), this.end());
    this.draw();
    if (this.t >= this.end()) this.pause();
    else this.raf = requestAnimationFrame((n) => this.tick(n));
  }

  /** A new launch (or a resized chart): back to the launch, nothing drawn. */
  relaunch() {
    this.pause();
    this.t = 0;
    this.dots = null;
    this.clear();
    this.showClock();
  }

  /** After a resize: the overlay follows the chart's new size. */
  redraw() {
    if (this.t > 0) this.draw();
    else this.clear();
  }

  clear() {
    const o = this.overlay;
    if (!o) return;
    if (o.width !== this.canvas.width || o.height !== this.canvas.height) {
      o.width = this.canvas.width;
      o.height = this.canvas.height;
      this.dots = null;
    }
    o.getContext("2d").clearRect(0, 0, o.width, o.height);
  }

  showClock() {
    if (this.clock) this.clock.textContent = this.text.num(fmtAngle(this.t));
  }

  /** The timing dots of this launch (pixel positions every 0.1 s), cached. */
  timingDots(w) {
    if (this.dots) return this.dots;
    const end = this.end();
    const n = Math.min(MAX_DOTS, Math.floor(end / STEP));
    const every = n < Math.floor(end / STEP) ? Math.ceil(end / STEP / MAX_DOTS) : 1;
    this.dots = [];
    for (let i = every; i * STEP <= end; i += every) {
      const p = w.flight_at(i * STEP);
      if (p) this.dots.push({ at: i * STEP, big: i % 10 === 0, xy: p.ball });
    }
    return this.dots;
  }

  draw() {
    const w = this.widget();
    this.clear();
    this.showClock();
    if (!w) return;
    const p = w.flight_at(this.t);
    if (!p) return;
    const ctx = this.overlay.getContext("2d");
    const s = (window.devicePixelRatio || 1);
    const ink = getComputedStyle(this.overlay).color || "#000";
    ctx.save();
    if (Array.isArray(p.plot) && p.plot.length === 4) {
      const [l, t, r, b] = p.plot;
      ctx.beginPath();
      ctx.rect(l, t, r - l, b - t);
      ctx.clip();
    }
    ctx.fillStyle = ink;
    for (const d of this.timingDots(w)) {
      if (d.at > this.t + 1e-9) break;
      ctx.beginPath();
      ctx.arc(d.xy[0], d.xy[1], (d.big ? 3 : 1.5) * s, 0, 2 * Math.PI);
      ctx.fill();
    }
    const line = (to, width, dash) => {
      ctx.beginPath();
      ctx.setLineDash(dash.map((x) => x * s));
      ctx.lineWidth = width * s;
      ctx.strokeStyle = ink;
      ctx.moveTo(p.ball[0], p.ball[1]);
      ctx.lineTo(to[0], to[1]);
      ctx.stroke();
    };
    line(p.hx, 1.5, [4, 3]);
    line(p.hy, 1.5, [4, 3]);
    line(p.head, 2.5, []);
    // the arrowhead of the velocity
    const a = Math.atan2(p.head[1] - p.ball[1], p.head[0] - p.ball[0]);
    ctx.setLineDash([]);
    ctx.beginPath();
    ctx.moveTo(p.head[0], p.head[1]);
    for (const da of [2.6, -2.6]) ctx.lineTo(p.head[0] + 9 * s * Math.cos(a + da), p.head[1] + 9 * s * Math.sin(a + da));
    ctx.closePath();
    ctx.fill();
    ctx.beginPath();
    ctx.arc(p.ball[0], p.ball[1], 6 * s, 0, 2 * Math.PI);
    ctx.fillStyle = getComputedStyle(this.overlay).getPropertyValue("--pw-ball").trim() || "#f0e442";
    ctx.fill();
    ctx.lineWidth = 1.5 * s;
    ctx.strokeStyle = ink;
    ctx.stroke();
    ctx.restore();
  }
}
