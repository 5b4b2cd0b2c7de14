// Number formatting for readouts, fields, messages and tables. Defensive: never
// NaN, Infinity or undefined on screen, a dash instead.

export const DASH = "—";
export const isNum = (x) => typeof x === "number" && Number.isFinite(x);

function noNegZero(s) {
  return /^-0(?:\.0*)?$/.test(s) ? s.slice(1) : s;
}

/** Plain short number for messages and input fields (up to 6 significant digits). */
export function fmtPlain(x) {
  if (!isNum(x)) return DASH;
  return String(Number(x.toPrecision(6)));
}

/** Lengths and times: at least 4 significant digits, at least 1 decimal, at most 4. */
export function fmtMeasure(x) {
  if (!isNum(x)) return DASH;
  const a = Math.abs(x);
  const mag = a === 0 ? 0 : Math.floor(Math.log10(a));
  const dec = Math.min(4, Math.max(1, 3 - mag));
  return noNegZero(x.toFixed(dec));
}

/** Terminal speed 1/sqrt(k) to 0.1 m/s (the paper quotes 40 and 6.7 m/s). */
export function fmtVterm(k) {
  return isNum(k) && k > 0 ? (1 / Math.sqrt(k)).toFixed(1) : DASH;
}

export function fmtAngle(x) {
  if (!isNum(x)) return DASH;
  return noNegZero(x.toFixed(2));
}

/** Relative error in percent, signed. */
export function fmtPercent(x) {
  if (!isNum(x)) return DASH;
  const a = Math.abs(x);
  if (a === 0) return "0.00";
  if (a < 0.01) return (x < 0 ? "-" : "+") + a.toExponential(1);
  return (x < 0 ? "-" : "+") + a.toFixed(2);
}

/** Coefficients: 6 significant digits, exponent form for very small/large. */
export function fmtSig(x) {
  if (!isNum(x)) return DASH;
  const a = Math.abs(x);
  if (a !== 0 && (a < 1e-4 || a >= 1e9)) {
    const [m, e] = x.toExponential(5).split("e");
    return `${m.replace(/\.?0+$/, "")}e${e.replace("+", "")}`;
  }
  return fmtPlain(x);
}

/** Real number or {re, im}. Purely imaginary values read "1.234 i". */
export function fmtCoef(v) {
  if (isNum(v)) return fmtSig(v);
  if (!v || typeof v !== "object" || !isNum(v.re) || !isNum(v.im)) return DASH;
  const scale = Math.max(Math.abs(v.re), Math.abs(v.im));
  if (scale === 0) return "0";
  if (Math.abs(v.re) <= 1e-9 * scale) return `${fmtSig(v.im)} i`;
  if (Math.abs(v.im) <= 1e-9 * scale) return fmtSig(v.re);
  return `${fmtSig(v.re)} ${v.im < 0 ? "-" : "+"} ${fmtSig(Math.abs(v.im))} i`;
}

/** obj.a.b.c for path "a.b.c", or undefined (own properties only). */
export function getPath(obj, path) {
  let cur = obj;
  for (const part of path.split(".")) {
    if (cur === null || typeof cur !== "object" || !Object.prototype.hasOwnProperty.call(cur, part)) return undefined;
    cur = cur[part];
  }
  return cur;
}

/** Signed error of asymptote.<model> against asymptote.exact, in percent (NaN if unknown). */
export function relError(r, model) {
  const v = getPath(r, `asymptote.${model}`);
  const ref = getPath(r, "asymptote.exact");
  if (!isNum(v) || !isNum(ref) || ref === 0) return NaN;
  return ((v - ref) / Math.abs(ref)) * 100;
}

/** `digits` significant digits, exponent form ("6.08e5") from 1e5 up or below 1e-4. */
export function fmtSigDigits(x, digits) {
  if (!isNum(x)) return DASH;
  const a = Math.abs(x);
  if (a !== 0 && (a < 1e-4 || a >= 1e5)) {
    const [m, e] = x.toExponential(digits - 1).split("e");
    return `${m}e${e.replace("+", "")}`;
  }
  return String(Number(x.toPrecision(digits)));
}

/** The ball's readouts: k and the area to 4 significant digits, Re to 3, Ma and V_term fixed. */
const BALL_FORMAT = {
  "ball.k": (v) => fmtSigDigits(v, 4),
  "ball.area": (v) => fmtSigDigits(v, 4),
  "ball.vterm": (v) => (isNum(v) ? v.toFixed(1) : DASH),
  "ball.rho": (v) => fmtSigDigits(v, 4),
  "ball.regime.reynolds": (v) => fmtSigDigits(v, 3),
  "ball.regime.mach": (v) => (isNum(v) ? v.toFixed(2) : DASH),
};

/** Text for one `data-readout` key of a solve() result (`k` for the terminal speed). */
export function readoutText(key, r, k) {
  if (key === "vterm") return fmtVterm(k);
  if (!r) return DASH;
  if (BALL_FORMAT[key]) return BALL_FORMAT[key](getPath(r, key));
  const err = key.match(/^asymptote\.(\w+)\.error$/);
  if (err) return fmtPercent(relError(r, err[1]));
  const v = getPath(r, key);
  if (/^working\.real\.form\d$/.test(key)) return v === "artanh" || v === "arctan" ? v : DASH;
  if (/^working\.real\.(term\d|sum)$/.test(key)) return fmtMeasure(v);
  if (key.startsWith("working.")) return key === "working.theta1" ? fmtAngle(v) : fmtCoef(v);
  if (key.endsWith(".theta") || key.endsWith(".theta0") || key.endsWith("Theta0")) return fmtAngle(v);
  return fmtMeasure(v);
}
