// URL state: the query string read into validated values (with what was ignored and
// why), and the query string for a state. Pure: no DOM, no globals.
import { fmtPlain } from "./format.js";
import { localeOf } from "./locale.js";
import { LOCALES } from "./locales.js";

const LOCALE_CODES = LOCALES.map((l) => l.code);
import { TASK_KEYS, lockOf } from "./task.js";
import { AIRS, BALL_NAMES, CHARTS, DEFAULTS, DRAG_FLAGS, FLAGS, PARAM, checkValue, launchParams, noAir, parseCharts, parseFlag, parseNumber } from "./params.js";

const MAX_SHOWN = 60; // characters of an ignored parameter's name shown in the alert

/** The language asked for by ?locale= if the page has it, else null (no text needed). */
export function urlLocale(search) {
  try {
    return localeOf(new URLSearchParams(search).get("locale"));
  } catch {
    return null;
  }
}

/** Read the query string: {values, charts, embed, locale, task, lock, origin, ignored: ["name: reason", …]}. */
export function readUrl(search, text) {
  const out = { values: {}, charts: null, embed: false, locale: null, task: null, lock: [], origin: null, ignored: [] };
  let params;
  try {
    params = new URLSearchParams(search);
  } catch {
    return out;
  }
  const shortName = (n) => (n.length > MAX_SHOWN ? `${n.slice(0, MAX_SHOWN)}…` : n);
  const seen = new Set();
  for (const [name, raw] of params) {
    if (seen.has(name)) continue; // the first occurrence wins, like URLSearchParams.get
    seen.add(name);
    if (PARAM[name]) {
      const value = parseNumber(raw);
      const problem = checkValue(name, value, raw);
      if (problem) {
        const p = PARAM[name];
        const args = { name, default: fmtPlain(DEFAULTS[name]) };
        if (problem.reason === "required") out.ignored.push(text.t("url.empty", args));
        else if (problem.reason === "not-a-number") out.ignored.push(text.t("url.not_a_number", args));
        else {
          const range = text.t("check.range", { min: fmtPlain(p.page.min), max: fmtPlain(p.page.max), unit: text.t(`unit.${p.unit}`) });
          out.ignored.push(text.t("url.out_of_range", { ...args, range }));
        }
      } else {
        out.values[name] = value;
      }
    } else if (FLAGS.includes(name)) {
      const v = parseFlag(raw);
      if (v === null) out.ignored.push(text.t("url.flag", { name, default: DEFAULTS[name] ? 1 : 0 }));
      else out.values[name] = v;
    } else if (name === "air") {
      if (AIRS.includes(raw)) out.values.air = raw;
      else out.ignored.push(text.t("url.air", { airs: AIRS.join(", ") }));
    } else if (name === "embed") {
      const v = parseFlag(raw);
      if (v === null) out.ignored.push(text.t("url.embed"));
      else out.embed = v;
    } else if (name === "locale") {
      out.locale = localeOf(raw);
      if (!out.locale) out.ignored.push(text.t("url.locale", { locales: LOCALE_CODES.join(", ") }));
    } else if (name === "charts") {
      out.charts = parseCharts(raw);
      if (!out.charts) out.ignored.push(text.t("url.charts", { charts: CHARTS.join(", ") }));
    } else if (TASK_KEYS.includes(name)) {
      (out.task ||= {})[name] = raw; // js/challenge.js checks them
    } else if (name === "lock") {
      try {
        out.lock = lockOf(raw);
      } catch (e) {
        out.ignored.push(text.t("url.unknown", { name: `lock=${shortName(e.value)}` }));
      }
    } else if (name === "origin") {
      out.origin = raw; // where the score is posted (app.js)
    } else {
      out.ignored.push(text.t("url.unknown", { name: shortName(name) }));
    }
  }
  // A ball parameter means ball mode unless ?ball= says otherwise.
  if (out.values.ball === undefined && BALL_NAMES.some((n) => n in out.values)) out.values.ball = true;
  return out;
}

/** Query string for a state (only known parameters, in a fixed order). */
export function queryFor(values, { embed = false, charts = null, locale = null, task = null, lock = [], origin = null } = {}) {
  const q = new URLSearchParams();
  for (const [name, v] of Object.entries(launchParams(values))) q.set(name, String(v));
  // With no air the drag overlays are not drawn, so the URL does not ask for them.
  const off = noAir(values) ? DRAG_FLAGS : [];
  for (const name of FLAGS) if (values[name] && !off.includes(name)) q.set(name, "1");
  if (charts && charts.length < CHARTS.length) q.set("charts", charts.join(","));
  if (locale) q.set("locale", locale);
  for (const [k, v] of Object.entries(task || {})) q.set(k, v);
  if (lock.length) q.set("lock", lock.join(","));
  if (origin) q.set("origin", origin);
  if (embed) q.set("embed", "1");
  return q.toString();
}
