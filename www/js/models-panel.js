// The models panel (issue 24): the literature's closed forms beside the paper's, loaded on
// the first press of data-action="models" (when-used.js) with its words
// (i18n-models/<code>.js) and the on-demand wasm module (js/models.js). Here: the overlay
// of a model's y(x) on the trajectory chart (one radio group), a row per model with each
// value and its error against exact (data-readout="models.<key>.<quantity>", the solve()
// path, and "….error"), and the error map (js/models-map.js). Every text is textContent.
import { adoptStyle, el, featureWords } from "./feature.js";
import { followChart, frameMap, overlayOf } from "./chart-frame.js";
import { fmtPercent, fmtSigDigits, getPath, isNum, readoutText } from "./format.js";
import { BANDS, BROKEN, CLAIM, ErrorMap, drawMap, nextTask, sizeMap } from "./models-map.js";
import { COLUMNS, tableMarkup } from "./models-markup.js";
import { estimates, modelList, modelPath } from "./models.js";

// One import each (not a template): esbuild then shares no glob helper with the page.
const CATALOGS = {
  en: () => import("../i18n-models/en.js"),
  de: () => import("../i18n-models/de.js"),
  es: () => import("../i18n-models/es.js"),
  fr: () => import("../i18n-models/fr.js"),
  ru: () => import("../i18n-models/ru.js"),
};

/** Each path's own dash on the trajectory chart; its colour is its key's (CSS below: light and dark). */
const PATH_DASHES = [[9, 4], [3, 3], [12, 3, 2, 3]];
const PATH_POINTS = 240;

const CSS = `.pw .models{border:1px solid currentColor;border-radius:6px;padding:.75rem;margin:0 0 1rem}
.pw .models fieldset{border:0;padding:0;margin:.5rem 0}
.pw .models fieldset label{margin-right:1rem;white-space:nowrap}
.pw .models td .sub-label,.pw .models th .sub-label{display:block}
.pw .models th[scope=row]{min-width:9em}
.pw .models td.invalid,.pw .models .invalid{white-space:normal}
.pw .models-map figure{margin:.5rem 0 0;contain:layout paint}
.pw .models-map canvas{display:block;width:100%;background:var(--pw-surface,#fff);color:var(--pw-text,#000)}
.pw .models-map label{margin-right:.5rem}
.pw .models-map select{margin-right:1rem}
.pw .models-legend{display:flex;flex-wrap:wrap;gap:.25rem 1rem;list-style:none;padding:0;margin:.5rem 0}
.pw .models-legend span{display:inline-block;width:1.1em;height:.9em;vertical-align:-.1em;margin-right:.3em;border:1px solid var(--pw-border,#767676)}
${BANDS.map(([, c], i) => `.pw .models-legend .b${i}{background:${c}}`).join("\n")}
.pw .models-legend .broken{background:${BROKEN}}
.pw .models-legend .contour{border:0;border-top:2px solid currentColor;height:0;vertical-align:.25em}
.pw .models-legend .claim{border:0;border-top:2.5px dashed ${CLAIM};height:0;vertical-align:.25em}
.pw .models-legend .launch{border:2px solid currentColor;border-radius:50%;width:.8em;height:.8em}
.pw .models-key{margin:.25rem 0 0}
.pw .models-key span{display:inline-block;width:2.2em;border-top:3px dashed;vertical-align:middle;margin-right:.4em}
.pw .models-key .p0{border-top-color:#a8327a}
.pw .models-key .p1{border-top-color:#5a3fa0;border-top-style:dotted}
.pw .models-key .p2{border-top-color:#0f6b5f;border-top-style:dashed}
@media (prefers-color-scheme: dark){.pw .models-key .p0{border-top-color:#f28ac8}.pw .models-key .p1{border-top-color:#b9a3f0}.pw .models-key .p2{border-top-color:#5fd3c0}}`;

const panels = new WeakMap();

/** Opens (or toggles) the models panel of widget instance `inst`. */
export async function openModels(inst, button) {
  let panel = panels.get(inst);
  if (!panel) {
    adoptStyle(CSS);
    const [t, list] = await Promise.all([featureWords(CATALOGS, inst.text.code), modelList()]);
    panel = new ModelsPanel(inst, button, t, list);
    panels.set(inst, panel);
  }
  panel.toggle();
  return panel;
}

class ModelsPanel {
  constructor(inst, button, t, list) {
    Object.assign(this, { inst, button, t, list, text: inst.text, scope: inst.scope });
    this.paths = list.filter((m) => m.path).map((m) => m.key);
    this.overlay = "";
    this.map = new ErrorMap();
    this.build();
  }

  toggle() {
    this.root.hidden = !this.root.hidden;
    this.button.setAttribute("aria-expanded", String(!this.root.hidden));
    if (!this.root.hidden) {
      this.root.querySelector("h3").focus();
      this.refresh();
    } else this.drawOverlay();
  }

  build() {
    const { t, scope } = this;
    const id = (n) => scope.id(`models-${n}`);
    const root = (this.root = el("section", { class: "models", "aria-labelledby": id("h"), "data-models": "" }));
    root.hidden = true;
    root.append(el("h3", { id: id("h"), tabindex: "-1" }, t("models.title")), el("p", { class: "hint" }, t("models.intro")));
    this.noair = el("p", { class: "hint", "data-models-noair": "" }, t("models.noair"));
    this.noair.hidden = true;
    root.append(this.noair);
    // The overlay: one radio group, "none" first.
    const group = el("fieldset", { "data-models-overlay": "" });
    group.append(el("legend", {}, t("models.overlay")));
    for (const key of ["", ...this.paths]) {
      const input = el("input", { type: "radio", name: id("overlay"), value: key, id: id(`overlay-${key || "none"}`) });
      input.checked = key === this.overlay;
      input.addEventListener("change", () => {
        if (!input.checked) return;
        this.overlay = key;
        this.drawOverlay();
      });
      const label = el("label", { for: id(`overlay-${key || "none"}`) });
      label.append(input, document.createTextNode(` ${key ? t("models.overlay.path", { model: t(`model.${key}`) }) : t("models.overlay.none")}`));
      group.append(label);
    }
    this.heightNote = el("p", { class: "hint" }, t("models.overlay.height"));
    this.heightNote.hidden = true;
    group.append(this.heightNote);
    root.append(group);
    const { wrap, groundNote } = tableMarkup(this.t, this.list);
    this.groundNote = groundNote;
    root.append(wrap);
    root.append(this.mapMarkup(id));
    this.live = el("p", { class: "visually-hidden", role: "status", "aria-live": "polite", "aria-atomic": "true", "data-models-live": "" });
    root.append(this.live);
    (scope.$(".content") || this.inst.root).prepend(root);
    // The overlay and the rows follow the launch, the map's mark too; the overlay follows the chart.
    const redraw = () => this.scheduleDraw();
    this.inst.root.addEventListener("projectile-change", () => this.refresh());
    followChart(scope, redraw, () => this.drawMapNow());
  }

  mapMarkup(id) {
    const { t } = this;
    // In a disclosure: its 5,760 launches are solved when it is first opened.
    const details = el("details", { class: "models-map", "data-models-map": "" });
    const summary = el("summary", { id: id("map-h") }, t("models.map.title"));
    const fig = el("figure", { "aria-labelledby": id("map-h") });
    details.append(summary, fig);
    details.addEventListener("toggle", () => {
      if (details.open) {
        sizeMap(this.canvas); // its backing store now, not in the frame that first draws it
        this.startMap();
        this.drawMapNow();
      }
    });
    this.details = details;
    const row = el("div", { class: "button-row" });
    this.quantity = el("select", { id: id("map-q"), "data-models-quantity": "" });
    for (const q of ["l", "h", "t", "xAs"]) this.quantity.append(el("option", { value: q }, t(`models.map.qname.${q}`)));
    this.quantity.value = "xAs";
    this.model = el("select", { id: id("map-m"), "data-models-model": "" });
    row.append(el("label", { for: id("map-q") }, t("models.map.quantity")), this.quantity, el("label", { for: id("map-m") }, t("models.map.model")), this.model);
    this.fillModels();
    this.quantity.addEventListener("change", () => {
      this.fillModels();
      this.drawMapNow();
    });
    this.model.addEventListener("change", () => this.drawMapNow());
    this.progress = el("progress", { max: "100", value: "0", "aria-labelledby": id("map-status") });
    this.status = el("p", { class: "hint", id: id("map-status"), "data-models-map-status": "" });
    this.canvas = el("canvas", { role: "img", "aria-labelledby": id("map-h"), "aria-describedby": id("map-desc"), "data-models-map-canvas": "" });
    this.desc = el("p", { id: id("map-desc"), class: "hint", "data-models-map-desc": "" });
    const legend = el("ul", { class: "models-legend" });
    const key = (cls, words) => {
      const li = el("li");
      li.append(el("span", { class: cls }), document.createTextNode(this.text.num(words)));
      legend.append(li);
    };
    BANDS.forEach((_, i) => key(`b${i}`, t(`models.map.band.${i}`)));
    key("broken", t("models.map.broken"));
    key("contour", t("models.map.contours"));
    key("claim", t("models.map.claim"));
    key("launch", t("models.map.launch"));
    fig.append(row, this.progress, this.status, this.canvas, legend, this.desc);
    return details;
  }

  /** The model select: the models that give the chosen quantity (on the map once it is computed). */
  fillModels() {
    const q = this.quantity.value;
    const keep = this.model.value;
    const ax = this.map.axes;
    const ready = ax && this.map.done === this.map.cells;
    const gives = this.list.filter(({ key }) => (ready
      ? this.map.gives(ax.models.indexOf(key), ax.quantities.indexOf(q))
      : (this.groundGives?.[key] ?? []).includes(q)));
    this.model.replaceChildren(...gives.map(({ key }) => el("option", { value: key }, this.t(`model.${key}`))));
    if (gives.some(({ key }) => key === keep)) this.model.value = keep;
  }

  /** The rows for the current launch, the overlay and the map's mark (these two while open). */
  async refresh() {
    // Closed, the rows still follow the launch (their readouts are solve() paths that scripts
    // read); what draws waits for the panel to be open (drawOverlay, drawMapNow).
    const r = this.inst.result;
    const vacuum = !r || Boolean(r.vacuum);
    this.noair.hidden = !vacuum;
    for (const e of this.root.querySelectorAll("[data-models-table], [data-models-overlay], [data-models-map]")) e.hidden = vacuum;
    if (vacuum) {
      this.estimates = null;
      this.drawOverlay();
      return;
    }
    const params = r.params;
    let est;
    try {
      est = await estimates(params);
    } catch (e) {
      this.status.textContent = String((e && e.message) || e);
      return;
    }
    if (this.inst.result !== r) return; // a newer launch is on its way
    this.estimates = est;
    this.params = params;
    if (!this.groundGives) {
      // Which models give L and T (from the ground): the first launch's, at h0 = 0.
      const ground = params.h0 > 0 ? await estimates({ ...params, h0: 0 }) : est;
      this.groundGives = Object.fromEntries(Object.entries(ground).map(([k, v]) => [k, [...Object.keys(v), ...v.breaks]]));
      this.fillModels();
    }
    this.fillRows(r, est);
    this.heightNote.hidden = !(params.h0 > 0);
    this.groundNote.hidden = !(params.h0 > 0);
    this.scheduleDraw();
    this.drawMapNow();
  }

  fillRows(r, est) {
    const { t, text } = this;
    for (const [, path] of COLUMNS) {
      this.root.querySelector(`[data-models-exact="${path}"]`).textContent = text.num(readoutText(path, r));
    }
    for (const { key } of this.list) {
      const e = est[key] || { claimed: true, breaks: [] };
      const claimed = this.root.querySelector(`[data-readout="models.${key}.claimed"]`);
      claimed.textContent = t(e.claimed ? "models.claimed" : "models.unclaimed", { claim: t(`model.${key}.claim`) });
      claimed.classList.toggle("invalid", !e.claimed);
      for (const [q, path] of COLUMNS) {
        const v = e[q];
        const exact = getPath(r, path);
        const value = this.root.querySelector(`[data-readout="models.${key}.${q}"]`);
        const err = this.root.querySelector(`[data-readout="models.${key}.${q}.error"]`);
        value.textContent = text.num(readoutText(`models.${key}.${q}`, { models: est })); // as every solve() readout
        const broken = (e.breaks || []).includes(q);
        err.parentElement.classList.toggle("num", !broken); // words wrap, numbers do not
        err.parentElement.classList.toggle("invalid", broken);
        const rel = isNum(v) && isNum(exact) && exact !== 0 ? (100 * (v - exact)) / Math.abs(exact) : NaN;
        err.textContent = broken ? t("models.breaks") : isNum(rel) ? t("models.error", { e: text.num(fmtPercent(rel)) }) : "";
      }
    }
  }

  scheduleDraw() {
    if (this.raf) return;
    this.raf = requestAnimationFrame(() => {
      this.raf = 0;
      this.drawOverlay();
    });
  }

  /** The chosen model's y(x) on the trajectory chart's overlay, with its key; nothing while the panel is closed. */
  async drawOverlay() {
    const main = this.scope.$('canvas[data-chart="trajectory"]');
    if (!main || this.scope.destroyed) return;
    const key = this.overlay;
    const show = key && !this.root.hidden && this.params && this.estimates;
    const seq = (this.seq = (this.seq || 0) + 1);
    let pts = [];
    if (show) {
      try {
        pts = await modelPath(this.params, key, PATH_POINTS);
      } catch {
        pts = [];
      }
    }
    if (seq !== this.seq) return; // a later drawing is on its way
    const o = overlayOf(main, "models");
    o.dataset.model = show ? key : "";
    // Its key, the chart's legend line for it, below the chart: its stroke and its name.
    const n = this.paths.indexOf(key) % PATH_DASHES.length;
    let legend = this.scope.$("[data-models-key]");
    if (!legend) {
      legend = el("p", { class: "models-key hint", "data-models-key": "" });
      main.parentElement.after(legend);
    }
    legend.hidden = !show;
    if (show) legend.replaceChildren(el("span", { class: `p${n}` }), document.createTextNode(this.t("models.key", { model: this.t(`model.${key}`) })));
    const map = show && pts.length >= 4 && frameMap(this.inst.widget);
    if (!map) return;
    const ctx = o.getContext("2d");
    const s = window.devicePixelRatio || 1;
    const colour = getComputedStyle(legend.firstChild).borderTopColor;
    const [l, t, r, b] = map.plot;
    ctx.save();
    ctx.beginPath();
    ctx.rect(l, t, r - l, b - t);
    ctx.clip();
    ctx.strokeStyle = colour;
    ctx.lineWidth = 3 * s;
    ctx.setLineDash(PATH_DASHES[n].map((v) => v * s));
    ctx.beginPath();
    for (let i = 0; i < pts.length; i += 2) {
      const x = map.px(pts[i]);
      const y = map.py(pts[i + 1]);
      if (i === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
    ctx.stroke();
    ctx.restore();
  }

  /** Starts the map's computation once (in slices: js/models-map.js), then draws it. */
  startMap() {
    if (this.map.running) return;
    const started = performance.now();
    this.status.textContent = this.t("models.map.computing", { p: "0" });
    let shown = 0;
    this.map.compute((done, total) => {
      // A few times a second: each change costs a frame its layout and paint.
      const now = performance.now();
      if (now - shown < 250) return;
      shown = now;
      const p = Math.floor((100 * done) / total);
      this.progress.value = p;
      this.status.textContent = this.t("models.map.computing", { p: String(p) });
    }).then(async () => {
      this.progress.hidden = true;
      const said = this.text.num(this.t("models.map.done", { n: String(this.map.cells), s: ((performance.now() - started) / 1000).toFixed(1) }));
      this.status.textContent = said;
      await nextTask();
      this.fillModels();
      await nextTask();
      await this.drawMapNow();
      this.root.dataset.mapReady = "";
      this.live.textContent = said;
    }, (e) => {
      this.status.textContent = String((e && e.message) || e);
    });
  }

  /** The map drawn now, its text alternative in the next task (each well inside a frame). */
  async drawMapNow() {
    const map = this.map;
    if (this.root.hidden || !this.details.open || !map.axes || map.done < map.cells) return;
    const m = map.axes.models.indexOf(this.model.value);
    const q = map.axes.quantities.indexOf(this.quantity.value);
    if (m < 0 || q < 0) return;
    const p = this.params;
    const launch = p && p.k > 0 ? { ratio: p.v0 * Math.sqrt(p.k), theta0: p.theta0 } : null;
    const { t, text } = this;
    const drawn = `${this.model.value} ${this.quantity.value}`;
    this.drawn = drawn;
    if (!(await drawMap(this.canvas, map, m, q, launch, { x: t("models.map.x"), y: t("models.map.y"), num: (s) => text.num(s) }))) return;
    if (this.drawn !== drawn) return; // another map was chosen meanwhile
    this.canvas.dataset.model = this.model.value;
    this.canvas.dataset.quantity = this.quantity.value;
    await nextTask();
    if (this.drawn !== drawn) return;
    const s = map.summary(m, q);
    const { ratios, angles } = map.axes;
    const n = ratios.length;
    const pc = (x) => (100 * x).toFixed(1);
    const here = launch ? map.cellAt(launch.ratio, launch.theta0) : -1;
    const code = here >= 0 ? map.code(here, m, q) : -1;
    this.desc.textContent = text.num(t("models.map.desc", {
      q: t(`models.map.qname.${this.quantity.value}`), model: t(`model.${this.model.value}`),
      rmin: fmtSigDigits(ratios[0], 2), rmax: fmtSigDigits(ratios[n - 1], 3), amin: String(angles[0]), amax: String(angles[angles.length - 1]),
      p01: pc(s.within[0]), p1: pc(s.within[1]), p5: pc(s.within[2]), pb: pc(s.broken),
      worst: (100 * s.worst.e).toFixed(3), wr: fmtSigDigits(ratios[s.worst.c % n], 3), wa: String(angles[Math.floor(s.worst.c / n)]),
      lr: launch ? fmtSigDigits(launch.ratio, 3) : "—", la: launch ? String(launch.theta0) : "—",
      here: code >= 0 ? t("models.map.here", { e: (100 * code).toFixed(3) }) : code === -2 ? t("models.map.here.broken") : t("models.map.here.none"),
    }));
    this.desc.dataset.map = drawn;
  }
}
