// The launch controls: a slider and a number field per parameter (built from the
// schema), preset and gravity buttons, flag checkboxes, reset and export buttons.
// Owns no state: it edits the widget's `state` and reports through callbacks.
import { fmtPlain, fmtVterm } from "./format.js";
import {
  FLAGS, PARAM, PARAM_NAMES, PLANETS, PROJECTILES, checkValue, parseNumber, problemText, sliderValueOf, valueFromSlider,
} from "./params.js";

const PRESETS = Object.fromEntries([...PROJECTILES, ...PLANETS].map((p) => [p.id, p.values]));

export class Controls {
  /**
   * `on`: {apply(values), changed(), reset(), exportCsv(), exportPng(chart), tableOpened()}.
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

  /** Copy the state into the controls. `skipField` is a number field the user is typing in. */
  sync(skipField = null) {
    const { scope, state } = this;
    for (const name of PARAM_NAMES) {
      const field = scope.numberField(name);
      if (field !== skipField) field.value = this.text.num(fmtPlain(state[name]));
      const s = scope.slider(name);
      s.value = String(sliderValueOf(name, state[name]));
      s.setAttribute("aria-valuetext", this.valueText(name, state[name]));
    }
    for (const name of FLAGS) scope.checkbox(name).checked = Boolean(state[name]);
    const vterm = scope.$('[data-readout="vterm"]');
    if (vterm) vterm.textContent = this.text.num(fmtVterm(state.k));
    this.syncPresets();
  }

  /** aria-pressed on the preset buttons whose values are all current. */
  syncPresets() {
    for (const b of this.scope.$$("[data-preset], [data-gravity]")) {
      const values = PRESETS[b.dataset.preset || b.dataset.gravity];
      const on = Boolean(values) && Object.entries(values).every(([k, v]) => this.state[k] === v);
      b.setAttribute("aria-pressed", String(on));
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
    for (const name of FLAGS) {
      scope.checkbox(name).addEventListener("change", (ev) => {
        state[name] = ev.currentTarget.checked;
        on.changed();
      });
    }
    for (const b of scope.$$("[data-preset], [data-gravity]")) {
      b.addEventListener("click", () => {
        const values = PRESETS[b.dataset.preset || b.dataset.gravity];
        if (values) on.apply(values);
      });
    }
    scope.$('[data-action="reset"]').addEventListener("click", () => on.reset());
    scope.$('[data-action="export-csv"]').addEventListener("click", () => on.exportCsv());
    for (const b of scope.$$('[data-action="export-png"]')) {
      b.addEventListener("click", () => on.exportPng(b.dataset.target));
    }
    scope.$("[data-controls]").addEventListener("submit", (ev) => ev.preventDefault());
    const data = scope.$('[data-section="data"]');
    data.addEventListener("toggle", () => {
      if (data.open) on.tableOpened();
    });
  }
}
