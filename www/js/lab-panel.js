// The lab panel: a measured flight in (a file by picker or drop, a paste, a small table
// typed by hand, or the synthetic sample), the fit out (js/lab.js on the lab's own wasm):
// the points on the trajectory chart, the residual chart, the readouts
// (data-readout="fit.params.k", "fit.sigma.k", …) and a CSV of points and fit. Loaded on
// the first press of the lab button (when-used.js), with its words (i18n-lab/<code>.js)
// and the two modules it imports: its markup (lab-markup.js) and its drawings
// (lab-charts.js). Here: the ways in, the fit, its readouts and its errors.
// Nothing from a file becomes HTML: every text is set with textContent.
import { adoptStyle, featureWords } from "./feature.js";
import { followChart } from "./chart-frame.js";
import { fit, parseTable, sampleTable } from "./lab.js";
import { drawPoints, drawResiduals } from "./lab-charts.js";
import { FREE, el, optionsMarkup, resultsMarkup, sig, typedTable } from "./lab-markup.js";

// One import each (not a template): esbuild then shares no glob helper with the page.
const CATALOGS = {
  en: () => import("../i18n-lab/en.js"),
  de: () => import("../i18n-lab/de.js"),
  es: () => import("../i18n-lab/es.js"),
  fr: () => import("../i18n-lab/fr.js"),
  ru: () => import("../i18n-lab/ru.js"),
};

const panels = new WeakMap();

// The lab's few styles (feature.js adoptStyle).
const CSS = `.pw .lab{border:1px solid currentColor;border-radius:6px;padding:.75rem;margin:0 0 1rem}
.pw .lab.dragging{outline:3px dashed currentColor;outline-offset:2px}
.pw .lab textarea{display:block;width:100%;box-sizing:border-box;font:inherit;font-family:monospace;margin:.25rem 0}
.pw .lab label{margin-right:.5rem}
.pw .lab select{margin-right:1rem}
.pw .lab-points input{width:6em;font:inherit}
.pw .lab-free{border:0;padding:0;margin:.5rem 0}
.pw .lab-results canvas{display:block;width:100%}
.pw .lab-residuals{margin:1rem 0}
.pw .lab-table td{font-variant-numeric:tabular-nums}`;

/**
 * Opens (or toggles) the lab panel of widget instance `inst`; `validate` is params.js's
 * validateParams, handed over so that this chunk shares no module with the page's.
 */
export async function openLab(inst, button, validate) {
  let panel = panels.get(inst);
  if (!panel) {
    adoptStyle(CSS);
    panel = new LabPanel(inst, button, await featureWords(CATALOGS, inst.text.code), validate);
    panels.set(inst, panel);
  }
  panel.toggle();
  return panel;
}

class LabPanel {
  constructor(inst, button, t, validate) {
    Object.assign(this, { inst, button, t, validate, text: inst.text, scope: inst.scope });
    this.points = null;
    this.result = null;
    this.pending = null; // {text, name}: the table whose bad rows await the user's answer
    this.build();
  }

  toggle() {
    this.root.hidden = !this.root.hidden;
    this.button.setAttribute("aria-expanded", String(!this.root.hidden));
    if (!this.root.hidden) this.root.querySelector("h3").focus();
  }

  build() {
    const { t, scope } = this;
    const id = (n) => scope.id(`lab-${n}`);
    const root = (this.root = el("section", { class: "lab", "aria-labelledby": id("h"), "data-lab": "" }));
    root.hidden = true;
    root.append(el("h3", { id: id("h"), tabindex: "-1" }, t("lab.title")), el("p", { class: "hint" }, t("lab.intro")));
    // Ways in.
    const ways = el("div", { class: "button-row" });
    const file = el("input", { type: "file", id: id("file"), "data-lab-file": "", accept: ".txt,.csv,.tsv,.dat,text/plain,text/csv,text/tab-separated-values" });
    const sample = el("button", { type: "button", "data-action": "lab-sample" }, t("lab.sample"));
    ways.append(el("label", { for: id("file") }, t("lab.file")), file, sample);
    root.append(ways, el("p", { class: "hint" }, t("lab.drop")));
    const paste = el("textarea", { id: id("paste"), rows: "4", "data-lab-paste": "", spellcheck: "false" });
    const read = el("button", { type: "button", "data-action": "lab-read" }, t("lab.read"));
    root.append(el("label", { for: id("paste") }, t("lab.paste")), paste, read);
    root.append(typedTable(this, id));
    root.append(optionsMarkup(this, id));
    // Messages, the fit and its results.
    this.alert = el("div", { class: "banner banner-error", role: "alert", "data-lab-alert": "" });
    this.alert.hidden = true;
    this.keep = el("button", { type: "button", "data-action": "lab-keep-good" }, t("lab.keep"));
    this.keep.hidden = true;
    this.status = el("p", { class: "hint", "data-lab-status": "" });
    this.live = el("p", { class: "visually-hidden", role: "status", "aria-live": "polite", "aria-atomic": "true", "data-lab-live": "" });
    this.note = el("p", { class: "hint", "data-lab-note": "" });
    this.note.hidden = true;
    const fitButton = el("button", { type: "button", "data-action": "lab-fit" }, t("lab.fit"));
    root.append(this.alert, this.keep, this.status, this.note, this.live, el("div", { class: "button-row" }));
    root.lastChild.append(fitButton);
    root.append(resultsMarkup(this, id));
    // Wiring.
    file.addEventListener("change", () => {
      const f = file.files && file.files[0];
      if (f) this.readFile(f);
    });
    root.addEventListener("dragover", (ev) => {
      ev.preventDefault();
      root.classList.add("dragging");
    });
    root.addEventListener("dragleave", () => root.classList.remove("dragging"));
    root.addEventListener("drop", (ev) => {
      ev.preventDefault();
      root.classList.remove("dragging");
      const f = ev.dataTransfer && ev.dataTransfer.files && ev.dataTransfer.files[0];
      if (f) this.readFile(f);
    });
    sample.addEventListener("click", async () => {
      let table;
      try {
        table = await sampleTable();
      } catch (e) {
        this.fail(e);
        return;
      }
      this.load(table, t("lab.sample.name"), true);
    });
    read.addEventListener("click", () => this.load(paste.value, t("lab.paste.name")));
    this.keep.addEventListener("click", () => this.pending && this.load(this.pending.text, this.pending.name, this.pending.synthetic, true));
    fitButton.addEventListener("click", () => this.runFit());
    const content = scope.$(".content") || this.inst.root;
    content.prepend(root);
    // The points follow the chart: after every recompute, resize, zoom or pan.
    const redraw = () => this.scheduleDraw();
    this.inst.root.addEventListener("projectile-change", redraw);
    followChart(scope, redraw);
  }

  options(keepGood) {
    return { length: this.length.value, time: this.time.value, yDown: this.yDown.checked, decimal: "auto", keepGood: Boolean(keepGood) };
  }

  readFile(f) {
    const reader = new FileReader();
    reader.onload = () => this.load(String(reader.result), f.name);
    reader.onerror = () => this.fail({ reason: "binary", message: String(reader.error) });
    reader.readAsText(f);
  }

  /** A table's text in: parsed, drawn and fitted; on any error, nothing else changes. */
  async load(source, name, synthetic = false, keepGood = false) {
    let table;
    try {
      table = await parseTable(source, this.options(keepGood));
    } catch (e) {
      this.pending = e && e.reason === "bad-rows" ? { text: source, name, synthetic } : null;
      this.fail(e);
      return;
    }
    const result = await this.fitPoints(table.points);
    if (!result) return;
    this.pending = null;
    this.points = table.points;
    this.synthetic = synthetic;
    this.clearAlert();
    const dropped = table.dropped.length ? ` ${this.t("lab.dropped", { n: table.dropped.length, lines: table.dropped.slice(0, 5).map((d) => d.line).join(", ") })}` : "";
    this.status.textContent = this.t("lab.loaded", { n: table.points.length, name, format: this.t(`lab.format.${table.format}`) }) + dropped;
    this.note.hidden = !synthetic;
    this.note.textContent = synthetic ? this.t("lab.sample.note") : "";
    this.show(result);
  }

  freeList() {
    return FREE.filter((p) => this.free[p].checked);
  }

  /** In ball mode, the ball and the density of its air (from the last solve()): the fit gives c_d. */
  ballOf() {
    const s = this.inst.state;
    const rho = this.inst.result && this.inst.result.ball && this.inst.result.ball.rho;
    return s.ball && s.mass > 0 && s.diameter > 0 && rho > 0 ? { mass: s.mass, diameter: s.diameter, rho } : undefined;
  }

  async fitPoints(points) {
    try {
      return await fit({ points, free: this.freeList(), fixed: { g: this.inst.state.g }, ball: this.ballOf() });
    } catch (e) {
      this.fail(e);
      return null;
    }
  }

  async runFit() {
    if (!this.points) {
      this.fail({ reason: "too-few-points", value: 0 });
      return;
    }
    const r = await this.fitPoints(this.points);
    if (r) {
      this.clearAlert();
      this.show(r);
    }
  }

  clearAlert() {
    this.alert.hidden = true;
    this.alert.textContent = "";
    this.keep.hidden = true;
  }

  /** An error in words, naming the line; the last good points and fit stay. */
  fail(e) {
    const { t } = this;
    // An error without a reason is not the lab's: its module did not load.
    if (!e || !e.reason) e = { reason: "unavailable", content: String((e && e.message) || e) };
    const reason = (e && e.reason) || "unknown";
    const why = t(`lab.why.${reason}`, { value: e && e.value, param: e && e.param, content: e && e.content });
    const text = e && Number.isInteger(e.line)
      ? t("lab.error.line", { line: e.line, content: e.content ?? "", why })
      : why === `lab.why.${reason}` ? String((e && e.message) || reason) : why;
    this.alert.replaceChildren(el("strong", {}, t("lab.error.title")), document.createTextNode(` ${text}`));
    this.alert.hidden = false;
    this.keep.hidden = reason !== "bad-rows";
  }

  show(r) {
    this.result = r;
    const { text, t } = this;
    const put = (key, v) => {
      for (const o of this.root.querySelectorAll(`[data-readout="${key}"]`)) o.textContent = text.num(v);
    };
    for (const p of FREE) {
      const free = r.free.includes(p);
      // A fixed h0, t0 or x0 is hidden; a fixed V0, θ0 or k says so.
      this.root.querySelector(`[data-lab-row="fit.params.${p}"]`).hidden = !free && !["v0", "theta0", "k"].includes(p);
      put(`fit.params.${p}`, sig(r.params[p], free ? 5 : 4));
      put(`fit.sigma.${p}`, free ? sig(r.sigma[p], 2) : t("lab.fixed"));
    }
    put("fit.rms", sig(r.rms, 3));
    put("fit.correlationV0K", r.correlationV0K == null ? "–" : sig(r.correlationV0K, 3));
    put("fit.iterations", String(r.iterations));
    this.root.querySelector('[data-lab-row="fit.cd.cd"]').hidden = !r.cd;
    if (r.cd) {
      put("fit.cd.cd", sig(r.cd.cd, 3));
      put("fit.cd.sigma", sig(r.cd.sigma, 2));
    }
    const v = r.vacuum.params;
    this.vacuumLine.textContent = text.num(t("lab.vacuum", { v0: sig(v.v0), theta0: sig(v.theta0), rms: sig(r.vacuum.rms, 3) }));
    const c = r.comparison;
    this.compareLine.textContent = c
      ? text.num(t("lab.compare", { f: sig(c.f, 3), p: sig(c.pValue, 2), aicDrag: sig(c.aicDrag, 4), aicVacuum: sig(c.aicVacuum, 4), preferred: t(`lab.model.${c.preferred}`) }))
      : "";
    this.results.hidden = false;
    const said = text.num(t("lab.done", {
      v0: sig(r.params.v0), sv0: sig(r.sigma.v0 ?? NaN, 2), theta0: sig(r.params.theta0), st0: sig(r.sigma.theta0 ?? NaN, 2),
      k: sig(r.params.k), sk: sig(r.sigma.k ?? NaN, 2),
    }));
    // Said in the lab's own live region once the fitted launch is drawn (the widget's
    // region keeps its summary of the launch).
    const announce = () => {
      this.live.textContent = said;
    };
    this.live.textContent = "";
    if (this.apply(r)) this.inst.root.addEventListener("projectile-change", announce, { once: true });
    else announce();
    drawResiduals(this);
    this.scheduleDraw();
  }

  /** The sliders to the fitted launch, so that the trajectory chart draws it under the points; false if out of range. */
  apply(r) {
    const p = r.params;
    try {
      // In ball mode the ball's c_d carries the fitted drag; else k does.
      const drag = this.inst.state.ball && r.cd ? { cd: r.cd.cd } : { k: p.k };
      const values = this.validate({ v0: p.v0, theta0: p.theta0, h0: Math.max(0, p.h0), ...drag }, this.text);
      this.inst.applyValues(values);
      this.note.hidden = false;
      this.note.textContent = `${this.synthetic ? `${this.t("lab.sample.note")} ` : ""}${this.t("lab.applied")}`;
      return true;
    } catch (e) {
      this.note.hidden = false;
      this.note.textContent = this.t("lab.not_applied", { message: (e && e.message) || "" });
      return false;
    }
  }

  scheduleDraw() {
    if (this.raf) return;
    this.raf = requestAnimationFrame(() => {
      this.raf = 0;
      drawPoints(this);
    });
  }

  downloadCsv() {
    const r = this.result;
    if (!r || !this.points) return;
    const rows = ["t (s),x (m),y (m),x fit (m),y fit (m),x residual (m),y residual (m),x vacuum (m),y vacuum (m)"];
    this.points.forEach((p, i) => {
      const d = r.residuals[i];
      const v = r.vacuum.residuals[i];
      rows.push([p.t, p.x, p.y, p.x - d.x, p.y - d.y, d.x, d.y, p.x - v.x, p.y - v.y].join(","));
    });
    const pr = r.params;
    rows.push("", `# fit: v0 = ${pr.v0} m/s, theta0 = ${pr.theta0} deg, k = ${pr.k} s^2/m^2, h0 = ${pr.h0} m, t0 = ${pr.t0} s, x0 = ${pr.x0} m, rms = ${r.rms} m`);
    const blob = new Blob([`${rows.join("\n")}\n`], { type: "text/csv" });
    const a = el("a", { href: URL.createObjectURL(blob), download: "projectile-lab-fit.csv" });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }
}
