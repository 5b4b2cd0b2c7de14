// The results panel: x_as by every method, the apex and impact by every model, the
// data table and the "working" coefficients. Same rules as markup.js. Loaded on first use,
// when the panel first nears the screen (when-used.js wireResults), with its words
// (i18n-more/); it imports no module that holds state, so it brings no second copy.
import { fmtAngle, fmtMeasure, getPath } from "./format.js";

/** Rows of the data table. */
export const TABLE_ROWS = 25;
/** The data table's columns: key of Widget.points() and its format ("measure" or "angle"). */
export const TABLE_COLUMNS = Object.freeze([
  ["t", "measure"], ["x", "measure"], ["y", "measure"], ["v", "measure"], ["theta", "angle"],
  ["analytic_x", "measure"], ["analytic_y", "measure"], ["analytic_t", "measure"],
]);

const ASYMPTOTES = ["analytic", "numeric", "exact", "formula12", "formula13"];
/** Apex and impact rows: [catalog key, solve() path, sub-label key]. */
const EVENTS = [
  ["results.xa", "apex.{m}.x", "results.xa.sub"],
  ["results.ta", "apex.{m}.t", "results.ta.sub"],
  ["results.L", "impact.{m}.x", "results.L.sub"],
  ["results.T", "impact.{m}.t", "results.T.sub"],
  ["results.thetad", "impact.{m}.theta", "results.thetad.sub"],
];
const MODELS = ["analytic", "numeric", "exact"];
/**
 * The working panel: coefficient, its symbol or definition, and the paper's formula it
 * comes from. The symbols are math, the same in every language, so they live here and not
 * in the catalogs (rendered with the catalogs' notation, text.js mathHtml, as text.math).
 */
const WORKING = [
  ["alpha1", "*α*_{1}", "(5)"],
  ["alpha2", "*α*_{2}", "(5)"],
  ["theta1", "*θ*_{1} = −*θ*_{0}/2 − 45°", "(§4)"],
  ["beta0", "*β*_{0}", "(9)"],
  ["beta1", "*β*_{1}", "(9)"],
  ["beta2", "*β*_{2}", "(9)"],
  ["b1", "*b*_{1}", "(6)"],
  ["b2", "*b*_{2} = *α*_{2}/*α*_{1}", "(6)"],
  ["b3", "*b*_{3} = √(−1 − 4*b*_{1}*b*_{2})", "(6)"],
  ["b4", "*b*_{4} = √(−1 + 4*b*_{1}*b*_{2})", "(6)"],
  ["d0", "*d*_{0}", "(§4)"],
  ["d1", "*d*_{1} = *β*_{2}/*β*_{1}", "(§4)"],
  ["d2", "*d*_{2} = √(4*d*_{0}*d*_{1} − 1)", "(§4)"],
  ["A1", "*A*_{1} = 2/(*gkα*_{1}*b*_{3})", "(6)"],
  ["A2", "*A*_{2} = 2/(*gkα*_{1}*b*_{4})", "(6)"],
  ["A3", "*A*_{3} = 2/(*gkβ*_{1}*d*_{2})", "(§4)"],
  ["B1", "*B*_{1} = 1/(*kgα*_{2}*b*_{3})", "(7)"],
  ["B2", "*B*_{2} = 1/(2*kgα*_{2})", "(7)"],
  ["B3", "*B*_{3} = 1/(*kgα*_{2}*b*_{4})", "(7)"],
];

const cells = (path) => MODELS.map((m) => `<td class="num" data-readout="${path.replace("{m}", m)}">—</td>`).join("");

/** Plain-language lines under the method names, and the glossary with more. */
const METHOD_LINES = { numeric: "terms.rk4.short", exact: "terms.exact.short" };
const TERMS = ["rk4", "exact", "f", "theta1", "xas"];

function glossary(text) {
  return `
          <details class="terms">
            <summary>${text.html("terms.summary")}</summary>
            <dl>${TERMS.map((k) => `<dt>${text.html(`terms.${k}.term`)}</dt><dd>${text.html(`terms.${k}`)}</dd>`).join("")}</dl>
          </details>`;
}

function asymptoteTable(text) {
  const line = (m) => (METHOD_LINES[m] ? ` <span class="sub-label">${text.html(METHOD_LINES[m])}</span>` : "");
  const rows = ASYMPTOTES.map((m) => `
                <tr><th scope="row">${text.html(`results.asymptote.${m}`)}${line(m)}</th><td class="num" data-readout="asymptote.${m}">—</td><td class="num" data-readout="asymptote.${m}.error">—</td></tr>`).join("");
  return `
          <div class="table-wrap">
            <table class="readouts">
              <caption>${text.html("results.asymptote.caption")}</caption>
              <thead>
                <tr><th scope="col">${text.html("results.method")}</th><th scope="col" class="num">${text.html("results.xas")}</th><th scope="col" class="num">${text.html("results.error")}</th></tr>
              </thead>
              <tbody>${rows}
              </tbody>
            </table>
            <p class="hint">${text.html("terms.xas.short")}</p>${glossary(text)}
          </div>`;
}

/** The (13) column: its closed forms give H, x_a, L, T and θd, not t_a (and from the ground only). */
const simple = (path) => {
  const key = path.replace(".{m}", "");
  return key === "apex.t" ? `<td class="num">—</td>` : `<td class="num" data-readout="formula13.${key}">—</td>`;
};

function eventsTable(text) {
  const rows = EVENTS.map(([label, path, sub]) => `
                <tr><th scope="row">${text.html(label)} <span class="sub-label">${text.html(sub)}</span></th>${cells(path)}${simple(path)}</tr>`).join("");
  return `
          <div class="table-wrap wide">
            <table class="readouts">
              <caption>${text.html("results.events.caption")}</caption>
              <thead>
                <tr><th scope="col">${text.html("results.quantity")}</th><th scope="col" class="num">${text.html("results.analytic")} <span class="sub-label">${text.html("results.analytic.ref")}</span></th><th scope="col" class="num">${text.html("results.rk4")}</th><th scope="col" class="num">${text.html("results.exact")}</th><th scope="col" class="num">${text.html("results.formula13")} <span class="sub-label">${text.html("results.formula13.ref")}</span></th></tr>
              </thead>
              <tbody>
                <tr><th scope="row"><abbr title="${text.html("results.H.title")}">${text.html("results.H")}</abbr>${text.html("results.H.unit")}</th>${cells("apex.{m}.y")}${simple("apex.{m}.y")}</tr>${rows}
              </tbody>
            </table>
            <p class="hint">${text.html("results.speed.apex")} <span data-readout="speed.apex">—</span> ${text.html("unit.m/s")}, ${text.html("results.speed.impact")} <span data-readout="speed.impact">—</span> ${text.html("unit.m/s")}, ${text.html("results.speed.terminal")} <span data-readout="speed.terminal">—</span> ${text.html("unit.m/s")}.</p>
            <p class="hint">${text.html("results.worst")}</p>
          </div>`;
}

function dataTable(text) {
  return `
        <details class="data-view" data-section="data">
          <summary>${text.html("table.summary")}</summary>
          <div class="table-wrap">
            <table class="readouts data-table">
              <caption>${text.html("table.caption", { n: TABLE_ROWS })}</caption>
              <thead>
                <tr>${TABLE_COLUMNS.map(([c]) => `<th scope="col" class="num">${text.html(`col.${c}`)}</th>`).join("")}</tr>
              </thead>
              <tbody data-points></tbody>
            </table>
          </div>
        </details>`;
}

/**
 * (11) in real numbers, term by term (working.real of solve()): each term's expression with
 * the function it takes (artanh where b is imaginary, arctan where real), its pieces and its value.
 */
const REAL_TERMS = [
  ["1", "*A*_{1} arctan(*b*_{3}*w*_{1}) = 2 ", "(|*b*_{3}|*w*_{1}) / (*gkα*_{1}|*b*_{3}|)", [["w1", "*w*_{1} = 1/(2*b*_{1} cot *θ*_{0} − 1)"], ["b3", "|*b*_{3}|"]]],
  ["2", "*A*_{2} arctan(*b*_{4}*w*_{2}) = 2 ", "(|*b*_{4}|*w*_{2}) / (*gkα*_{1}|*b*_{4}|)", [["w2", "*w*_{2} = 1/(1 − 2*b*_{1} cot *θ*_{1})"], ["b4", "|*b*_{4}|"]]],
  ["3", "*A*_{3} arccot(1/(*d*_{2}*w*_{3})) = 2 ", "(|*d*_{2}|*w*_{3}) / (*gkβ*_{1}|*d*_{2}|)", [["w3", "*w*_{3} = 1/(1 − 2*d*_{1} tan *θ*_{1})"], ["d2", "|*d*_{2}|"]]],
];

function realForm(text) {
  const rows = REAL_TERMS.map(([n, head, tail, parts]) => `
              <tr><th scope="row">${text.math(head)}<span data-readout="working.real.form${n}">—</span>${text.math(tail)}
                <span class="sub-label">${parts.map(([k, s]) => `${text.math(s)} = <span data-readout="working.real.${k}">—</span>`).join(", ")}</span></th>
                <td class="num" data-readout="working.real.term${n}">—</td></tr>`).join("");
  return `
          <div class="table-wrap">
            <table class="readouts real-form">
              <caption>${text.html("working.real.caption")}</caption>
              <thead><tr><th scope="col">${text.html("working.real.term")}</th><th scope="col" class="num">${text.html("working.real.value")}</th></tr></thead>
              <tbody>${rows}
                <tr><th scope="row">${text.math("*x*_{as} (11)")}</th><td class="num" data-readout="working.real.sum">—</td></tr>
              </tbody>
            </table>
            <p class="hint">${text.html("working.real.rule")}</p>
          </div>`;
}

function working(text) {
  return `
        <details class="working" data-section="working">
          <summary>${text.html("working.summary")}</summary>
          <p class="hint">${text.html("working.hint")}</p>
          <dl class="working-list">
            ${WORKING.map(([k, symbol, ref]) => `<div><dt>${text.math(symbol)} <span class="ref">${ref}</span></dt><dd data-readout="working.${k}">—</dd></div>`).join("")}
          </dl>
          <p class="formula">${text.html("working.formula")}</p>
          ${realForm(text)}
        </details>`;
}

function optimumTable(text) {
  const row = (model) => `
                <tr><th scope="row">${text.html(`results.${model}`)}</th><td class="num" data-readout="optimum.${model}.theta0">—</td><td class="num" data-readout="optimum.${model}.range">—</td></tr>`;
  return `
          <div class="table-wrap">
            <table class="readouts">
              <caption>${text.html("results.optimum.caption")}</caption>
              <thead>
                <tr><th scope="col">${text.html("results.method")}</th><th scope="col" class="num">${text.html("results.optimum.theta0")}</th><th scope="col" class="num">${text.html("results.optimum.range")}</th></tr>
              </thead>
              <tbody>${row("analytic")}${row("exact")}
              </tbody>
            </table>
            <p class="hint">${text.html("results.optimum.note")}</p>
          </div>`;
}

/** With no air: the parabola's apex and impact by their closed forms. */
function vacuumTable(text) {
  const rows = [["results.H", "vacuum.apex.y", "results.H.title", "results.H.unit"], ...EVENTS.map(([l, p, sub]) => [l, `vacuum.${p.replace(".{m}", "")}`, sub])];
  const body = rows.map(([label, path, sub, unit]) => `
                <tr><th scope="row">${text.html(label)}${unit ? text.html(unit) : ""} <span class="sub-label">${text.html(sub)}</span></th><td class="num" data-readout="${path}">—</td></tr>`).join("");
  return `
          <div class="table-wrap vacuum-only">
            <table class="readouts">
              <caption>${text.html("results.vacuum.caption")}</caption>
              <thead>
                <tr><th scope="col">${text.html("results.quantity")}</th><th scope="col" class="num">${text.html("results.vacuum")}</th></tr>
              </thead>
              <tbody>${body}
              </tbody>
            </table>
            <p class="hint">${text.html("results.vacuum.note")}</p>
          </div>`;
}

/** With no air: the best angle by its closed form (45° from the ground). */
function vacuumOptimumTable(text) {
  return `
          <div class="table-wrap vacuum-only">
            <table class="readouts">
              <caption>${text.html("results.optimum.vacuum.caption")}</caption>
              <thead>
                <tr><th scope="col">${text.html("results.method")}</th><th scope="col" class="num">${text.html("results.optimum.theta0")}</th><th scope="col" class="num">${text.html("results.optimum.range")}</th></tr>
              </thead>
              <tbody>
                <tr><th scope="row">${text.html("results.vacuum")}</th><td class="num" data-readout="optimum.theta0">—</td><td class="num" data-readout="optimum.range">—</td></tr>
              </tbody>
            </table>
            <p class="hint">${text.html("results.optimum.vacuum.note")}</p>
          </div>`;
}

/** What the results panel holds under its heading (markup.js writes the panel and its heading). */
export function resultsBody(text) {
  return `
        <div class="tables">${vacuumTable(text)}${vacuumOptimumTable(text)}<div class="drag-only">${asymptoteTable(text)}</div><div class="drag-only">${eventsTable(text)}</div><div class="drag-only">${optimumTable(text)}</div>
        </div>
        ${dataTable(text)}
        <div class="drag-only">${working(text)}</div>`;
}

const FORMAT = { measure: fmtMeasure, angle: fmtAngle };

/** Fill the data table (only while it is open). */
export function updateTable(scope, text, widget) {
  const details = scope.$('[data-section="data"]');
  if (!details || !details.open || !widget) return;
  let pts;
  try {
    pts = widget.points(TABLE_ROWS);
  } catch {
    pts = [];
  }
  const rows = [];
  for (const p of Array.isArray(pts) ? pts : []) {
    const tr = document.createElement("tr");
    for (const [key, format] of TABLE_COLUMNS) {
      const td = document.createElement("td");
      td.className = "num";
      td.textContent = text.num(FORMAT[format](getPath(p, key)));
      tr.append(td);
    }
    rows.push(tr);
  }
  scope.$("[data-points]").replaceChildren(...rows);
}
