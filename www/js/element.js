// <projectile-widget>: the declarative twin of mount(). Its attributes come from the
// schema (v0, theta0, k, g, h0, the flags), plus charts and locale; they are observed,
// so changing one redraws. Properties and attributes stay in sync both ways, and the
// element fires the page's "projectile-change" event. Light DOM, so the host page's CSS
// and CSP apply. A bad attribute shows the same inline alert as a bad typed value, and
// throws nothing.
import { SHOW_PROBLEM } from "./mount.js";
import { FLAGS, PARAM, PARAM_NAMES, checkValue, parseCharts, parseFlag, parseNumber } from "./params.js";

export const TAG = "projectile-widget";

const NAMES = [...PARAM_NAMES, ...FLAGS];

/** An attribute's value as data: {value} or {problem}. */
export function readAttribute(name, raw) {
  if (PARAM[name]) {
    const value = parseNumber(raw);
    const problem = checkValue(name, value, raw);
    return problem ? { problem } : { value };
  }
  const value = parseFlag(raw);
  return value === null ? { problem: { param: name, reason: "wrong-type" } } : { value };
}

/** The charts of a `charts` attribute ("trajectory, sweep"), or undefined for all/invalid. */
function chartsOf(raw) {
  return raw === null ? undefined : parseCharts(raw) || undefined;
}

/** Define <projectile-widget> once, over `mount`. */
export function defineElement(mount) {
  if (typeof customElements === "undefined" || customElements.get(TAG)) return;

  class ProjectileWidget extends HTMLElement {
    static get observedAttributes() {
      return [...NAMES, "charts", "locale", "task", "lock"];
    }

    constructor() {
      super();
      this.handle = null;
      this.reflecting = false;
    }

    connectedCallback() {
      if (!this.handle) this.start();
    }

    disconnectedCallback() {
      this.stop();
    }

    start() {
      const values = {};
      const problems = [];
      for (const name of NAMES) {
        const raw = this.getAttribute(name);
        if (raw === null) continue;
        const r = readAttribute(name, raw);
        if (r.problem) problems.push(r.problem);
        else values[name] = r.value;
      }
      const handle = mount(this, {
        ...values,
        charts: chartsOf(this.getAttribute("charts")),
        locale: this.getAttribute("locale") || undefined,
        task: this.getAttribute("task") || undefined,
        lock: this.getAttribute("lock") || undefined,
        onChange: ({ params }) => this.reflect(params),
      });
      this.handle = handle;
      // Shown beside their fields once the widget is built (it queues them until then).
      for (const p of problems) handle[SHOW_PROBLEM](p);
    }

    stop() {
      if (this.handle) this.handle.destroy();
      this.handle = null;
    }

    attributeChangedCallback(name, old, raw) {
      if (!this.handle || this.reflecting || old === raw) return;
      if (name === "charts" || name === "locale" || name === "task" || name === "lock") {
        const state = this.handle.get();
        this.stop();
        for (const n of NAMES) this.reflectOne(n, state[n]);
        this.start();
        return;
      }
      if (raw === null) return; // a removed attribute keeps the current value
      const r = readAttribute(name, raw);
      if (r.problem) this.handle[SHOW_PROBLEM](r.problem);
      else if (this.handle.locked.includes(name)) this.reflectOne(name, this.handle.get()[name]); // fixed: the attribute follows the value
      else this.handle.set({ [name]: r.value });
    }

    /** Attributes follow the state (a slider moved, a preset pressed). */
    reflect(params) {
      for (const n of NAMES) this.reflectOne(n, params[n]);
    }

    reflectOne(name, value) {
      if (value === undefined) return; // k in ball mode: the ball gives it, the attribute stays
      const text = FLAGS.includes(name) ? (value ? "1" : "0") : String(value);
      if (this.getAttribute(name) === text) return;
      this.reflecting = true;
      try {
        this.setAttribute(name, text);
      } finally {
        this.reflecting = false;
      }
    }
  }

  // Properties: el.v0 reads the current value; el.v0 = 60 sets the attribute (and so redraws).
  for (const name of NAMES) {
    Object.defineProperty(ProjectileWidget.prototype, name, {
      get() {
        if (this.handle) return this.handle.get()[name];
        const raw = this.getAttribute(name);
        const r = raw === null ? { problem: true } : readAttribute(name, raw);
        return r.problem ? undefined : r.value;
      },
      set(value) {
        this.setAttribute(name, FLAGS.includes(name) ? (value ? "1" : "0") : String(value));
      },
    });
  }
  customElements.define(TAG, ProjectileWidget);
}
