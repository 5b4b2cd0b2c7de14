// The challenge's rules, pure (no DOM, no wasm): a task's settings checked, the seeded
// random numbers its targets come from, and how an answer is scored. js/challenge.js asks
// the widget's own solve() for every exact value these compare with. docs/challenges.md.
import { TASK_KEYS } from "./task.js";

/** The kinds of task. */
export const TASKS = ["hit", "predict", "best-angle"];

/** What a prediction can be of: its solve() path with air, without air, and its unit. */
export const QUANTITIES = {
  range: { drag: "impact.exact.x", vacuum: "vacuum.impact.x", unit: "m" },
  apex: { drag: "apex.exact.y", vacuum: "vacuum.apex.y", unit: "m" },
  time: { drag: "impact.exact.t", vacuum: "vacuum.impact.t", unit: "s" },
};

/**
 * A task's settings as an object: mount()'s object as it is, or a query as
 * <projectile-widget task="hit&seed=7"> gives it ("task=hit&seed=7" too).
 */
export function taskOf(query) {
  if (typeof query === "object" && query !== null) return query;
  const out = {};
  for (const [k, v] of new URLSearchParams(String(query ?? ""))) {
    if (TASK_KEYS.includes(k)) out[k] ??= v;
    else if (v === "" && !out.task) out.task = k;
  }
  return out;
}

/** Stars of a perfect answer: every task scores 0 to MAX_STARS. */
export const MAX_STARS = 3;

/** Per task: the tries, the pass mark (stars) and the bands (relative error in %, or degrees off the best angle). */
const DEFAULTS = {
  hit: { tries: 3, pass: 1, bands: null },
  predict: { tries: 1, pass: 1, bands: [2, 5, 10] },
  "best-angle": { tries: 3, pass: 3, bands: [0.5, 1, 2] },
};

const MAX_TRIES = 20;

/** A setting the task cannot use: a typed error naming it (param, reason, value). */
function bad(param, value, reason = "invalid") {
  return Object.assign(new Error(`task: ${param} = ${String(value).slice(0, 40)} is not valid`), { param, reason, value: String(value) });
}

/** Numbers of a comma list ("2,5,10"), or the numbers of an array; null if any is not a finite number. */
function numbers(raw) {
  const list = Array.isArray(raw) ? raw : String(raw).split(",");
  const out = list.map((s) => (typeof s === "number" ? s : s.trim() === "" ? NaN : Number(s)));
  return out.every(Number.isFinite) ? out : null;
}

/**
 * A task's settings (strings from the URL, mount()'s values, or a query: taskOf) checked:
 * {task, given, quantity, target: {x, y, r} | null, seed, tries, pass, bands}. Throws a
 * typed error naming the first setting that is wrong.
 */
export function settingsOf(query) {
  const raw = taskOf(query);
  const get = (k) => (raw && Object.hasOwn(raw, k) && raw[k] !== "" && raw[k] !== null && raw[k] !== undefined ? raw[k] : undefined);
  const task = get("task");
  if (!TASKS.includes(task)) throw bad("task", task, "unknown");
  const d = DEFAULTS[task];
  const given = get("given") ?? "v0";
  if (!["v0", "theta0"].includes(given)) throw bad("given", given, "unknown");
  const quantity = get("quantity") ?? "range";
  if (!Object.hasOwn(QUANTITIES, quantity)) throw bad("quantity", quantity, "unknown");
  let target = null;
  if (get("target") !== undefined) {
    const t = numbers(get("target"));
    if (!t || t.length < 2 || t.length > 3 || !(t[0] > 0) || (t.length === 3 && !(t[2] > 0))) throw bad("target", get("target"));
    target = { x: t[0], y: t[1], r: t[2] ?? defaultRadius(t[0]) };
  }
  const int = (k, lo, hi, dflt) => {
    const v = get(k);
    if (v === undefined) return dflt;
    const n = Number(v);
    if (!Number.isInteger(n) || n < lo || n > hi) throw bad(k, v);
    return n;
  };
  const seed = int("seed", 0, 2 ** 32 - 1, 1);
  const tries = int("tries", 1, MAX_TRIES, d.tries);
  const pass = int("pass", 1, MAX_STARS, d.pass);
  let bands = d.bands;
  if (get("bands") !== undefined) {
    bands = numbers(get("bands"));
    const rising = bands && bands.length === MAX_STARS && bands.every((b, i) => b > 0 && (i === 0 || b > bands[i - 1]));
    if (!rising) throw bad("bands", get("bands"));
  }
  return { task, given, quantity, target, seed, tries, pass, bands };
}

/** A target's radius when none is given: 4 % of its distance, at least 0.5 m, to 0.1 m. */
export function defaultRadius(x) {
  return Math.max(0.5, Math.round(x * 0.4) / 10);
}

/**
 * Uniform numbers in [0, 1) from a 32-bit seed: mulberry32 (Tommy Ettinger's public-domain
 * generator), so that the same seed gives every student's browser the same target.
 */
export function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * What a seed chooses for a target: the hidden launch value (θ0 in 20–70°, or V0 in 20–80 %
 * of `v0Range`) and how far down the descent the target sits (a slope angle of u·θ, u in
 * 0.3–0.9). The target is then a point of that flight (js/challenge.js asks solve()).
 */
export function seededAim(seed, given, v0Range) {
  const next = random(seed);
  const theta0 = Math.round((20 + 50 * next()) * 10) / 10;
  const v0 = Math.round(v0Range.min + (0.2 + 0.6 * next()) * (v0Range.max - v0Range.min));
  const u = 0.3 + 0.6 * next();
  return given === "v0" ? { theta0, u } : { v0, u };
}

/** The distance from (x, y) to the polyline of `points` ({x, y} each), m; Infinity for none. */
export function closest(points, x, y) {
  let best = Infinity;
  for (let i = 0; i < points.length; i++) {
    const a = points[i];
    const b = points[i + 1] || a;
    const dx = b.x - a.x;
    const dy = b.y - a.y;
    const len = dx * dx + dy * dy;
    const s = len > 0 ? Math.min(1, Math.max(0, ((x - a.x) * dx + (y - a.y) * dy) / len)) : 0;
    best = Math.min(best, Math.hypot(a.x + s * dx - x, a.y + s * dy - y));
  }
  return best;
}

/** Stars of a flight passing `d` from the centre of a target of radius `r`: its rings at r/3, 2r/3, r. */
export function ringStars(d, r) {
  if (!(d <= r)) return 0;
  return d <= r / 3 ? 3 : d <= (2 * r) / 3 ? 2 : 1;
}

/** Stars of an error `e` against `bands` (rising: three stars within the first). */
export function bandStars(e, bands) {
  const i = bands.findIndex((b) => e <= b);
  return i < 0 ? 0 : MAX_STARS - i;
}

/** The relative error of `value` against `exact`, in %. */
export function relativeError(value, exact) {
  return (Math.abs(value - exact) / Math.abs(exact)) * 100;
}

/** "PT12.34S": a duration in ms as xAPI wants it (ISO 8601). */
export function isoDuration(ms) {
  return `PT${Math.max(0, Math.round(ms / 10) / 100)}S`;
}
