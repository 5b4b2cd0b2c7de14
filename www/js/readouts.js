// Everything written from a solve() result: the data-readout cells, the charts'
// text alternatives and the live summary (the data table: markup-results.js).
import { fmtPlain, fmtSigDigits, fmtVterm, getPath, isNum, readoutText } from "./format.js";

/** "not valid here (V0√k < 0.0764)" where solve() gives no (13), else undefined. */
export function invalid13(text, r) {
  const bound = getPath(r, "asymptote.formula13Bound");
  if (getPath(r, "asymptote.formula13") != null || !isNum(bound)) return undefined;
  return text.t("results.f13.invalid", { bound: fmtSigDigits(bound, 3) });
}

/** Fill every [data-readout] under `root`; `k` is for the terminal speed. */
export function updateReadouts(scope, text, r, k) {
  const f13 = invalid13(text, r);
  for (const el of scope.$$("[data-readout]")) {
    if (el.closest("[data-lab], [data-task], [data-models]")) continue; // their own readouts: the lab's fit.* (js/lab-panel.js), the task's (js/challenge.js), the models' (js/models-panel.js)
    const key = el.dataset.readout;
    const words = f13 !== undefined && key === "asymptote.formula13";
    if (key === "asymptote.formula13") el.classList.toggle("num", !words); // words wrap, numbers do not
    el.textContent = text.num(words ? f13 : readoutText(key, r, k));
  }
}

/** With no air: each chart drawn from the closed forms; f(θ) says why it is empty. */
function describeVacuum(text, r) {
  const v = (key) => readoutText(key, r);
  const l = v("vacuum.impact.x");
  return {
    trajectory: text.t("desc.vacuum", {
      h: v("vacuum.apex.y"), xa: v("vacuum.apex.x"), l, t: v("vacuum.impact.t"), thetad: v("vacuum.impact.theta"),
    }),
    angle: text.t("desc.vacuum.angle", { theta0: v("params.theta0"), l, thetad: v("vacuum.impact.theta") }),
    approximation: text.t("desc.noair"),
    sweep: text.t("desc.vacuum.sweep", { best: v("optimum.theta0"), l: v("optimum.range") }),
    speed: text.t("desc.vacuum.speed", { ta: v("vacuum.apex.t"), t: v("vacuum.impact.t") }),
  };
}

/** The text alternative of each chart. `p` is the launch, `flags` the overlays. */
export function describeCharts(text, r, p, flags) {
  if (r && r.vacuum) return describeVacuum(text, r);
  const v = (key) => readoutText(key, r);
  const args = {
    v0: fmtPlain(p.v0), theta0: fmtPlain(p.theta0), k: fmtPlain(p.k),
    x11: v("asymptote.analytic"), xrk4: v("asymptote.numeric"), xexact: v("asymptote.exact"),
    x12: v("asymptote.formula12"), x13: invalid13(text, r) ?? `${v("asymptote.formula13")} ${text.t("unit.m")}`,
    // apex and impact by RK4, as the trajectory chart's legend gives them (the texts say so)
    h: v("apex.numeric.y"), xa: v("apex.numeric.x"), l: v("impact.numeric.x"), t: v("impact.numeric.t"),
    thetad: v("impact.numeric.theta"), theta1: v("working.theta1"),
    ta: v("apex.numeric.t"), vterm: fmtVterm(p.k),
    best: v("optimum.exact.theta0"), lbest: v("optimum.exact.range"),
  };
  for (const c of ["alpha1", "alpha2", "beta0", "beta1", "beta2"]) args[c] = v(`working.${c}`);
  return {
    trajectory: text.t("desc.trajectory", args) +
      (p.h0 > 0 ? text.t("desc.trajectory.height", { h0: fmtPlain(p.h0) }) : "") +
      (flags.vacuum ? text.t("desc.trajectory.vacuum") : "") +
      (flags.compare ? text.t("desc.trajectory.compare") : "") +
      (flags.twoterm ? text.t("desc.trajectory.twoterm") : "") +
      (flags.descent ? text.t("desc.trajectory.descent") : "") +
      text.t("desc.trajectory.table"),
    angle: text.t("desc.angle", args),
    approximation: text.t("desc.approximation", args),
    sweep: text.t("desc.sweep", args) +
      text.t("desc.sweep.best", { analytic: v("optimum.analytic.theta0"), theta0: args.best, l: args.lbest }),
    speed: text.t("desc.speed", { ...args, t: v("impact.numeric.t") }),
  };
}

/** The trajectory's figcaption ends with this launch's asymptotes (nothing with no air). */
function updateCaption(scope, text, r) {
  const fig = scope.$('canvas[data-chart="trajectory"]')?.closest("figure")?.querySelector("figcaption");
  if (!fig) return;
  let span = fig.querySelector("[data-caption-launch]");
  if (!span) {
    span = document.createElement("span");
    span.dataset.captionLaunch = "";
    fig.append(span);
  }
  const v = (key) => readoutText(key, r);
  span.textContent = r && !r.vacuum
    ? text.num(text.t("chart.trajectory.caption.launch", { x11: v("asymptote.analytic"), xrk4: v("asymptote.numeric") }))
    : "";
}

export function updateDescriptions(scope, text, charts, r, p, flags) {
  updateCaption(scope, text, r);
  const desc = describeCharts(text, r, p, flags);
  for (const name of charts) {
    const el = scope.$(`[data-desc="${name}"]`);
    const d = desc[name] === undefined ? undefined : text.num(desc[name]);
    if (el && d !== undefined && el.textContent !== d) el.textContent = d;
  }
}

/** The live region's summary of a result. */
export function liveSummary(text, r) {
  const v = (key) => readoutText(key, r);
  if (r.vacuum) return text.t("live.vacuum", { h: v("vacuum.apex.y"), l: v("vacuum.impact.x"), t: v("vacuum.impact.t") });
  const ball = r.ball ? text.t("live.ball", { k: v("ball.k"), vterm: v("ball.vterm") }) : "";
  return text.t("live.summary", {
    x11: v("asymptote.analytic"), xexact: v("asymptote.exact"),
    h: v("apex.exact.y"), l: v("impact.exact.x"), t: v("impact.exact.t"),
  }) + text.t("live.optimum", { theta0: v("optimum.exact.theta0"), l: v("optimum.exact.range") }) + ball;
}
