// Spoken results (SpeechSynthesis, no screen reader needed): off by default; once turned on
// (the audio panel's checkbox) the choice is remembered in localStorage (STORE) and this
// module is loaded with the widget (when-used.js). It speaks what the live region says
// after each change, in the widget's language, at the detail chosen: "brief" (range, apex,
// asymptote, in spoken units), "results" (the live region's text) or "all" (that, and the
// audio trace's readings as it steps).
import { audioWords } from "./audio-words.js";
import { fmtMeasure, getPath } from "./format.js";

/** The localStorage key: absent when off, else the level. */
export const STORE = "projectile-widget.speech";
export const LEVELS = ["brief", "results", "all"];

const voices = new WeakMap();

/** The level remembered, or null when spoken results are off (or storage is refused). */
export function rememberedLevel() {
  try {
    const v = localStorage.getItem(STORE);
    return LEVELS.includes(v) ? v : null;
  } catch {
    return null;
  }
}

export class Speech {
  constructor(inst, t) {
    Object.assign(this, { inst, t });
    this.level = rememberedLevel();
    this.observer = null;
  }

  /** The instance's Speech, made (and listening, if on) on first use. */
  static async of(inst) {
    if (!voices.has(inst)) {
      const sp = new Speech(inst, await audioWords(inst.text.code));
      voices.set(inst, sp);
      sp.listen();
    }
    return voices.get(inst);
  }

  get available() {
    return typeof speechSynthesis !== "undefined" && typeof SpeechSynthesisUtterance === "function";
  }

  /** On at `level`, or off with null; remembered. */
  set(level) {
    this.level = LEVELS.includes(level) ? level : null;
    try {
      if (this.level) localStorage.setItem(STORE, this.level);
      else localStorage.removeItem(STORE);
    } catch {
      // storage refused: on for this page only
    }
    if (!this.level && this.available) speechSynthesis.cancel();
    this.listen();
  }

  listen() {
    const live = this.inst.scope.$("[data-live]");
    if (this.observer || !live) return;
    this.observer = new MutationObserver(() => {
      if (this.level && live.textContent) this.speak(this.level === "brief" ? this.brief() : live.textContent);
    });
    this.observer.observe(live, { childList: true, characterData: true, subtree: true });
    this.inst.scope.cleanups.push(() => this.observer.disconnect());
  }

  /** Range, apex and asymptote of the current result, in words. */
  brief() {
    const r = this.inst.result;
    const n = (path) => this.inst.text.num(fmtMeasure(getPath(r, path)));
    if (!r) return "";
    return r.vacuum
      ? this.t("speech.brief.vacuum", { l: n("vacuum.impact.x"), h: n("vacuum.apex.y") })
      : this.t("speech.brief", { l: n("impact.exact.x"), h: n("apex.exact.y"), x: n("asymptote.exact") });
  }

  /** A reading of the audio trace: spoken at level "all" only. */
  reading(text) {
    if (this.level === "all") this.speak(text);
  }

  speak(text) {
    if (!text || !this.available) return;
    speechSynthesis.cancel(); // the newest result, not a queue of stale ones
    const u = new SpeechSynthesisUtterance(text);
    u.lang = this.inst.root.lang || this.inst.text.code;
    speechSynthesis.speak(u);
  }
}
