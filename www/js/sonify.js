// The audio trace's sound: a plan of one curve (its points and marks mapped to audio time,
// pitch and pan) and the Web Audio graph that plays it. `playPlan` builds the same graph on
// a live AudioContext (the panel, audio-panel.js) and on an OfflineAudioContext (the e2e
// test renders it and reads its spectrum), so what is tested is what is heard.
//
// Mapping (docs/accessibility.md, "Audio trace"):
//   audio time  t / speed (time runs with the flight) or T/speed * (x - x0)/(xL - x0) (with x);
//   pitch       PITCH.low..PITCH.high, exponential in y from the lowest point to the apex;
//   pan         -1 at the launch's x to +1 at the impact's;
//   earcons     short sine blips at fixed pitches above the tone: the apex, the launch level
//               crossed on the way down (from a height), the impact, each whole second;
//   asymptote   a low sine (DRONE) that swells after the apex as x nears x_as.
// No file is loaded: every sound is an oscillator.

import { getPath } from "./format.js";

/** The tone's range, Hz (two octaves; a sine, so no harmonic reaches an earcon). */
export const PITCH = { low: 220, high: 880 };
/** The earcons' pitches, Hz, and lengths, s. */
export const EARCON = {
  apex: { f: 2637, len: 0.12, gain: 0.3 },
  level: { f: 2349, len: 0.1, gain: 0.25 },
  impact: { f: 1976, len: 0.2, gain: 0.35 },
  second: { f: 3520, len: 0.03, gain: 0.12 },
};
/** The asymptote's tone, Hz, and its loudest gain. */
export const DRONE = { f: 110, gain: 0.25 };
/** The ten speeds (flight seconds per audio second) of Alt+1 … Alt+0. */
export const SPEEDS = [0.25, 0.33, 0.5, 0.67, 1, 1.5, 2, 3, 4, 6];
const TONE = 0.3;
const FADE = 0.02; // s

/**
 * The plan of one curve: `points` [{t, x, y}] from the launch to the impact, `marks`
 * {apex: {t}, impact: {t}, asymptote?: x_as}; `axis` "time" or "x"; `speed` > 0. Returns
 * {duration, steps: [{at, f, pan, drone}], earcons: [{kind, at, pan}]} (at: audio seconds).
 */
export function planTrace(points, marks, { axis = "time", speed = 1 } = {}) {
  const n = points.length;
  if (n < 2) return { duration: 0, steps: [], earcons: [] };
  const first = points[0];
  const last = points[n - 1];
  const T = last.t - first.t;
  const duration = T / speed;
  const span = last.x - first.x || 1;
  const at = axis === "x" ? (p) => (duration * (p.x - first.x)) / span : (p) => (p.t - first.t) / speed;
  let lo = Infinity;
  let hi = -Infinity;
  for (const p of points) {
    lo = Math.min(lo, p.y);
    hi = Math.max(hi, p.y);
  }
  const height = hi - lo || 1;
  const pan = (x) => Math.max(-1, Math.min(1, -1 + (2 * (x - first.x)) / span));
  const apexT = marks.apex ? marks.apex.t : first.t;
  const xas = marks.asymptote;
  const steps = points.map((p) => {
    const near = Number.isFinite(xas) && xas > first.x && p.t > apexT ? Math.max(0, Math.min(1, ((p.x - first.x) / (xas - first.x) - 0.6) / 0.4)) : 0;
    return { at: at(p), f: PITCH.low * (PITCH.high / PITCH.low) ** ((p.y - lo) / height), pan: pan(p.x), drone: near * near };
  });
  // A flight time's audio time and pan, between the points around it.
  const when = (t) => {
    let i = 1;
    while (i < n - 1 && points[i].t < t) i++;
    const a = points[i - 1];
    const b = points[i];
    const w = b.t === a.t ? 0 : Math.max(0, Math.min(1, (t - a.t) / (b.t - a.t)));
    const p = { t, x: a.x + w * (b.x - a.x), y: a.y + w * (b.y - a.y) };
    return { at: at(p), pan: pan(p.x), t, x: p.x, y: p.y };
  };
  const earcons = [];
  for (let s = Math.ceil(first.t + 1e-9); s < last.t; s++) earcons.push({ kind: "second", ...when(s) });
  if (marks.apex) earcons.push({ kind: "apex", ...when(marks.apex.t) });
  const launch = first.y;
  for (let i = 1; i < n; i++) {
    const a = points[i - 1];
    const b = points[i];
    if (a.t >= apexT && a.y > launch && b.y <= launch && i < n - 1) {
      earcons.push({ kind: "level", ...when(a.t + ((a.y - launch) / (a.y - b.y)) * (b.t - a.t)) });
      break;
    }
  }
  earcons.push({ kind: "impact", ...when(marks.impact ? marks.impact.t : last.t) });
  earcons.sort((p, q) => p.at - q.at);
  return { duration, steps, earcons };
}

/**
 * Plays `plan` on `ctx` (an AudioContext or OfflineAudioContext) from audio time `from`
 * (s into the plan), at `volume` (0..1), starting at ctx.currentTime + `delay`. Returns
 * {master, end, stop()}: the gain to change the volume with, the context time it ends at,
 * and a stop that silences every node.
 */
export function playPlan(ctx, plan, { volume = 0.8, from = 0, delay = 0.05 } = {}) {
  const t0 = ctx.currentTime + delay - from; // context time of the plan's 0
  const start = t0 + from;
  const end = t0 + plan.duration;
  const master = ctx.createGain();
  master.gain.value = volume;
  master.connect(ctx.destination);
  const nodes = [];
  const voice = (type, f) => {
    const osc = ctx.createOscillator();
    osc.type = type;
    osc.frequency.value = f;
    const gain = ctx.createGain();
    gain.gain.value = 0;
    const pan = ctx.createStereoPanner();
    osc.connect(gain).connect(pan).connect(master);
    nodes.push(osc);
    return { osc, gain: gain.gain, pan: pan.pan };
  };
  const live = plan.steps.filter((s) => s.at >= from);
  if (live.length && end > start) {
    const tone = voice("sine", live[0].f);
    const drone = voice("sine", DRONE.f);
    tone.gain.setValueAtTime(0, start);
    tone.gain.linearRampToValueAtTime(TONE, start + FADE);
    drone.gain.setValueAtTime(DRONE.gain * live[0].drone, start);
    tone.osc.frequency.setValueAtTime(live[0].f, start);
    for (const v of [tone, drone]) v.pan.setValueAtTime(live[0].pan, start);
    for (const s of live) {
      const at = Math.max(start, t0 + s.at);
      tone.osc.frequency.linearRampToValueAtTime(s.f, at);
      tone.pan.linearRampToValueAtTime(s.pan, at);
      drone.pan.linearRampToValueAtTime(s.pan, at);
      drone.gain.linearRampToValueAtTime(DRONE.gain * s.drone, at);
    }
    tone.gain.setValueAtTime(TONE, Math.max(start + FADE, end - FADE));
    tone.gain.linearRampToValueAtTime(0, end);
    drone.gain.linearRampToValueAtTime(0, end + FADE);
    for (const v of [tone, drone]) {
      v.osc.start(start);
      v.osc.stop(end + 2 * FADE);
    }
  }
  for (const e of plan.earcons) {
    if (e.at < from) continue;
    const { f, len, gain } = EARCON[e.kind];
    const at = t0 + e.at;
    const v = voice("sine", f);
    v.pan.value = e.pan;
    v.gain.setValueAtTime(0, at);
    v.gain.linearRampToValueAtTime(gain, at + 0.005);
    v.gain.setValueAtTime(gain, at + len * 0.6);
    v.gain.linearRampToValueAtTime(0, at + len);
    v.osc.start(at);
    v.osc.stop(at + len + 0.01);
  }
  return {
    master,
    end: Math.max(end, ...plan.earcons.map((e) => t0 + e.at + EARCON[e.kind].len)),
    stop() {
      for (const o of nodes) {
        try {
          o.stop();
        } catch {
          // not started, or already stopped
        }
      }
      master.disconnect();
    },
  };
}

/** A point's audio time (s) under the plan's axis and speed. */
export function audioTime(plan, p, axis, speed, first, last) {
  return axis === "x" ? (plan.duration * (p.x - first.x)) / (last.x - first.x || 1) : (p.t - first.t) / speed;
}

/**
 * The widget's rows (Widget.points) as one curve: "numeric" (RK4: t, x, y), "analytic" (the
 * analytic x, y, t at the same slope angles) or "vacuum" (the parabola), with the marks of
 * the same model from the solve() object `r`.
 */
export function fromRows(rows, r, model) {
  const list = Array.isArray(rows) ? rows : [];
  const vacuum = model === "vacuum";
  const analytic = model === "analytic";
  const points = list.map((p) => (analytic ? { t: p.analytic_t, x: p.analytic_x, y: p.analytic_y, theta: p.theta } : { t: p.t, x: p.x, y: p.y, theta: p.theta }))
    .filter((p) => [p.t, p.x, p.y].every(Number.isFinite));
  const marks = vacuum
    ? { apex: getPath(r, "vacuum.apex"), impact: getPath(r, "vacuum.impact") }
    : { apex: getPath(r, `apex.${model}`), impact: getPath(r, `impact.${model}`), asymptote: getPath(r, `asymptote.${model}`) };
  // The rows end at the step nearest the impact: the impact itself (y = -h0) ends the curve.
  const last = points[points.length - 1];
  const { impact } = marks;
  const ground = -(getPath(r, "params.h0") || 0);
  if (last && impact && [impact.t, impact.x].every(Number.isFinite) && impact.t > last.t + 1e-9) {
    points.push({ t: impact.t, x: impact.x, y: ground, theta: impact.theta });
  }
  return { points, marks };
}
