// One widget: its state, its DOM, its wasm Widget, and the modules that compose it
// (controls, probe, kept flights, the flight in motion, presentation, export, readouts,
// messages, the surface). mount() in ../widget.js creates it.
import { Controls } from "./controls.js";
import { Scope, errorText } from "./dom.js";
import { Exporter } from "./export.js";
import { Flight } from "./flight.js";
import { getPath } from "./format.js";
import { KeptFlights } from "./kept.js";
import { widgetMarkup } from "./markup.js";
import { Messages } from "./messages.js";
import { DEFAULTS, FLAGS, PARAM, launchParams } from "./params.js";
import { Presentation, presentScale } from "./present.js";
import { Probe } from "./probe.js";
import { liveSummary, updateDescriptions, updateReadouts, updateTable } from "./readouts.js";
import { Surface } from "./surface.js";
import { english, loadText } from "./text.js";
import { ensureStylesheet, loadWasm } from "./wasm.js";
import { Zoom } from "./zoom.js";

/** The parameters and flags of a state, as get() returns them (and set() takes back). */
export const stateOf = (s) => ({
  ...launchParams(s),
  ...Object.fromEntries(FLAGS.map((n) => [n, Boolean(s[n])])),
});

export class Instance {
  constructor(element, { values, charts, onChange, locale }) {
    this.scope = new Scope(element);
    this.root = element;
    this.text = null;
    this.charts = charts;
    this.onChange = onChange;
    this.state = { ...DEFAULTS, ...values };
    this.lastGood = { ...this.state };
    this.result = null;
    this.widget = null;
    this.controls = null;
    this.paramsDirty = true;
    this.scale = 1; // the charts' type scale: presentScale() while presenting
    this.ready = new Promise((ok) => {
      this.readyResolve = ok;
    });
    this.root.classList.add("pw");
    this.root.dataset.state = "loading";
    // The catalog first (English is built in; another language is one import), then the DOM.
    this.pending = new Map(); // problems reported before the DOM exists, by parameter
    loadText(locale).catch(() => english).then((text) => {
      if (this.destroyed) return;
      this.text = text;
      try {
        this.build();
      } catch (e) {
        this.root.dataset.state = "error";
        this.readyResolve(false);
        setTimeout(() => {
          throw e; // a bug: report it like any uncaught error
        });
      }
    });
  }

  get destroyed() {
    return this.scope.destroyed;
  }

  build() {
    const { scope, text } = this;
    ensureStylesheet();
    this.root.lang = text.code;
    const tpl = document.createElement("template");
    tpl.innerHTML = widgetMarkup((n) => scope.id(n), this.charts, text);
    this.root.replaceChildren(tpl.content);
    this.canvases = Object.fromEntries(this.charts.map((c) => [c, scope.$(`canvas[data-chart="${c}"]`)]));
    this.messages = new Messages(scope, text);
    const widget = () => this.widget;
    this.controls = new Controls(scope, text, this.messages, this.state, {
      apply: (v) => this.applyValues(v),
      changed: () => this.requestRender(),
      reset: () => {
        this.applyValues({ ...DEFAULTS });
        this.messages.alert("calc", null);
      },
      exportCsv: () => this.exporter.csv(),
      exportPng: (chart) => this.exporter.png(chart, this.canvases[chart]),
      tableOpened: () => updateTable(scope, text, this.widget),
    });
    this.surface = new Surface(scope, this.canvases, {
      frame: ({ resized }) => this.frame(resized),
      dark: (dark, changed) => this.setDark(dark, changed),
    });
    this.probe = new Probe(scope, text, widget, () => this.surface.schedule());
    this.exporter = new Exporter(scope, text, widget, () => this.lastGood, (title, why) =>
      this.messages.alert("calc", { title, text: why, dismissible: true }));
    this.kept = new KeptFlights(scope, text, widget);
    this.flight = new Flight(scope, text, widget, () =>
      getPath(this.result, "impact.numeric.t") || getPath(this.result, "vacuum.impact.t") || 0);
    this.controls.sync();
    this.controls.wire();
    this.kept.wire();
    this.presentation = new Presentation(scope, text, () => {
      this.surface.sizeDirty = true; // new sizes, and the charts' type scale
      this.surface.schedule();
    });
    this.presentation.wire();
    this.flight.wire(this.canvases.trajectory);
    this.zoom = new Zoom(scope, widget, () => this.flight.redraw());
    this.zoom.wire(this.canvases.trajectory); // before the probe: a pan stops the probe reading
    this.probe.wire(this.canvases.trajectory);
    for (const p of this.pending.values()) this.showProblem(p);
    this.pending.clear();
    this.start();
  }

  async start() {
    const { text } = this;
    try {
      const wasm = await loadWasm(text);
      if (this.destroyed) return;
      // English under the translation: a chart word it lacks is drawn in English.
      this.widget = new wasm.Widget(this.canvases, { ...english.catalog, ...text.catalog });
    } catch (e) {
      if (this.destroyed) return;
      this.root.dataset.state = "error";
      this.messages.alert("load", { title: text.t("alert.load.title"), text: text.t("alert.load.text", { error: errorText(e, text) }) });
      this.controls.setDisabled(true);
      for (const el of this.scope.$$("[data-desc]")) el.textContent = text.t("chart.unavailable");
      this.readyResolve(false);
      return;
    }
    this.surface.watch();
    this.surface.sizeDirty = false;
    this.surface.resize(); // backing stores and pixel ratio before the first draw
    this.widget.set_pixel_ratio(this.surface.pixelRatio);
    this.paramsDirty = false;
    this.compute();
    if (!this.result) this.root.dataset.state = "error";
    this.readyResolve(Boolean(this.result));
  }

  destroy() {
    if (this.destroyed) return;
    this.scope.destroy();
    this.readyResolve(false); // no effect once ready has settled
    if (this.widget) {
      try {
        this.widget.free();
      } catch {
        // already freed
      }
      this.widget = null;
    }
    this.root.replaceChildren();
    this.root.classList.remove("pw");
    this.root.removeAttribute("lang");
    delete this.root.dataset.state;
  }

  setDark(dark, changed) {
    if (!this.widget) return;
    this.widget.set_dark(dark);
    if (changed) this.redrawAll();
  }

  /** Apply a set of valid values (from a preset, reset, set(), …) and redraw. */
  applyValues(values) {
    if (!this.controls) {
      Object.assign(this.state, values); // not built yet: the first draw uses them
      for (const name of Object.keys(values)) this.pending.delete(name);
      return;
    }
    for (const [name, v] of Object.entries(values)) {
      this.state[name] = v;
      if (PARAM[name]) this.messages.field(name, null);
      else this.messages.alert(`attr-${name}`, null);
    }
    this.controls.sync();
    this.requestRender();
  }

  requestRender() {
    this.paramsDirty = true;
    this.surface.schedule();
  }

  frame(resized) {
    if (!this.widget) return;
    const scale = this.presentation && this.presentation.presenting ? presentScale(this.root.clientWidth) : 1;
    if (resized || scale !== this.scale) this.widget.set_pixel_ratio(this.surface.pixelRatio * scale);
    if (scale !== this.scale) {
      this.scale = scale;
      resized = true;
    }
    if (resized) this.flight.redraw();
    if (this.paramsDirty) {
      this.paramsDirty = false;
      this.compute();
    } else if (resized) {
      this.redrawAll();
    }
    this.probe.applyPointer();
  }

  redrawAll() {
    if (!this.widget) return;
    try {
      this.widget.redraw();
    } catch (e) {
      this.reportCalcError(e);
      return;
    }
    this.probe.refresh();
  }

  /** A problem from outside the controls (an attribute): beside its field, or in the alert area. */
  showProblem(p) {
    if (!this.controls) {
      this.pending.set(p.param, p); // shown once the DOM is built
      return;
    }
    this.messages.problem(p);
  }

  reportCalcError(e) {
    this.messages.calcError(e);
  }

  /** Push the current state to the widget; on failure restore the last good state. */
  compute() {
    const params = stateOf(this.state);
    const active = () => {
      const el = document.activeElement;
      return el && el.type === "text" && this.root.contains(el) ? el : null;
    };
    let r;
    try {
      r = this.widget.set({ ...params, probe: this.probe.target(params.theta0) });
    } catch (e) {
      this.reportCalcError(e);
      Object.assign(this.state, this.lastGood);
      this.controls.sync(active());
      return;
    }
    this.result = r;
    if (r && r.ball) {
      // k (and rho, from an altitude) as the ball gave them
      this.state.k = r.ball.k;
      this.state.rho = r.ball.rho;
      this.controls.sync(active());
    }
    this.lastGood = { ...this.state };
    const { scope, text } = this;
    const vacuum = Boolean(r && r.vacuum);
    this.root.dataset.mode = vacuum ? "vacuum" : this.state.ball ? "ball" : "k";
    this.messages.alert("calc", null);
    updateReadouts(scope, text, r, this.state.k);
    updateDescriptions(scope, text, this.charts, r, r && r.params ? r.params : params, this.state);
    this.controls.syncPresets();
    this.controls.syncBall(r);
    this.zoom.sync();
    this.probe.relaunch(params.theta0);
    this.flight.relaunch();
    updateTable(scope, text, this.widget);
    this.messages.announce(() => this.result && liveSummary(text, this.result));
    this.root.dataset.state = "ready";
    const detail = { params: { ...params }, result: r };
    if (typeof this.onChange === "function") {
      try {
        this.onChange(detail);
      } catch (e) {
        // a caller's bug must not break the widget; report it like any uncaught error
        setTimeout(() => {
          throw e;
        });
      }
    }
    this.root.dispatchEvent(new CustomEvent("projectile-change", { detail }));
  }
}

