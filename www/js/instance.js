// One widget: its state, its DOM, its wasm Widget, and the modules that compose it
// (controls, probe, kept flights, the flight in motion, presentation, export, readouts,
// messages, the surface). mount() in ./mount.js creates it; start.js starts it. The modules the first view
// does not run (the flight, kept flights, presentation, zoom, export, the lab) load on
// first use (when-used.js, demand.js); what follows a trap is after-trap.js's.
import { watchContexts } from "./contexts.js";
import { Controls } from "./controls.js";
import { once } from "./demand.js";
import { Scope, errorText, nextTask } from "./dom.js";
import { fmtAngle } from "./format.js";
import { LazyCharts } from "./lazy.js";
import { widgetMarkup } from "./markup.js";
import { Messages } from "./messages.js";
import { DEFAULTS, FLAGS, PARAM, launchParams } from "./params.js";
import { Probe } from "./probe.js";
import { liveSummary, updateDescriptions, updateReadouts } from "./readouts.js";
import { Surface } from "./surface.js";
import { unlocked } from "./task.js";
import { english, loadText } from "./text.js";
import { startWidget } from "./start.js";
import { ensureStylesheet } from "./wasm.js";
import { wireAudio, wireLab, wireOnDemand, wireResults, wireZoom } from "./when-used.js";

/** The parameters and flags of a state, as get() returns them (and set() takes back). */
export const stateOf = (s) => ({
  ...launchParams(s),
  ...Object.fromEntries(FLAGS.map((n) => [n, Boolean(s[n])])),
});

export class Instance {
  constructor(element, { values, charts, onChange, locale, locked = [], task = null }) {
    this.scope = new Scope(element);
    this.root = element;
    this.text = null;
    this.charts = charts;
    this.onChange = onChange;
    this.locked = locked; // parameters fixed by the teacher (task.js); the task may add its own
    this.task = task;
    this.quiet = Boolean(task); // no live summary of the launch: it may tell a task's answer (challenge.js decides)
    this.state = { ...DEFAULTS, ...values };
    this.lastGood = { ...this.state };
    this.result = null;
    this.widget = null; // the guarded wasm Widget (see guard()), null while there is none
    this.wasm = null; // the module it belongs to
    this.dark = false;
    this.notifying = false; // inside onChange / the projectile-change event (set() is refused there)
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
    // The DOM is built in a task of its own, after the modules' evaluation (the page's start is
    // short tasks: docs/performance.md, "The start in short tasks").
    loadText(locale).catch(() => english).then(async (text) => {
      await nextTask();
      if (this.destroyed) return;
      this.text = text;
      try {
        await this.build();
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

  /** The widget's DOM parsed, then (in a task of its own) put in and wired; then start(). */
  async build() {
    const { scope, text } = this;
    ensureStylesheet();
    this.root.lang = text.code;
    const tpl = document.createElement("template");
    tpl.innerHTML = widgetMarkup((n) => scope.id(n), this.charts, text);
    // Parsed into the template (inert, never painted half made); put in and wired in the next task.
    await nextTask();
    if (this.destroyed) return;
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
      exportCsv: (below) => this.exporter().then((e) => e.csv(below)),
      exportPng: (chart) => this.exporter().then((e) => e.png(chart, this.canvases[chart])),
    });
    this.surface = new Surface(scope, this.canvases, {
      frame: ({ resized }) => this.frame(resized),
      dark: (dark, changed) => this.setDark(dark, changed),
    });
    this.probe = new Probe(scope, text, widget, () => this.surface.schedule());
    this.exporter = once(() => Promise.all([import("./export.js"), text.more()]).then(([{ Exporter }]) => new Exporter(scope, text, widget, () => this.lastGood,
      (title, why) => this.messages.alert("calc", { title, text: why, dismissible: true }))));
    this.controls.locked = this.locked;
    this.controls.sync();
    this.controls.wire();
    wireOnDemand(this);
    wireLab(this);
    wireResults(this);
    wireAudio(this);
    this.lazy = new LazyCharts(scope, this.canvases, widget);
    wireZoom(this, this.canvases.trajectory); // before the probe: a pan stops the probe reading
    this.probe.wire(this.canvases.trajectory);
    if (this.task) import("./challenge.js").then((m) => m.openChallenge(this, this.task)).catch((e) => this.messages.alert("task", { title: text.t("task.not_started"), text: errorText(e, text), dismissible: true }));
    for (const p of this.pending.values()) this.showProblem(p);
    this.pending.clear();
    this.start();
  }

  /** The wasm, then the first drawing (start.js). */
  start() {
    return startWidget(this);
  }

  /**
   * What a drawing left out (widget.defer()): the best angle, into the result (the object
   * the first change was told with, or is told with now) and its readouts, and the stale
   * charts on screen. Then [data-deferred] goes (tests that compare these wait for that),
   * and a change after the first is told.
   */
  settle() {
    if (!this.deferred) return;
    this.deferred = false;
    try {
      const optimum = this.widget ? this.widget.settle() : undefined;
      const r = this.result;
      if (r && optimum && !r.vacuum) {
        r.optimum = optimum;
        updateReadouts(this.scope, this.text, r, this.state.k);
        this.showClock();
        updateDescriptions(this.scope, this.text, this.charts, r, r.params, this.state);
      }
    } catch (e) {
      this.reportCalcError(e);
    }
    delete this.root.dataset.deferred;
    const told = this.told;
    this.told = null;
    if (told) this.tell(told);
  }

  /** Canvas contexts lost and restored (contexts.js): say so, then redraw everything. */
  watchContexts() {
    watchContexts(this.scope, this.canvases, this.text, this.messages, () => {
      this.redrawAll();
      this.flight?.redraw();
    });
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
    this.dark = dark;
    if (!this.widget) return;
    this.widget.set_dark(dark);
    if (changed) this.redrawAll();
  }

  /** Apply a set of valid values (from a preset, reset, set(), …) and redraw. */
  applyValues(values) {
    values = unlocked(values, this.locked, this.state);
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
    if (this.starting) {
      this.missed = Boolean(this.missed || resized); // start() runs it when it is done
      return;
    }
    this.missed = undefined;
    if (!this.widget) return;
    const scale = this.presentation && this.presentation.presenting ? this.presentScale(this.root.clientWidth) : 1;
    if (resized || scale !== this.scale) this.widget.set_pixel_ratio(this.surface.pixelRatio * scale);
    if (scale !== this.scale) {
      this.scale = scale;
      resized = true;
    }
    if (resized) this.flight?.redraw();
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

  reportCalcError(e, state = this.state) {
    if (e && e.reason === "restarting") return; // wasmRestarted() says what happened
    this.messages.calcError(e, state, !this.result);
  }

  /**
   * Push the current state to the widget; on failure restore the last good state. With
   * `hold`, what shows the result (readouts, descriptions, the change told) is returned, to be
   * run later (start()), and undefined when the state was refused.
   */
  compute(hold = false) {
    // A change before the first one is settled: settle it first, so that each is told once, in order.
    if (this.deferred && this.result) this.settle();
    // After the first drawing every change defers too: its frame draws the charts on screen
    // and the readouts; the best angle and the charts that need the x_as(θ0) sweep come in
    // the task after it (settle()), and the change is told then, complete.
    const later = !this.deferred;
    if (later) this.widget.defer();
    const params = stateOf(this.state);
    const active = () => {
      const el = document.activeElement;
      return el && el.type === "text" && this.root.contains(el) ? el : null;
    };
    let r;
    const t0 = performance.now();
    try {
      r = this.widget.set({ ...params, probe: this.probe.target(params.theta0) });
    } catch (e) {
      const refused = { ...this.state }; // a ball's message names the values refused
      // Back to the last valid launch; before the first there is none, and the values stay
      // as they are, so that the next edit builds on them.
      if (later) this.settleWidget(); // the last good launch's charts, drawn in full
      if (this.result) Object.assign(this.state, this.lastGood);
      this.controls.sync(active());
      this.reportCalcError(e, refused); // after sync(), which clears the fields' errors
      return;
    }
    this.messages.timed(performance.now() - t0);
    this.result = r;
    if (r && r.ball) {
      // k (and rho, from an altitude) as the ball gave them
      if (!r.vacuum) this.state.k = r.ball.k; // no air: the k of the air left behind stays
      this.state.rho = r.ball.rho;
      this.controls.sync(active(), true); // an attribute's or a field's error stays
    }
    this.lastGood = { ...this.state };
    const show = () => this.show(r, params, later);
    if (hold) return show;
    show();
    return undefined;
  }

  /** The result `r` of `params` in the readouts, the descriptions and the controls; told now or after settle(). */
  show(r, params, later) {
    const { scope, text } = this;
    const vacuum = Boolean(r && r.vacuum);
    this.root.dataset.mode = vacuum ? "vacuum" : this.state.ball ? "ball" : "k";
    this.messages.alert("calc", null);
    updateReadouts(scope, text, r, this.state.k);
    updateDescriptions(scope, text, this.charts, r, r && r.params ? r.params : params, this.state);
    this.controls.syncPresets();
    this.controls.syncBall(r);
    this.zoom?.sync();
    this.probe.relaunch(params.theta0);
    this.flight?.relaunch();
    this.showClock();
    this.results?.table();
    this.root.dataset.state = "ready";
    const told = { params: { ...params }, result: r };
    if (!later) {
      this.tell(told);
      return;
    }
    this.deferred = true;
    this.root.dataset.deferred = "";
    this.told = told;
    this.scope.later(() => this.settle(), 0);
  }

  /** Announce a change in the live region and tell the caller (onChange, projectile-change). */
  tell(detail) {
    this.messages.announce(() => this.result && !this.quiet && liveSummary(this.text, this.result));
    this.notify(detail);
  }

  /** widget.settle() after a refused change: no best angle to fill in, the stale charts drawn. */
  settleWidget() {
    try {
      this.widget?.settle();
    } catch {
      // a trap: the guard restarts the wasm; a drawing error: the next redraw reports it
    }
  }

  /** The flight's clock, which updateReadouts() leaves blank: its time, or 0 before the flight loads. */
  showClock() {
    if (this.flight) this.flight.showClock();
    else this.scope.$('[data-readout="clock"]')?.replaceChildren(this.text.num(fmtAngle(0)));
  }

  /** Tell the caller of a change: onChange, then the projectile-change event. */
  notify(detail) {
    // set() is refused while the caller hears of this change (see widget.js).
    this.notifying = true;
    try {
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
    } finally {
      this.notifying = false;
    }
  }
}

