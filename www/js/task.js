// A teacher's task, the part the first view carries: task= and lock= as the URL, mount()
// and <projectile-widget> give them, and the lock held on every path that sets a value.
// The challenge itself (js/challenge.js: its panel, judging, words and styles) loads only
// when a widget has a task. docs/challenges.md.
import { PARAM_NAMES } from "./params.js";

/** A task's settings, each a URL parameter of its own (js/challenge-score.js checks them). */
export const TASK_KEYS = ["task", "given", "target", "seed", "tries", "bands", "pass", "quantity"];

/**
 * The locked parameters of `raw` (an array of names or "v0,theta0"), or throws a typed
 * error naming the first name that is not a parameter.
 */
export function lockOf(raw) {
  if (raw === undefined || raw === null || raw === "") return [];
  const names = (Array.isArray(raw) ? raw : String(raw).split(",")).map((s) => String(s).trim()).filter(Boolean);
  const bad = names.find((n) => !PARAM_NAMES.includes(n));
  if (bad !== undefined) throw Object.assign(new Error(`lock: ${bad} is not a parameter`), { param: "lock", reason: "unknown", value: bad });
  return [...new Set(names)];
}

/** `values` less the locked parameters that it would change (presets, reset, set()). */
export function unlocked(values, locked, state) {
  const out = { ...values };
  for (const name of locked) if (name in out && out[name] !== state[name]) delete out[name];
  return out;
}

/** The error of set() asking to change a locked parameter, or null. */
export function lockedChange(values, locked, state) {
  const name = locked.find((n) => n in values && values[n] !== state[n]);
  return name === undefined ? null : Object.assign(new Error(`set: ${name} is fixed by the task`), { param: name, reason: "locked", value: values[name] });
}
