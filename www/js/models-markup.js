// The models panel's table (models-panel.js): a row per model, a column per quantity, each
// cell a value and its error against exact, as readouts named after their solve() paths.
import { el } from "./feature.js";

/** The table's columns: the estimate's key and the exact value's solve() path (each formatted by readoutText, as every readout). */
export const COLUMNS = [
  ["l", "impact.exact.x"],
  ["h", "apex.exact.y"],
  ["t", "impact.exact.t"],
  ["xA", "apex.exact.x"],
  ["xAs", "asymptote.exact"],
  ["bestTheta0", "optimum.exact.theta0"],
];

/**
 * The table of models `list` (models.js modelList) in the words `t`, with its note that the
 * models are from the ground: `{wrap, groundNote}`.
 */
export function tableMarkup(t, list) {
  const wrap = el("div", { class: "table-wrap" });
  const table = el("table", { class: "readouts", "data-models-table": "" });
  table.append(el("caption", {}, t("models.table.caption")));
  const head = el("tr");
  head.append(el("th", { scope: "col" }, t("models.table.model")));
  for (const [q] of COLUMNS) head.append(el("th", { scope: "col", class: "num" }, t(`models.q.${q}`)));
  const thead = el("thead");
  thead.append(head);
  const body = el("tbody");
  const exact = el("tr");
  exact.append(el("th", { scope: "row" }, t("models.table.exact")));
  for (const [, path] of COLUMNS) exact.append(el("td", { class: "num", "data-models-exact": path }, "—"));
  body.append(exact);
  for (const { key } of list) {
    const tr = el("tr", { "data-model": key });
    const th = el("th", { scope: "row" }, t(`model.${key}`));
    th.append(el("span", { class: "sub-label", "data-readout": `models.${key}.claimed` }));
    tr.append(th);
    for (const [q] of COLUMNS) {
      const td = el("td", { class: "num" });
      td.append(el("span", { "data-readout": `models.${key}.${q}` }, "—"), el("span", { class: "sub-label", "data-readout": `models.${key}.${q}.error` }));
      tr.append(td);
    }
    body.append(tr);
  }
  table.append(thead, body);
  const groundNote = el("p", { class: "hint" }, t("models.ground"));
  wrap.append(table, groundNote);
  return { wrap, groundNote };
}
