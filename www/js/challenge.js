// The challenge panel (docs/challenges.md): a teacher's task, loaded when a widget has one
// (task.js, instance.js). Hit the target (V0 or θ0 given, N tries, 1-3 stars by ring),
// predict the range, apex or time of flight (stars by relative-error bands), or find the
// best angle (stars by degrees off the exact optimum). Every exact value is the widget's
// own: solve() of the page's wasm, and the flight drawn (Widget.points). Each answer is
// scored and told: the "projectile-score" event on the widget's element (mount() and
// <projectile-widget>; app.js posts it to an embedding page, the H5P runnable sends xAPI),
// a line in the panel, and the widget's live region. Its words: i18n-task/<code>.js.
// Nothing from the URL becomes HTML: every text is set with textContent.
import {
  MAX_STARS, QUANTITIES, bandStars, closest, defaultRadius, relativeError, ringStars, seededAim, settingsOf,
} from "./challenge-score.js";
import { adoptStyle, featureWords } from "./feature.js";
import { fmtPlain, getPath } from "./format.js";
import { followChart, frameMap, overlayOf } from "./chart-frame.js";
import { PARAM, PARAM_NAMES, launchParams, parseNumber } from "./params.js";

// One import each (not a template): esbuild then shares no glob helper with the page.
const CATALOGS = {
  en: () => import("../i18n-task/en.js"),
  de: () => import("../i18n-task/de.js"),
  es: () => import("../i18n-task/es.js"),
  fr: () => import("../i18n-task/fr.js"),
  ru: () => import("../i18n-task/ru.js"),
};

const CSS = `.pw .task{border:2px solid currentColor;border-radius:6px;padding:.75rem;margin:0 0 1rem}
.pw .task h3{margin:0 0 .5rem}
.pw .task p{margin:.25rem 0 .5rem}
.pw .task input[type=text]{width:7em;font:inherit}
.pw .task-stars{font-size:1.5rem;letter-spacing:.15em;margin:.25rem 0}
.pw .task-result{font-weight:600}
.pw [data-param][data-locked] input[type=text]{border-style:dashed}
.pw[data-task-hide] .content{display:none}
.pw[data-task-hide=predict] [data-figure=trajectory],.pw[data-task-hide=predict] .chart-tools{display:none}`;

/** Parameters a task fixes itself: the world, ball and air always, and all but what the student finds. */
const FIXED = {
  hit: (s) => PARAM_NAMES.filter((n) => n !== (s.given === "v0" ? "theta0" : "v0")),
  predict: () => PARAM_NAMES,
  "best-angle": () => PARAM_NAMES.filter((n) => n !== "theta0"),
};

/** Opens the task `raw` (task.js's settings) in widget instance `inst`. */
export async function openChallenge(inst, raw) {
  adoptStyle(CSS);
  const t = await featureWords(CATALOGS, inst.text.code);
  if (!(await inst.ready) || inst.destroyed) return null; // no wasm: the widget says so, and there is nothing to judge with
  const challenge = new Challenge(inst, t, settingsOf(raw));
  inst.challenge = challenge;
  return challenge;
}

const el = (tag, attrs = {}, text) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
};

class Challenge {
  constructor(inst, t, settings) {
    Object.assign(this, { inst, t, settings, scope: inst.scope, text: inst.text });
    for (const n of FIXED[settings.task](settings)) if (!inst.locked.includes(n)) inst.locked.push(n);
    inst.controls.sync();
    inst.quiet = settings.task !== "hit"; // the launch's summary would tell a prediction or the best angle
    this.launch = launchParams(inst.state); // the task's launch, as it starts
    if (settings.task === "hit") this.aim();
    this.build();
    this.reset();
  }

  /** The widget's solve() of `params` (the page's wasm: the same exact model the charts draw). */
  solve(params) {
    return this.inst.wasm.solve(params);
  }

  /** The target: the teacher's, or a point of a flight the seed chose (so that it can be hit). */
  aim() {
    const { settings: s } = this;
    if (s.target) {
      this.target = s.target;
      return;
    }
    const hidden = seededAim(s.seed, s.given, PARAM.v0.page);
    const params = { ...this.launch, ...hidden };
    delete params.u;
    const theta = hidden.theta0 ?? this.launch.theta0;
    const r = this.solve({ ...params, at: [-hidden.u * theta] });
    const p = r.model === "vacuum" ? { x: r.vacuum.impact.x, y: -this.launch.h0 } : r.at[0].exact;
    const x = Math.round(p.x * 10) / 10;
    this.target = { x, y: Math.round(p.y * 10) / 10, r: defaultRadius(x) };
    this.hidden = hidden.theta0 ?? hidden.v0; // the solution
  }

  build() {
    const { t, scope, settings: s } = this;
    const id = (n) => scope.id(`task-${n}`);
    const root = (this.root = el("section", { class: "task", "aria-labelledby": id("h"), "data-task": s.task }));
    root.append(el("h3", { id: id("h"), tabindex: "-1" }, t(`task.${s.task}.title`)));
    this.statement = el("p", { "data-task-statement": "" }, this.statementText());
    root.append(this.statement);
    const form = el("form", { novalidate: "" });
    if (s.task === "predict") {
      const q = QUANTITIES[s.quantity];
      this.answer = el("input", { id: id("answer"), type: "text", name: "task-answer", inputmode: "decimal", autocomplete: "off", spellcheck: "false" });
      const label = el("label", { for: id("answer") }, t(`task.answer.${s.quantity}`, { unit: this.text.t(`unit.${q.unit}`) }));
      form.append(label, " ", this.answer);
    }
    const row = el("div", { class: "button-row" });
    this.go = el("button", { type: "submit", "data-action": s.task === "hit" ? "task-launch" : "task-check" }, t(s.task === "hit" ? "task.launch" : "task.check"));
    const again = el("button", { type: "button", "data-action": "task-reset" }, t("task.reset"));
    this.show = el("button", { type: "button", "data-action": "task-solution" }, t("task.solution"));
    row.append(this.go, again, this.show);
    form.append(row);
    root.append(form);
    this.tries = el("p", { "data-readout": "task.tries" });
    this.stars = el("p", { class: "task-stars", "data-readout": "task.stars" });
    this.result = el("p", { class: "task-result", "data-readout": "task.result" });
    this.solution = el("p", { "data-readout": "task.solution" });
    root.append(this.tries, this.stars, this.result, this.solution);
    form.addEventListener("submit", (ev) => {
      ev.preventDefault();
      this.answerNow();
    });
    again.addEventListener("click", () => this.reset());
    this.show.addEventListener("click", () => this.showSolution());
    const controls = scope.$("section.controls");
    controls.insertBefore(root, controls.querySelector("form"));
    this.inst.root.addEventListener("projectile-task", (ev) => {
      if (ev.detail === "reset") this.reset();
      else if (ev.detail === "solution") this.showSolution();
    });
    if (s.task === "hit") this.wireTarget();
  }

  /** The task in words: the target, or the launch to predict or optimise. */
  statementText() {
    const { t, settings: s, text } = this;
    const n = (x) => text.num(fmtPlain(x));
    // The launch as given; without θ0 where the student finds the angle.
    const launch = t(s.task === "best-angle" ? "task.world_text" : "task.launch_text", Object.fromEntries(PARAM_NAMES.map((p) => [p, n(this.launch[p] ?? 0)])));
    if (s.task === "hit") {
      const { x, y, r } = this.target;
      return t(`task.hit.${s.given}`, { x: n(x), y: n(y), r: n(r), v0: n(this.launch.v0), theta0: n(this.launch.theta0), tries: s.tries });
    }
    if (s.task === "predict") return t(`task.predict.${s.quantity}`, { launch });
    return t("task.best-angle.text", { launch });
  }

  /** Back to the start: every try again, nothing answered, the clock from now. */
  reset() {
    this.left = this.settings.tries;
    this.best = 0;
    this.answered = false;
    this.last = null;
    this.started = performance.now();
    this.solution.textContent = "";
    this.result.textContent = "";
    if (this.answer) this.answer.value = "";
    this.show.hidden = true;
    if (this.settings.task !== "hit") this.inst.root.dataset.taskHide = this.settings.task;
    this.update();
  }

  update() {
    const { t } = this;
    this.go.disabled = this.left <= 0;
    this.tries.textContent = this.left > 0 ? t("task.tries", { n: this.left }) : t("task.over");
    const stars = this.last ? this.last.stars : 0;
    // The stars drawn, and said in words (a screen reader reads the words only).
    this.stars.replaceChildren(el("span", { "aria-hidden": "true" }, `${"★".repeat(stars)}${"☆".repeat(MAX_STARS - stars)}`),
      el("span", { class: "visually-hidden" }, t("task.stars", { n: stars, max: MAX_STARS })));
    this.stars.hidden = !this.last;
  }

  /** The current launch, computed (a slider moved this frame is not yet drawn). */
  current() {
    const { inst } = this;
    if (inst.paramsDirty) {
      inst.paramsDirty = false;
      inst.compute();
    }
    return inst.result;
  }

  answerNow() {
    if (this.left <= 0) return;
    const { settings: s } = this;
    const judged = s.task === "hit" ? this.judgeHit() : s.task === "predict" ? this.judgePredict() : this.judgeBest();
    if (!judged) return;
    this.left -= 1;
    this.answered = true;
    this.best = Math.max(this.best, judged.stars);
    this.last = judged;
    const success = this.best >= s.pass;
    if (judged.stars === MAX_STARS || s.task === "predict") this.left = Math.min(this.left, 0);
    const done = this.left <= 0;
    if (done) {
      this.show.hidden = false;
      delete this.inst.root.dataset.taskHide;
    }
    const verdict = this.t(success ? "task.passed" : done ? "task.not_passed" : "task.again");
    this.result.textContent = this.text.num(`${judged.text} ${verdict}`);
    this.update();
    this.inst.scope.$("[data-live]").textContent = this.result.textContent;
    const detail = {
      task: s.task,
      score: this.best,
      maxScore: MAX_STARS,
      scaled: this.best / MAX_STARS,
      stars: judged.stars,
      success,
      completed: done || success,
      duration: performance.now() - this.started,
      response: judged.response,
      triesLeft: this.left,
    };
    this.inst.root.dispatchEvent(new CustomEvent("projectile-score", { detail }));
  }

  /** A query that states the launch (and the answer): the xAPI response. */
  response(extra = {}) {
    const p = launchParams(this.inst.state);
    return new URLSearchParams(Object.entries({ ...Object.fromEntries(PARAM_NAMES.map((n) => [n, p[n] ?? 0])), ...extra }).map(([k, v]) => [k, String(v)])).toString();
  }

  judgeHit() {
    const r = this.current();
    if (!r) return null;
    const { x, y, r: radius } = this.target;
    const d = closest(this.inst.widget.points(1000), x, y);
    const stars = ringStars(d, radius);
    const play = this.scope.$('[data-action="play"]');
    if (play && play.getAttribute("aria-pressed") !== "true") play.click(); // the flight flown
    const n = (v) => fmtPlain(Math.round(v * 100) / 100);
    const key = stars ? "task.hit.hit" : "task.hit.miss";
    const text = this.t(key, { theta0: n(this.inst.state.theta0), v0: n(this.inst.state.v0), d: n(d), stars, max: MAX_STARS });
    return { stars, text, response: this.response({ distance: n(d) }) };
  }

  judgePredict() {
    const { settings: s, t } = this;
    const q = QUANTITIES[s.quantity];
    const raw = this.answer.value;
    const value = parseNumber(raw, this.text.decimal);
    if (!Number.isFinite(value) || value <= 0) {
      this.result.textContent = t("task.answer.bad", { value: raw.slice(0, 40) });
      this.answer.focus();
      return null;
    }
    const r = this.solve(this.launch);
    const exact = getPath(r, r.model === "vacuum" ? q.vacuum : q.drag);
    const e = relativeError(value, exact);
    const stars = bandStars(e, s.bands);
    const n = (v) => fmtPlain(Math.round(v * 100) / 100);
    const unit = this.text.t(`unit.${q.unit}`);
    const text = t("task.predict.result", { value: n(value), exact: n(exact), unit, error: n(e), stars, max: MAX_STARS });
    return { stars, text, response: this.response({ [s.quantity]: value }) };
  }

  /** The exact best angle of the current launch (solve()'s optimum: with air, or 45° from the ground with none). */
  bestAngle() {
    const r = this.solve(launchParams(this.inst.state));
    return r.model === "vacuum" ? r.optimum : r.optimum.exact;
  }

  judgeBest() {
    this.current();
    const theta0 = this.inst.state.theta0;
    const best = this.bestAngle();
    const off = Math.abs(theta0 - best.theta0);
    const stars = bandStars(off, this.settings.bands);
    const n = (v) => fmtPlain(Math.round(v * 100) / 100);
    const text = this.t("task.best-angle.result", { theta0: n(theta0), off: n(off), stars, max: MAX_STARS });
    return { stars, text, response: this.response() };
  }

  /** The answer, in the panel (H5P's showSolutions; the button once the tries are used). */
  showSolution() {
    const { settings: s, t, text } = this;
    const n = (v) => text.num(fmtPlain(Math.round(v * 100) / 100));
    let words;
    if (s.task === "hit") {
      const hidden = this.hidden ?? this.search();
      words = hidden === null ? t("task.solution.none") : t(`task.solution.hit.${s.given}`, { value: n(hidden) });
    } else if (s.task === "predict") {
      const q = QUANTITIES[s.quantity];
      const r = this.solve(this.launch);
      words = t("task.solution.predict", { exact: n(getPath(r, r.model === "vacuum" ? q.vacuum : q.drag)), unit: text.t(`unit.${q.unit}`) });
    } else {
      const best = this.bestAngle();
      words = t("task.solution.best-angle", { theta0: n(best.theta0), range: n(best.range) });
    }
    delete this.inst.root.dataset.taskHide;
    this.solution.textContent = words;
    this.inst.scope.$("[data-live]").textContent = words;
  }

  /**
   * The value that hits a teacher's target (θ0 or V0 as given): the launch whose flight,
   * sampled by solve()'s exact points along it, passes nearest the centre; a scan, then a
   * golden-section refinement. null if even the nearest misses.
   */
  search() {
    const { settings: s } = this;
    const { x, y, r } = this.target;
    const key = s.given === "v0" ? "theta0" : "v0";
    const range = s.given === "v0" ? { min: 1, max: 89 } : PARAM.v0.page;
    const miss = (v) => {
      let res;
      try {
        const top = key === "theta0" ? v : this.launch.theta0; // slope angles from the launch's down to -89°
        res = this.solve({ ...this.launch, [key]: v, at: Array.from({ length: 80 }, (_, i) => top - ((top + 89) * i) / 79) });
      } catch {
        return Infinity;
      }
      if (res.model === "vacuum") return Infinity;
      return closest(res.at.map((a) => a.exact).filter((p) => p && Number.isFinite(p.x)), x, y);
    };
    let best = range.min;
    let bestMiss = Infinity;
    const steps = 88;
    for (let i = 0; i <= steps; i++) {
      const v = range.min + ((range.max - range.min) * i) / steps;
      const m = miss(v);
      if (m < bestMiss) [best, bestMiss] = [v, m];
    }
    let [a, b] = [best - (range.max - range.min) / steps, best + (range.max - range.min) / steps];
    for (let i = 0; i < 30; i++) {
      const c = b - (b - a) * 0.618;
      const d = a + (b - a) * 0.618;
      if (miss(c) < miss(d)) b = d;
      else a = c;
    }
    const v = (a + b) / 2;
    return miss(v) <= r ? v : null;
  }

  /** The target drawn over the trajectory chart, on an overlay of its own, kept in its frame. */
  wireTarget() {
    const redraw = () => requestAnimationFrame(() => this.drawTarget());
    this.inst.root.addEventListener("projectile-change", redraw);
    followChart(this.scope, redraw);
    redraw();
  }

  drawTarget() {
    const main = this.scope.$('canvas[data-chart="trajectory"]');
    if (!main || this.scope.destroyed) return;
    const o = overlayOf(main, "task");
    const ctx = o.getContext("2d");
    const map = frameMap(this.inst.widget);
    if (!map) return;
    const { x, y, r } = this.target;
    const s = window.devicePixelRatio || 1;
    const [l, top, right, b] = map.plot;
    ctx.save();
    ctx.beginPath();
    ctx.rect(l, top, right - l, b - top);
    ctx.clip();
    const cx = map.px(x);
    const cy = map.py(y);
    ctx.strokeStyle = getComputedStyle(o).color || "#000";
    ctx.lineWidth = 2 * s;
    for (const f of [1, 2 / 3, 1 / 3]) {
      ctx.beginPath();
      ctx.ellipse(cx, cy, Math.max(2 * s, Math.abs(map.px(x + r * f) - cx)), Math.max(2 * s, Math.abs(map.py(y + r * f) - cy)), 0, 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.font = `${13 * s}px sans-serif`;
    ctx.fillStyle = ctx.strokeStyle;
    ctx.textBaseline = "top"; // below the rings, where the chart's own labels are not
    ctx.fillText(this.t("task.target.key"), cx + 6 * s, cy + Math.abs(map.py(y - r) - cy) + 4 * s);
    ctx.restore();
  }
}
