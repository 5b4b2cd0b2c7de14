// The launch controls: a slider and a number field per parameter (built from the
// schema), preset and gravity buttons, flag checkboxes, reset and export buttons.
// Owns no state: it edits the widget's `state` and reports through callbacks.
import { fmtPlain, fmtVterm } from "./format.js";
import {
  BALL_NAMES, DRAG_FLAGS, FLAGS, PARAM, PARAM_NAMES, PLANETS, PROJECTILES, airless, checkValue, parseNumber, problemText, sliderValueOf,
  valueFromSlider,
} from "./params.js";

const PRESETS = Object.fromEntries([...PROJECTILES, ...PLANETS].map((p) => [p.id, p]));
const EARTH_G = PLANETS.find((p) => p.id === "earth").values.g;

/**
 * The values a preset button sets: in ball mode a projectile sets its ball and V0 and a
 * world its gravity and air (none: rho = 0); in k mode the paper's k and V0, or a world's
 * gravity and its name (`air`: the Moon's draws the vacuum, k stays for the next world).
 */
export function presetValues(preset, ball) {
  if (preset.ball) return ball ? { v0: preset.values.v0, ...preset.ball } : preset.values;
  if (!ball) return { ...preset.values, air: preset.id };
  return preset.air
    ? { ...preset.values, rho: preset.air.rho, air: preset.id, altitude: null }
    : { ...preset.values, rho: 0, air: preset.id, altitude: null };
}

/** Where a folding panel's open state is kept: "1" or "0" per panel name, nothing else. */
const FOLD_KEY = "projectile-widget.fold.";

/** localStorage, or null where it is refused (a sandboxed frame, storage turned off). */
function storage() {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

export class Controls {
  /**
   * `on`: {apply(values), changed(), reset(), exportCsv(), exportPng(chart)}.
   */
  constructor(scope, text, messages, state, on) {
    this.scope = scope;
    this.text = text;
    this.messages = messages;
    this.state = state;
    this.on = on;
  }

  valueText(name, value) {
    const unit = this.text.t(`unit.${PARAM[name].unit}.spoken`);
    const key = this.text.has(`param.${name}.valuetext`) ? `param.${name}.valuetext` : "param.valuetext";
    return this.text.num(this.text.t(key, { value: fmtPlain(value), unit, vterm: fmtVterm(value) }));
  }

  /** `field` shows `shown`; its error goes, unless `keepErrors` and the value shown stays the same. */
  show(field, name, shown, keepErrors) {
    if (!keepErrors || field.value !== shown) this.messages.field(name, null);
    field.value = shown;
  }

  /**
   * Copy the state into the controls. `skipField` is a number field the user is typing in;
   * `keepErrors`: the error beside a field whose shown value stays the same stays (an attribute's
   * error beside the valid value it fell back to); a field whose value changes loses its error,
   * which was about what it showed before.
   */
  sync(skipField = null, keepErrors = false) {
    const { scope, state } = this;
    for (const name of PARAM_NAMES) {
      const field = scope.numberField(name);
      if (field !== skipField) {
        // The field now shows the valid value: an error about what was typed before goes too.
        this.show(field, name, this.text.num(fmtPlain(state[name])), keepErrors);
      }
      const s = scope.slider(name);
      s.value = String(sliderValueOf(name, state[name]));
      s.setAttribute("aria-valuetext", this.valueText(name, state[name]));
    }
    for (const name of FLAGS) scope.checkbox(name).checked = Boolean(state[name]);
    for (const name of BALL_NAMES) {
      const field = scope.numberField(name);
      const v = state[name];
      if (field !== skipField) {
        this.show(field, name, typeof v === "number" ? this.text.num(fmtPlain(v)) : "", keepErrors);
      }
    }
    scope.$("[data-ball-fields]").hidden = !state.ball;
    // In ball mode k is the ball's: shown (clamped on the slider), not set.
    scope.slider("k").disabled = state.ball;
    scope.numberField("k").readOnly = state.ball;
    for (const name of this.locked || []) this.lock(name);
    const vterm = scope.$('[data-readout="vterm"]');
    if (vterm) vterm.textContent = this.text.num(fmtVterm(state.k));
    this.syncPresets();
  }

  /** A parameter fixed by the task (task.js): its value shown read-only, and said to be fixed. */
  lock(name) {
    const { scope } = this;
    scope.slider(name).disabled = true;
    scope.numberField(name).readOnly = true;
    scope.$(`[data-param="${name}"]`).dataset.locked = "";
    const note = scope.root.querySelector(`#${scope.id(`${name}-range`)}`);
    note.className = "hint";
    note.textContent = this.text.t("lock.fixed");
  }

  /** aria-pressed on the preset buttons whose values are all current. */
  syncPresets() {
    for (const b of this.scope.$$("[data-preset], [data-gravity]")) {
      const preset = PRESETS[b.dataset.preset || b.dataset.gravity];
      const values = preset && presetValues(preset, this.state.ball);
      const on = Boolean(values) && Object.entries(values).every(([k, v]) => k === "altitude" || this.state[k] === v);
      b.setAttribute("aria-pressed", String(on));
    }
  }

  /** The notes of ball mode from a result: regime, clamping, vacuum, the paper's k; and k mode's kept k. */
  syncBall(r) {
    const { scope, state, text } = this;
    const notes = [];
    const k = PARAM.k.page;
    const vacuum = Boolean(r && r.vacuum);
    const clamped = state.ball && !vacuum && r && r.ball && (r.ball.k < k.min || r.ball.k > k.max);
    if (r && r.vacuum) notes.push(text.t("ball.note.vacuum"));
    if (r && r.ball && r.ball.regime) for (const n of r.ball.regime.notes) notes.push(text.t(`ball.note.${n}`));
    const kNote = scope.$('[data-note="k-ball"]');
    kNote.hidden = !state.ball || vacuum;
    if (state.ball && !vacuum) {
      kNote.textContent = text.num(clamped
        ? text.t("ball.note.clamped", { k: fmtPlain(r.ball.k), edge: fmtPlain(r.ball.k < k.min ? k.min : k.max) })
        : text.t("ball.note.k_from_ball"));
      if (clamped) notes.push(kNote.textContent);
    }
    const match = state.ball && PROJECTILES.find((p) => Object.entries(p.ball).every(([n, v]) => state[n] === v));
    if (match && r && r.ball && !vacuum) {
      const diff = ((r.ball.k / match.values.k - 1) * 100).toFixed(1);
      notes.push(text.t("ball.note.paper", { ball: text.t(`preset.${match.id}`), paper: fmtPlain(match.values.k), k: fmtPlain(r.ball.k), diff }));
    }
    scope.$("[data-ball-notes]").replaceChildren(...notes.map((n) => {
      const li = document.createElement("li");
      li.textContent = text.num(n);
      return li;
    }));
    const kept = scope.$('[data-note="kept-k"]');
    const moon = !state.ball && vacuum;
    kept.hidden = state.ball || (state.g === EARTH_G && !moon);
    if (moon) kept.textContent = text.num(text.t("note.moon_k", { k: fmtPlain(state.k) }));
    else if (!kept.hidden) kept.textContent = text.num(text.t("ball.note.kept_k", { k: fmtPlain(state.k), g: fmtPlain(state.g), ratio: fmtPlain(2 * state.g * state.k) }));
    this.syncOverlays(vacuum);
  }

  /** The overlays that show or compare with drag: disabled with no air, with the reason. */
  syncOverlays(vacuum) {
    const hint = this.scope.$('[data-note="noair-flags"]');
    hint.hidden = !vacuum;
    for (const name of DRAG_FLAGS) {
      const box = this.scope.checkbox(name);
      box.disabled = vacuum;
      if (vacuum) box.setAttribute("aria-describedby", hint.id);
      else box.removeAttribute("aria-describedby");
    }
  }

  /** Ball mode's number fields: a value in its page range, or (altitude) empty for "use rho". */
  wireBall() {
    const { scope, state, on } = this;
    for (const name of BALL_NAMES) {
      const field = scope.numberField(name);
      field.addEventListener("input", () => {
        const raw = field.value;
        if (name === "altitude" && raw.trim() === "") {
          this.messages.field(name, null);
          state.altitude = null;
          on.changed();
          return;
        }
        const value = parseNumber(raw, this.text.decimal);
        let problem = checkValue(name, value, raw);
        if (!problem && name === "altitude" && state.air !== "earth") problem = { param: name, reason: "conflict" };
        this.messages.field(name, problem && (problem.reason === "conflict" ? this.text.t("check.altitude_earth") : problemText(problem, this.text)));
        if (problem) return; // keep the last valid state drawn
        state[name] = value;
        if (name === "rho") state.altitude = null;
        if (name === "rho" && value > 0 && airless(state.air)) state.air = "earth"; // air again: Earth's gas
        this.sync(field);
        on.changed();
      });
      field.addEventListener("change", () => {
        if (!field.hasAttribute("aria-invalid")) this.sync();
      });
    }
    scope.checkbox("ball").addEventListener("change", (ev) => {
      state.ball = ev.currentTarget.checked;
      const k = PARAM.k.page;
      if (!state.ball) state.k = Math.min(k.max, Math.max(k.min, Number(state.k.toPrecision(3))));
      if (state.ball && airless(state.air)) Object.assign(state, { rho: 0, altitude: null }); // the Moon: no air
      this.sync();
      on.changed();
    });
    const sources = [...PROJECTILES, ...PLANETS].map((p) => {
      const li = document.createElement("li");
      li.textContent = `${this.text.t(p.ball ? `preset.${p.id}` : `planet.${p.id}`, { g: fmtPlain(p.values.g) })}: ${p.source}`;
      return li;
    });
    scope.$("[data-ball-sources]").replaceChildren(...sources);
  }

  /** The folding panels open as they were last left (a boolean per panel), and remember it. */
  wireFolds() {
    const store = storage();
    for (const fold of this.scope.$$("details[data-fold]")) {
      const key = FOLD_KEY + fold.dataset.fold;
      try {
        const kept = store && store.getItem(key);
        if (kept === "0" || kept === "1") fold.open = kept === "1";
      } catch {
        // refused: the panel keeps its default
      }
      fold.addEventListener("toggle", () => {
        try {
          if (store) store.setItem(key, fold.open ? "1" : "0");
        } catch {
          // full or refused: the state is simply not remembered
        }
      });
    }
  }

  setDisabled(disabled) {
    for (const el of this.scope.$$("input, button")) el.disabled = disabled;
  }

  wire() {
    const { scope, state, on } = this;
    for (const name of PARAM_NAMES) {
      scope.slider(name).addEventListener("input", (ev) => {
        const v = valueFromSlider(name, ev.currentTarget.value);
        if (checkValue(name, v) !== null) return;
        state[name] = v;
        this.messages.field(name, null);
        this.sync();
        on.changed();
      });
      const field = scope.numberField(name);
      field.addEventListener("input", () => {
        const raw = field.value;
        const value = parseNumber(raw, this.text.decimal);
        const problem = checkValue(name, value, raw);
        this.messages.field(name, problem && problemText(problem, this.text));
        if (problem) return; // keep the last valid state drawn
        state[name] = value;
        this.sync(field);
        on.changed();
      });
      field.addEventListener("change", () => {
        // on commit (Enter / blur) show the canonical form of a valid value
        if (!field.hasAttribute("aria-invalid")) field.value = this.text.num(fmtPlain(state[name]));
      });
    }
    this.wireBall();
    for (const name of FLAGS.filter((f) => f !== "ball")) {
      scope.checkbox(name).addEventListener("change", (ev) => {
        state[name] = ev.currentTarget.checked;
        on.changed();
      });
    }
    for (const b of scope.$$("[data-preset], [data-gravity]")) {
      b.addEventListener("click", () => {
        const preset = PRESETS[b.dataset.preset || b.dataset.gravity];
        if (preset) on.apply(presetValues(preset, state.ball));
      });
    }
    scope.$('[data-action="reset"]').addEventListener("click", () => on.reset());
    scope.$('[data-action="export-csv"]').addEventListener("click", () => on.exportCsv());
    scope.$('[data-action="export-csv-below"]').addEventListener("click", () => on.exportCsv(true));
    for (const b of scope.$$('[data-action="export-png"]')) {
      b.addEventListener("click", () => on.exportPng(b.dataset.target));
    }
    scope.$("[data-controls]").addEventListener("submit", (ev) => ev.preventDefault());
    this.wireFolds();
  }
}
