// The widget's markup: constant templates whose words come from the catalog as
// safe markup (text.html escapes, see text.js), plus generated ids. Nothing from
// the URL, an input or a caller is ever put here; values are written later with
// textContent. What the results panel holds is in markup-results.js, loaded on first use.
import { fmtPlain } from "./format.js";
import { BALL_NAMES, PARAM, PARAM_NAMES, PLANETS, PROJECTILES, FLAGS, sliderRange } from "./params.js";

/** The parameters a student drags most: never folded away, next to the trajectory. */
const PRIMARY = ["v0", "theta0"];

/** Lowest probe angle (the trajectory only approaches −90° asymptotically). */
export const PROBE_MIN = -89;

function paramMarkup(id, name, text) {
  const p = PARAM[name];
  const unit = text.html(`unit.${p.unit}`);
  const s = sliderRange(name);
  const hint = name === "k";
  const describedBy = `${id(`${name}-range`)} ${id(`${name}-error`)}${hint ? ` ${id("k-vterm")}` : ""}`;
  const range = text.html("check.range", { min: text.num(fmtPlain(p.page.min)), max: text.num(fmtPlain(p.page.max)), unit: text.t(`unit.${p.unit}`) });
  const vterm = hint
    ? `<p class="hint" id="${id("k-vterm")}">${text.html("param.k.hint")} <output data-readout="vterm" for="${id("k-number")}">—</output> ${text.html("param.k.hint_unit")}</p>
       <p class="hint" data-note="k-ball" hidden></p>`
    : "";
  return `
    <div class="param" data-param="${name}">
      <div class="param-head">
        <label for="${id(`${name}-number`)}">${text.html(`param.${name}.label`)} <span class="visually-hidden">${text.html("param.in_unit", { unit: text.t(`unit.${p.unit}.words`) })}</span></label>
        <span class="param-input">
          <input id="${id(`${name}-number`)}" type="text" name="${name}" inputmode="decimal" autocomplete="off" spellcheck="false" aria-describedby="${describedBy}">
          <span class="unit">${unit}</span>
        </span>
      </div>
      <input type="range" name="${name}" min="${s.min}" max="${s.max}" step="${s.step}" aria-label="${text.html(`param.${name}.aria`)}">
      ${vterm}
      <span id="${id(`${name}-range`)}" class="visually-hidden">${range}</span>
      <p id="${id(`${name}-error`)}" class="field-error" role="alert" data-error="${name}" hidden></p>
    </div>`;
}

/** A number field of the ball (no slider): label with its unit, field, range, inline error. */
function ballFieldMarkup(id, name, text) {
  const p = PARAM[name];
  const unit = text.html(`unit.${p.unit}`);
  const range = text.html("check.range", { min: text.num(fmtPlain(p.page.min)), max: text.num(fmtPlain(p.page.max)), unit: text.t(`unit.${p.unit}`) });
  return `
          <div class="param ball-param" data-param="${name}">
            <div class="param-head">
              <label for="${id(`${name}-number`)}">${text.html(`param.${name}.label`)}${p.unit === "1" ? "" : ` <span class="visually-hidden">${text.html("param.in_unit", { unit: text.t(`unit.${p.unit}.words`) })}</span>`}</label>
              <span class="param-input">
                <input id="${id(`${name}-number`)}" type="text" name="${name}" inputmode="decimal" autocomplete="off" spellcheck="false" aria-describedby="${id(`${name}-range`)} ${id(`${name}-error`)}">
                <span class="unit">${unit}</span>
              </span>
            </div>
            <span id="${id(`${name}-range`)}" class="visually-hidden">${range}</span>
            <p id="${id(`${name}-error`)}" class="field-error" role="alert" data-error="${name}" hidden></p>
          </div>`;
}

/** The ball and its air: where k comes from (ball mode), with Re, Ma and notes. */
function ballMarkup(id, text) {
  return `
        <fieldset class="ball" data-ball-panel>
          <legend class="visually-hidden">${text.html("ball.legend")}</legend>
          <label class="check"><input type="checkbox" name="ball"><span>${text.html("flag.ball")}</span></label>
          <div class="ball-fields" data-ball-fields>
            ${BALL_NAMES.map((n) => ballFieldMarkup(id, n, text)).join("")}
            <p class="formula">${text.html("ball.formula")} <output data-readout="ball.k">—</output> ${text.html("unit.s^2/m^2")}, ${text.html("ball.vterm")} <output data-readout="ball.vterm">—</output> ${text.html("unit.m/s")}</p>
            <p class="formula">${text.html("ball.regime")} Re = <output data-readout="ball.regime.reynolds">—</output>, Ma = <output data-readout="ball.regime.mach">—</output></p>
            <ul class="ball-notes" data-ball-notes></ul>
            <details class="sources">
              <summary>${text.html("ball.sources")}</summary>
              <ul data-ball-sources></ul>
            </details>
          </div>
        </fieldset>`;
}

function probeMarkup(id, text) {
  const cols = ["t", "x", "y", "v"];
  const cells = (prefix) => cols.map((c) => `<td class="num" data-probe="${prefix}${c}">—</td>`).join("");
  return `
        <div class="probe" data-probe-panel>
          <div class="probe-control">
            <label for="${id("probe")}">${text.html("probe.label")}</label>
            <output for="${id("probe")}" data-probe-angle>—</output>
          </div>
          <input id="${id("probe")}" type="range" name="probe" min="${PROBE_MIN}" max="45" step="0.5" value="0" aria-describedby="${id("probe-help")}">
          <p class="hint" id="${id("probe-help")}">${text.html("probe.help")}</p>
          <div class="table-wrap">
            <table class="readouts probe-table" data-probe-table>
              <caption class="visually-hidden">${text.html("probe.caption")} <span data-probe-status></span></caption>
              <thead><tr><th scope="col"><span class="visually-hidden">${text.html("probe.method")}</span></th>${cols.map((c) => `<th scope="col" class="num">${text.html(`col.${c}`)}</th>`).join("")}</tr></thead>
              <tbody>
                <tr><th scope="row">${text.html("probe.rk4")}</th>${cells("")}</tr>
                <tr><th scope="row">${text.html("probe.analytic")}</th>${cells("analytic.")}</tr>
              </tbody>
            </table>
          </div>
        </div>`;
}

function flightMarkup(text) {
  return `
        <div class="flight button-row" role="group" aria-label="${text.html("flight.label")}">
          <button type="button" class="small" data-action="play" aria-pressed="false">${text.html("action.play")}</button>
          <button type="button" class="small" data-action="slow" aria-pressed="false">${text.html("action.slow")}</button>
          <button type="button" class="small" data-action="step">${text.html("action.step")}</button>
          <button type="button" class="small motion" data-action="animate" aria-pressed="false">${text.html("action.animate")}</button>
          <button type="button" class="small" data-action="audio" aria-expanded="false">${text.html("action.audio")}</button>
          <button type="button" class="small" data-action="shortcuts" aria-haspopup="dialog">${text.html("action.shortcuts")}</button>
          <span class="clock">${text.html("flight.clock")} <output data-readout="clock">0.00</output> s</span>
        </div>`;
}

function keptMarkup(text) {
  return `
        <div class="kept" data-kept-panel>
          <div class="button-row">
            <button type="button" class="small" data-action="keep">${text.html("action.keep")}</button>
            <button type="button" class="small" data-action="clear-kept" hidden>${text.html("action.clear-kept")}</button>
          </div>
          <ol class="kept-list" data-kept aria-label="${text.html("kept.label")}" hidden></ol>
        </div>`;
}

/** The trajectory chart's zoom: −, +, reset; the keys + − 0 and the arrows on the group. */
function zoomMarkup(text) {
  return `<span class="zoom" role="group" data-zoom aria-label="${text.html("zoom.label")}" title="${text.html("zoom.help")}">
              <button type="button" class="small" data-action="zoom-out" aria-label="${text.html("action.zoom-out")}">−</button>
              <button type="button" class="small" data-action="zoom-in" aria-label="${text.html("action.zoom-in")}">+</button>
              <button type="button" class="small" data-action="zoom-reset" disabled>${text.html("action.zoom-reset")}</button>
            </span>`;
}

/** A chart's title or caption, and its words with no air where they differ. */
function inVacuum(name, part, text) {
  const own = text.html(`chart.${name}.${part}`);
  const key = `chart.${name}.vacuum.${part}`;
  return text.has(key) ? `<span class="drag-only">${own}</span><span class="vacuum-only">${text.html(key)}</span>` : own;
}

function chartMarkup(id, name, text) {
  return `
      <figure class="chart" data-figure="${name}" aria-labelledby="${id(`${name}-heading`)}">
        <div class="chart-head">
          <h2 id="${id(`${name}-heading`)}">${inVacuum(name, "title", text)}</h2>
          <span class="chart-actions">
            ${name === "trajectory" ? zoomMarkup(text) : ""}
            ${name === "trajectory" ? `<button type="button" class="small" data-action="fullscreen" aria-pressed="false">${text.html("action.fullscreen")}</button>` : ""}
            <button type="button" class="small" data-action="export-png" data-target="${name}" aria-label="${text.html("action.export-png.aria", { chart: text.t(`chart.${name}.name`) })}">${text.html("action.export-png")}</button>
          </span>
        </div>
        <div class="canvas-frame"><canvas data-chart="${name}" role="img" aria-labelledby="${id(`${name}-heading`)}" aria-describedby="${id(`${name}-desc`)}" width="600" height="450"></canvas>${name === "trajectory" ? '<canvas class="overlay" data-overlay="trajectory" aria-hidden="true" width="600" height="450"></canvas>' : ""}</div>
        ${name === "trajectory" ? flightMarkup(text) : ""}
        <figcaption>${inVacuum(name, "caption", text)}</figcaption>
        ${name === "trajectory" ? "" : descMarkup(id, name, text)}
      </figure>`;
}

function descMarkup(id, name, text) {
  return `<p id="${id(`${name}-desc`)}" class="chart-desc" data-desc="${name}">${text.html("chart.loading")}</p>`;
}

/** What reads the trajectory chart: kept flights, the probe and its description (after the controls). */
function toolsMarkup(id, text) {
  return `
    <div class="panel chart-tools" data-tools="trajectory">
      ${keptMarkup(text)}
      ${probeMarkup(id, text)}
      ${descMarkup(id, "trajectory", text)}
    </div>`;
}

/** A folding panel of the controls; its open state is remembered (controls.js). */
function foldMarkup(name, summary, body) {
  return `
        <details class="fold" data-fold="${name}" open>
          <summary>${summary}</summary>
          <div class="fold-body">${body}
          </div>
        </details>`;
}

function presetButtons(list, attr, text, label) {
  return list.map((p) => `<button type="button" ${attr}="${p.id}" aria-pressed="false">${label(p)}</button>`).join("\n            ");
}

function controlsMarkup(id, text) {
  const planet = (p) => text.html(`planet.${p.id}`, { g: text.num(fmtPlain(p.values.g)) });
  return `
    <section class="panel controls" aria-labelledby="${id("controls-heading")}">
      <h2 id="${id("controls-heading")}">${text.html("controls.heading")}</h2>
      <form class="controls-form" data-controls novalidate>
        ${PRIMARY.map((n) => paramMarkup(id, n, text)).join("")}
        ${foldMarkup("params", text.html("fold.params"), PARAM_NAMES.filter((n) => !PRIMARY.includes(n)).map((n) => paramMarkup(id, n, text)).join(""))}
        ${foldMarkup("ball", text.html("ball.legend"), ballMarkup(id, text))}
        ${foldMarkup("presets", text.html("fold.presets"), `
        <fieldset class="presets">
          <legend>${text.html("presets.legend")}</legend>
          <div class="button-row">
            ${presetButtons(PROJECTILES, "data-preset", text, (p) => text.html(`preset.${p.id}`))}
          </div>
        </fieldset>
        <fieldset class="presets">
          <legend>${text.html("planets.legend")}</legend>
          <div class="button-row">
            ${presetButtons(PLANETS, "data-gravity", text, planet)}
          </div>
          <p class="hint" data-note="kept-k" hidden></p>
        </fieldset>`)}
        ${foldMarkup("overlays", text.html("flags.legend"), `
        <fieldset class="toggles">
          <legend class="visually-hidden">${text.html("flags.legend")}</legend>
          ${FLAGS.filter((f) => f !== "ball").map((f) => `<label class="check"><input type="checkbox" name="${f}"><span>${text.html(`flag.${f}`)}</span></label>`).join("\n          ")}
          <p class="hint" id="${id("noair-flags")}" data-note="noair-flags" hidden>${text.html("flag.noair")}</p>
        </fieldset>`)}
        <div class="button-row actions">
          <button type="button" data-action="reset">${text.html("action.reset")}</button>
          <button type="button" data-action="export-csv">${text.html("action.export-csv")}</button>
          <button type="button" data-action="export-csv-below">${text.html("action.export-csv-below")}</button>
          <button type="button" data-action="lab" aria-expanded="false">${text.html("action.lab")}</button>
          <button type="button" data-action="models" aria-expanded="false">${text.html("action.models")}</button>
        </div>
      </form>
    </section>`;
}

/**
 * The results panel, its heading alone: the tables, the data table and the working come when
 * it first nears the screen (markup-results.js, when-used.js wireResults).
 */
function resultsMarkup(id, text) {
  return `
      <section class="panel results" aria-labelledby="${id("results-heading")}" data-results>
        <h2 id="${id("results-heading")}">${text.html("results.heading")}</h2>
      </section>`;
}

/**
 * The whole widget for the given charts. `id(name)` makes an instance-unique id. The
 * trajectory comes first, then the controls (V0 and θ0 first: beside it on a wide widget,
 * under it on a narrow one), then what reads it, the other charts and the results:
 * the DOM order is the reading and tab order at every width (widget.css).
 */
export function widgetMarkup(id, charts, text) {
  const main = charts.includes("trajectory");
  const others = charts.filter((c) => c !== "trajectory");
  return `
  <div class="banner banner-error" role="alert" data-alert hidden></div>
  <p class="hint" role="status" data-note="slow" hidden></p>
  <div class="layout">
    ${main ? chartMarkup(id, "trajectory", text) : ""}
    ${controlsMarkup(id, text)}
    ${main ? toolsMarkup(id, text) : ""}
    <div class="content">
      ${others.length ? `<section class="charts" aria-label="${text.html("charts.aria")}">
        ${others.map((c) => chartMarkup(id, c, text)).join("")}
      </section>` : ""}
      ${resultsMarkup(id, text)}
    </div>
  </div>
  <p class="visually-hidden" role="status" aria-live="polite" aria-atomic="true" data-live></p>`;
}
