// The lab panel's markup (js/lab-panel.js): the table typed by hand, the options (units,
// the y axis, the parameters the fit frees) and the results (readouts, the residual
// chart's figure, the CSV button). Each takes the panel, whose t() words it, and sets the
// panel's fields for the elements it reads later. Every text is set with textContent.
import { el } from "./feature.js";

export { el };

/** The parameters a fit may free, in the order the panel lists them. */
export const FREE = ["v0", "theta0", "k", "h0", "t0", "x0"];
const UNITS = { v0: "m/s", theta0: "°", k: "s²/m²", h0: "m", t0: "s", x0: "m" };

/** A number with `digits` significant digits, in the reader's decimal format. */
export const sig = (x, digits = 4) => (Number.isFinite(x) ? Number(x.toPrecision(digits)).toString() : "–");

/** The small table typed by hand, five rows to begin with. */
export function typedTable(panel, id) {
  const { t } = panel;
  const box = el("details", { class: "lab-typed" });
  box.append(el("summary", {}, t("lab.type")));
  const table = el("table", { class: "lab-points" });
  const head = el("tr");
  for (const c of ["t (s)", "x (m)", "y (m)"]) head.append(el("th", { scope: "col" }, c));
  table.append(el("thead"), el("tbody"));
  table.tHead.append(head);
  const addRow = () => {
    const n = table.tBodies[0].rows.length + 1;
    const tr = el("tr");
    for (const c of ["t", "x", "y"]) {
      const td = el("td");
      td.append(el("input", { type: "text", inputmode: "decimal", "aria-label": `${t("lab.type.row", { n })}: ${c}`, "data-lab-cell": c }));
      tr.append(td);
    }
    table.tBodies[0].append(tr);
  };
  for (let i = 0; i < 5; i++) addRow();
  const add = el("button", { type: "button", "data-action": "lab-add-row" }, t("lab.add"));
  add.addEventListener("click", addRow);
  const use = el("button", { type: "button", "data-action": "lab-use-typed" }, t("lab.use"));
  use.addEventListener("click", () => {
    const lines = ["t\tx\ty"];
    for (const tr of table.tBodies[0].rows) {
      const cells = [...tr.querySelectorAll("input")].map((i) => i.value.trim());
      if (cells.some((c) => c !== "")) lines.push(cells.join("\t"));
    }
    panel.load(lines.join("\n"), t("lab.type.name"));
  });
  const row = el("div", { class: "button-row" });
  row.append(add, use);
  box.append(table, row);
  return box;
}

/** The table's units, its y axis and the parameters the fit frees (panel.length, .time, .yDown, .free). */
export function optionsMarkup(panel, id) {
  const { t } = panel;
  const set = el("fieldset", { class: "lab-options" });
  set.append(el("legend", {}, t("lab.options")));
  const select = (name, label, values) => {
    const s = el("select", { id: id(name), "data-lab-option": name });
    for (const v of values) s.append(el("option", { value: v }, v));
    set.append(el("label", { for: id(name) }, label), s);
    return s;
  };
  panel.length = select("length", t("lab.length"), ["m", "cm", "mm", "ft"]);
  panel.time = select("time", t("lab.time"), ["s", "ms"]);
  const check = (name, label, checked) => {
    const l = el("label", { class: "check" });
    const c = el("input", { type: "checkbox", "data-lab-option": name });
    c.checked = checked;
    l.append(c, el("span", {}, label));
    set.append(l);
    return c;
  };
  panel.yDown = check("yDown", t("lab.ydown"), false);
  const free = el("fieldset", { class: "lab-free" });
  free.append(el("legend", {}, t("lab.free")));
  panel.free = {};
  for (const p of FREE) {
    const l = el("label", { class: "check" });
    const c = el("input", { type: "checkbox", "data-lab-free": p });
    c.checked = p === "v0" || p === "theta0" || p === "k";
    l.append(c, el("span", {}, paramName(panel, p)));
    free.append(l);
    panel.free[p] = c;
  }
  set.append(free);
  return set;
}

/** A parameter's name: the page's label, or the lab's own for t0 and x0. */
function paramName(panel, p) {
  return p === "t0" || p === "x0" ? panel.t(`lab.param.${p}`) : panel.text.t(`param.${p}.label`);
}

/** The fit's readouts, the residual chart and the CSV button (panel.results, .canvas, .resDesc, …). */
export function resultsMarkup(panel, id) {
  const { t } = panel;
  const box = el("div", { class: "lab-results", "data-lab-results": "" });
  box.hidden = true;
  box.append(el("h4", {}, t("lab.results")));
  const table = el("table", { class: "lab-table" });
  const body = el("tbody");
  const row = (label, key, unit, sigmaKey) => {
    const tr = el("tr", { "data-lab-row": key });
    tr.append(el("th", { scope: "row" }, label));
    const td = el("td");
    td.append(el("output", { "data-readout": key }, "–"));
    if (sigmaKey) td.append(" ± ", el("output", { "data-readout": sigmaKey }, "–"));
    td.append(unit ? ` ${unit}` : "");
    tr.append(td);
    body.append(tr);
  };
  for (const p of FREE) row(paramName(panel, p), `fit.params.${p}`, UNITS[p], `fit.sigma.${p}`);
  row(t("lab.rms"), "fit.rms", "m");
  row(t("lab.corr"), "fit.correlationV0K", "");
  row(t("lab.iterations"), "fit.iterations", "");
  row(t("lab.cd"), "fit.cd.cd", "", "fit.cd.sigma");
  table.append(body);
  panel.vacuumLine = el("p", { "data-lab-vacuum": "" });
  panel.compareLine = el("p", { "data-lab-compare": "" });
  const fig = el("figure", { class: "lab-residuals" });
  fig.append(el("figcaption", { id: id("res-h") }, t("lab.residuals")));
  panel.canvas = el("canvas", { "data-lab-chart": "residuals", role: "img", "aria-labelledby": id("res-h"), "aria-describedby": id("res-d") });
  panel.resDesc = el("p", { id: id("res-d"), class: "chart-desc" });
  fig.append(el("p", { class: "hint" }, t("lab.residuals.legend")), panel.canvas, panel.resDesc);
  const csv = el("button", { type: "button", "data-action": "lab-csv" }, t("lab.csv"));
  csv.addEventListener("click", () => panel.downloadCsv());
  box.append(table, panel.vacuumLine, panel.compareLine, fig, csv);
  panel.results = box;
  return box;
}
