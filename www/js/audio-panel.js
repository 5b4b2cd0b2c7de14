// The audio trace panel ("Hear the curve", or Alt+Shift+A): one curve at a time (RK4, the
// analytic formulas, or a kept flight) as sound (sonify.js), a slider that steps through its
// points with the probe following and the reading announced, the points of interest (apex,
// launch level, impact, asymptote) as buttons with their values, speed and volume, and the
// spoken results' switch (speech.js). Loaded on first use (when-used.js, wireAudio) with its
// words (i18n-audio/) and styles. The curve's points come from the widget (Widget.points,
// its RK4 rows with the analytic x, y, t beside them; a kept flight's from a Widget of its
// own with no canvas), never from a second physics in JS.
import { audioWords } from "./audio-words.js";
import { adoptStyle, el } from "./feature.js";
import { fmtMeasure } from "./format.js";
import { showKeys } from "./keys-dialog.js";
import { SPEEDS, audioTime, fromRows, planTrace, playPlan } from "./sonify.js";
import { LEVELS, Speech } from "./speech.js";

export { showKeys };

/** Points the slider steps through, and points the sound is drawn through. */
export const STEPS = 101;
const SOUND_POINTS = 301;
const MARKS = ["apex", "level", "impact"];

const CSS = `.pw .audio{border:1px solid var(--pw-border);border-radius:6px;padding:.75rem;margin:.5rem 0}
.pw .audio h3{margin:0 0 .25rem}
.pw .audio .audio-settings{display:flex;flex-wrap:wrap;gap:.5rem 1.25rem;margin:.5rem 0}
.pw .audio .audio-settings>span,.pw .audio fieldset>span{display:inline-flex;flex-wrap:wrap;align-items:center;gap:.4rem;max-width:100%;min-width:0}
.pw .audio select{font:inherit;max-width:100%}
.pw .audio .audio-settings input[type=range]{width:8rem}
.pw .audio .audio-point{display:block;width:100%}
.pw .audio h4{margin:.75rem 0 .25rem}
.pw .audio ul{list-style:none;padding:0;margin:0;display:flex;flex-direction:column;align-items:flex-start;gap:.3rem}
.pw .audio [data-audio-mark]{text-align:left;border-radius:6px}
.pw .audio fieldset{border:0;padding:0;margin:.75rem 0 0;display:flex;flex-wrap:wrap;align-items:center;gap:.4rem 1.25rem}
.pw .audio legend{font-weight:600;padding:0;margin-bottom:.25rem}`;

const panels = new WeakMap(); // by Instance
const byRoot = new WeakMap(); // the same panels, by the widget's element

async function panelOf(inst) {
  if (!panels.has(inst)) {
    adoptStyle(CSS);
    const [t, speech] = await Promise.all([audioWords(inst.text.code), Speech.of(inst)]);
    panels.set(inst, new AudioPanel(inst, t, speech));
    byRoot.set(inst.root, panels.get(inst));
  }
  return panels.get(inst);
}

/** The panel's button: shows or hides it. */
export async function toggleAudio(inst, button) {
  const p = await panelOf(inst);
  p.show(p.root.hidden);
  if (!p.root.hidden) p.root.querySelector("h3").focus();
  if (button) button.setAttribute("aria-expanded", String(!p.root.hidden));
  return p;
}

/** Alt+Shift+A: the panel shown, the focus on its point slider. */
export async function focusAudio(inst) {
  const p = await panelOf(inst);
  p.show(true);
  p.slider.focus();
  return p;
}

/** Spoken results left on at the last visit: listening again, with no panel shown. */
export function startSpeech(inst) {
  return Speech.of(inst);
}

/**
 * What the panel of the widget at `root` plays now (its curve, axis, speed and volume),
 * rendered by the same graph (playPlan) on an OfflineAudioContext: stereo at `rate` Hz,
 * the plan's 0 at the buffer's start. Resolves to {plan, buffer}, or null with no panel.
 */
export async function renderTrace(root, rate = 22050) {
  const p = byRoot.get(root);
  if (!p || !p.curve) return null;
  const plan = p.plan();
  const ctx = new OfflineAudioContext(2, Math.ceil((plan.duration + 0.5) * rate), rate);
  playPlan(ctx, plan, { volume: p.volume / 100, delay: 0 });
  return { plan, buffer: await ctx.startRendering() };
}

class AudioPanel {
  constructor(inst, t, speech) {
    Object.assign(this, { inst, t, speech, text: inst.text, scope: inst.scope });
    this.source = "numeric";
    this.speed = SPEEDS.indexOf(1);
    this.volume = 80;
    this.index = 0;
    this.curve = null;
    this.ctx = null;
    this.playing = null; // {handle, timer}
    this.build();
    this.scope.listen(inst.root, "projectile-change", () => this.refresh());
    this.scope.cleanups.push(() => this.stop());
    this.refresh();
  }

  build() {
    const { t, scope } = this;
    const id = (n) => scope.id(`audio-${n}`);
    const root = (this.root = el("section", { class: "audio", "aria-labelledby": id("h"), "data-audio": "" }));
    root.hidden = true;
    root.append(el("h3", { id: id("h"), tabindex: "-1" }, t("audio.title")), el("p", { class: "hint", id: id("intro") }, t("audio.intro")));
    const row = el("div", { class: "button-row" });
    this.play = el("button", { type: "button", class: "small", "data-action": "audio-play", "aria-pressed": "false" }, t("audio.play"));
    row.append(this.play);
    const select = (name, label, options) => {
      const s = el("select", { id: id(name), "data-audio-setting": name });
      for (const [value, words] of options) s.append(el("option", { value }, words));
      const wrap = el("span");
      wrap.append(el("label", { for: id(name) }, t(label)), s);
      return [wrap, s];
    };
    const [sourceWrap, source] = select("source", "audio.source", []);
    const [axisWrap, axis] = select("axis", "audio.axis", [["time", t("audio.axis.time")], ["x", t("audio.axis.x")]]);
    const [speedWrap, speed] = select("speed", "audio.speed", SPEEDS.map((s, i) => [String(i), `×${this.text.num(String(s))}`]));
    const volume = el("input", { type: "range", id: id("volume"), min: "0", max: "100", step: "10", "data-audio-setting": "volume" });
    const volumeWrap = el("span");
    volumeWrap.append(el("label", { for: id("volume") }, t("audio.volume")), volume);
    Object.assign(this, { sourceSelect: source, axisSelect: axis, speedSelect: speed, volumeInput: volume });
    const settings = el("div", { class: "audio-settings" });
    settings.append(sourceWrap, axisWrap, speedWrap, volumeWrap);
    this.slider = el("input", { type: "range", class: "audio-point", id: id("point"), name: "trace", min: "0", max: String(STEPS - 1), step: "1", value: "0", "aria-describedby": id("intro"), "data-audio-point": "" });
    this.reading = el("p", { class: "hint", id: id("reading"), "data-audio-reading": "" });
    this.marks = el("ul", { "aria-labelledby": id("marks") });
    this.live = el("p", { class: "visually-hidden", role: "status", "aria-live": "polite", "data-audio-live": "" });
    const speech = el("fieldset");
    const on = el("input", { type: "checkbox", id: id("speech"), "data-speech": "" });
    const [levelWrap, level] = select("speech-level", "speech.level", LEVELS.map((l) => [l, t(`speech.level.${l}`)]));
    const onLabel = el("label", { for: id("speech"), class: "check" });
    onLabel.append(on, el("span", {}, t("speech.on")));
    speech.append(el("legend", {}, t("speech.legend")), onLabel, levelWrap);
    this.speechNote = el("p", { class: "hint", "data-speech-note": "" }, t("speech.none"));
    this.speechNote.hidden = this.speech.available;
    speech.append(this.speechNote);
    root.append(row, settings, el("label", { for: id("point") }, t("audio.point")), this.slider, this.reading,
      el("h4", { id: id("marks") }, t("audio.marks")), this.marks, speech, this.live);
    // Where it goes: under the flight's buttons, beside the chart it describes.
    const flight = scope.$(".flight");
    if (flight) flight.after(root);
    else scope.root.append(root);
    // Settings.
    axis.value = "time";
    speed.value = String(this.speed);
    this.setVolume(this.volume, false);
    on.checked = Boolean(this.speech.level);
    level.value = this.speech.level || "results";
    source.addEventListener("focus", () => this.fillSources());
    source.addEventListener("change", () => {
      this.source = source.value;
      this.refresh();
    });
    axis.addEventListener("change", () => this.restart());
    speed.addEventListener("change", () => this.setSpeed(Number(speed.value), false));
    volume.addEventListener("input", () => this.setVolume(Number(volume.value), false));
    on.addEventListener("change", () => this.speech.set(on.checked ? level.value : null));
    level.addEventListener("change", () => {
      if (on.checked) this.speech.set(level.value);
    });
    this.play.addEventListener("click", () => (this.playing ? this.stop(true) : this.start()));
    this.slider.addEventListener("input", () => this.goTo(Number(this.slider.value), true));
    root.addEventListener("keydown", (ev) => this.key(ev));
  }

  /** The panel's own keys (keys-dialog.js lists them): not in a menu, where letters choose. */
  key(ev) {
    if (ev.target.tagName === "SELECT" && !ev.altKey) return;
    const digit = /^Digit(\d)$/.exec(ev.code);
    let act = null;
    if (ev.altKey && digit && !ev.ctrlKey && !ev.metaKey) act = () => this.setSpeed((Number(digit[1]) + 9) % 10);
    else if (ev.altKey || ev.ctrlKey || ev.metaKey) return;
    else if (ev.code === "KeyH") act = () => (this.playing ? this.stop(true) : this.start());
    else if (ev.code === "KeyV") act = () => this.setVolume(this.volume + (ev.shiftKey ? -10 : 10));
    else if (ev.code === "KeyN") act = () => this.nextMark(ev.shiftKey ? -1 : 1);
    if (!act) return;
    ev.preventDefault();
    act();
  }

  show(on) {
    this.root.hidden = !on;
    this.inst.scope.$('[data-action="audio"]')?.setAttribute("aria-expanded", String(on));
    if (on) this.refresh();
    else this.stop();
  }

  fillSources() {
    const { t } = this;
    const kept = this.inst.kept ? this.inst.kept.list : [];
    const r = this.inst.result;
    const options = r && r.vacuum ? [["numeric", t("audio.source.numeric")]] : [["numeric", t("audio.source.numeric")], ["analytic", t("audio.source.analytic")]];
    kept.forEach((launch, i) => {
      if (launch.k > 0) options.push([`kept${i}`, t("audio.source.kept", { n: i + 1 })]);
    });
    if (!options.some(([v]) => v === this.source)) this.source = "numeric";
    this.sourceSelect.replaceChildren(...options.map(([value, words]) => el("option", { value }, words)));
    this.sourceSelect.value = this.source;
  }

  /** The curve of the chosen source: {points: [{t, x, y, theta}], marks}. */
  curveOf(n) {
    const { inst } = this;
    const kept = /^kept(\d+)$/.exec(this.source);
    if (kept && inst.wasm && inst.kept) {
      const launch = inst.kept.list[Number(kept[1])];
      const w = new inst.wasm.Widget({}, inst.text.catalog); // no canvas: nothing drawn
      try {
        const r = w.set({ ...launch });
        return fromRows(w.points(n), r, "numeric");
      } finally {
        w.free();
      }
    }
    const r = inst.result;
    if (!inst.widget || !r) return null;
    return fromRows(inst.widget.points(n), r, r.vacuum ? "vacuum" : this.source);
  }

  /** A new launch, source or setting: the curve again, the sound stopped, the point kept in range. */
  refresh() {
    if (this.root.hidden) return;
    this.stop();
    this.fillSources();
    let steps;
    let sound;
    try {
      steps = this.curveOf(STEPS);
      sound = this.curveOf(SOUND_POINTS);
    } catch {
      steps = null;
    }
    this.curve = steps && steps.points.length > 1 ? { steps, sound } : null;
    this.slider.max = String(this.curve ? steps.points.length - 1 : 0);
    this.index = Math.min(this.index, Number(this.slider.max));
    this.showMarks();
    this.goTo(this.index, false);
  }

  plan() {
    const { sound } = this.curve;
    const points = sound.points.slice();
    const apex = sound.marks.apex;
    if (apex) {
      // the apex itself among the points, so that the highest pitch is at its time
      const i = points.findIndex((p) => p.t > apex.t);
      if (i > 0) points.splice(i, 0, { t: apex.t, x: apex.x, y: apex.y });
    }
    return planTrace(points, sound.marks, { axis: this.axisSelect.value, speed: SPEEDS[this.speed] });
  }

  showMarks() {
    const { t, text } = this;
    this.marks.replaceChildren();
    if (!this.curve) return;
    const n = (v) => text.num(fmtMeasure(v));
    const m = this.curve.steps.marks;
    const plan = planTrace(this.curve.sound.points, this.curve.sound.marks);
    const level = plan.earcons.find((e) => e.kind === "level");
    const rows = [
      ["apex", m.apex && t("audio.mark.apex", { t: n(m.apex.t), x: n(m.apex.x), y: n(m.apex.y) }), m.apex && m.apex.t],
      ["level", level && t("audio.mark.level", { t: n(level.t), x: n(level.x) }), level && level.t],
      ["impact", m.impact && t("audio.mark.impact", { t: n(m.impact.t), x: n(m.impact.x) }), m.impact && m.impact.t],
      ["asymptote", Number.isFinite(m.asymptote) && m.impact && t("audio.mark.asymptote", { x: n(m.asymptote), l: n(m.impact.x) }), m.impact && m.impact.t],
    ];
    this.markTimes = {};
    for (const [kind, words, at] of rows) {
      if (!words) continue;
      this.markTimes[kind] = at;
      const b = el("button", { type: "button", class: "small", "data-audio-mark": kind }, words);
      b.addEventListener("click", () => {
        this.goTo(this.nearest(at), true);
        this.say(words);
      });
      const li = el("li");
      li.append(b);
      this.marks.append(li);
    }
  }

  nearest(time) {
    const pts = this.curve.steps.points;
    let best = 0;
    pts.forEach((p, i) => {
      if (Math.abs(p.t - time) < Math.abs(pts[best].t - time)) best = i;
    });
    return best;
  }

  /** N / Shift+N: the next (or previous) of apex, launch level and impact from the point shown. */
  nextMark(dir) {
    if (!this.curve) return;
    const marks = MARKS.filter((k) => k in this.markTimes).map((k) => [k, this.nearest(this.markTimes[k])]);
    const next = dir > 0 ? marks.find(([, i]) => i > this.index) : [...marks].reverse().find(([, i]) => i < this.index);
    if (!next) return;
    this.goTo(next[1], true);
    this.say(this.marks.querySelector(`[data-audio-mark="${next[0]}"]`).textContent);
  }

  /** Point `i` shown: the slider, its reading, the probe at it (the current flight only). */
  goTo(i, announce) {
    const { t, text } = this;
    if (!this.curve) {
      this.reading.textContent = "";
      this.slider.removeAttribute("aria-valuetext");
      return;
    }
    const pts = this.curve.steps.points;
    this.index = Math.max(0, Math.min(pts.length - 1, Math.round(i)));
    const p = pts[this.index];
    if (document.activeElement !== this.slider || Number(this.slider.value) !== this.index) this.slider.value = String(this.index);
    const n = (v) => text.num(fmtMeasure(v));
    const words = t("audio.point.text", { i: this.index + 1, n: pts.length, t: n(p.t), x: n(p.x), y: n(p.y) });
    this.reading.textContent = words;
    this.slider.setAttribute("aria-valuetext", words);
    if (!this.source.startsWith("kept") && Number.isFinite(p.theta) && this.inst.probe) this.inst.probe.set(p.theta);
    if (announce) this.speech.reading(words);
  }

  say(words) {
    this.live.textContent = words;
    this.speech.reading(words);
  }

  /** Speed `i` of SPEEDS; `tell`: say it (a key did it, not the menu, which says it itself). */
  setSpeed(i, tell = true) {
    this.speed = Math.max(0, Math.min(SPEEDS.length - 1, i));
    this.speedSelect.value = String(this.speed);
    if (tell) this.say(this.t("audio.speed.now", { s: this.text.num(String(SPEEDS[this.speed])) }));
    this.restart();
  }

  /** Volume `v` %; `tell`: say it (a key did it, not the slider, which says it itself). */
  setVolume(v, tell = true) {
    this.volume = Math.max(0, Math.min(100, v));
    this.volumeInput.value = String(this.volume);
    this.volumeInput.setAttribute("aria-valuetext", `${this.volume} %`);
    if (this.playing) this.playing.handle.master.gain.value = this.volume / 100;
    if (tell) this.say(this.t("audio.volume.now", { v: this.volume }));
  }

  /** A setting changed while playing: on from the point reached, with the new setting. */
  restart() {
    if (this.playing) {
      this.stop();
      this.start();
    }
  }

  start() {
    if (!this.curve) return;
    const Ctx = window.AudioContext || window.webkitAudioContext;
    if (typeof Ctx !== "function") {
      this.say(this.t("audio.no_audio"));
      return;
    }
    this.ctx ||= new Ctx();
    this.ctx.resume().catch(() => {});
    const plan = this.plan();
    const pts = this.curve.steps.points;
    if (this.index >= pts.length - 1) this.goTo(0, false);
    // The plan's audio time at the point shown: that point's step in the plan.
    const from = audioTime(plan, this.curve.steps.points[this.index], this.axisSelect.value, SPEEDS[this.speed], pts[0], pts[pts.length - 1]);
    const handle = playPlan(this.ctx, plan, { volume: this.volume / 100, from });
    const zero = this.ctx.currentTime + 0.05 - from;
    const follow = () => {
      const now = this.ctx.currentTime - zero;
      if (now >= plan.duration) {
        this.stop();
        this.goTo(pts.length - 1, false);
        return;
      }
      let i = this.index;
      while (i < pts.length - 1 && audioTime(plan, pts[i + 1], this.axisSelect.value, SPEEDS[this.speed], pts[0], pts[pts.length - 1]) <= now) i++;
      if (i !== this.index) this.goTo(i, false);
    };
    this.playing = { handle, timer: setInterval(follow, 200) };
    this.play.setAttribute("aria-pressed", "true");
    this.play.textContent = this.t("audio.stop");
    this.say(this.t("audio.playing", { s: this.text.num(String(SPEEDS[this.speed])) }));
  }

  stop(told) {
    if (!this.playing) return;
    clearInterval(this.playing.timer);
    this.playing.handle.stop();
    this.playing = null;
    this.play.setAttribute("aria-pressed", "false");
    this.play.textContent = this.t("audio.play");
    if (told) this.say(this.t("audio.stopped"));
  }
}
