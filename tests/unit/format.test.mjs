// Number formatting: the digits a student reads, and never NaN/Infinity/undefined.
import { test } from "node:test";
import assert from "node:assert/strict";
import {
  DASH, fmtAngle, fmtCoef, fmtMeasure, fmtPercent, fmtPlain, fmtSig, fmtVterm, getPath, readoutText, relError,
} from "../../www/js/format.js";

test("every formatter shows a dash for what is not a finite number", () => {
  for (const f of [fmtPlain, fmtMeasure, fmtAngle, fmtPercent, fmtSig, fmtCoef, fmtVterm]) {
    for (const bad of [NaN, Infinity, -Infinity, undefined, null, "3", {}]) assert.equal(f(bad), DASH, `${f.name}(${String(bad)})`);
  }
});

test("plain and measured numbers", () => {
  assert.equal(fmtPlain(0.000625), "0.000625");
  assert.equal(fmtPlain(1 / 3), "0.333333");
  assert.equal(fmtPlain(1e-5), "0.00001");
  assert.equal(fmtMeasure(293.911418957), "293.9");
  assert.equal(fmtMeasure(13.7533), "13.75");
  assert.equal(fmtMeasure(1.8194), "1.819");
  assert.equal(fmtMeasure(0.00012), "0.0001");
  assert.equal(fmtMeasure(-0.00001), "0.0000", "no negative zero");
  assert.equal(fmtMeasure(-0.01), "-0.0100");
  assert.equal(fmtVterm(0.000625), "40.0");
  assert.equal(fmtVterm(0.022), "6.7");
  assert.equal(fmtAngle(-0.001), "0.00");
  assert.equal(fmtAngle(-53.456), "-53.46");
});

test("percentages are signed; tiny ones in exponent form", () => {
  assert.equal(fmtPercent(-0.282), "-0.28");
  assert.equal(fmtPercent(0), "0.00");
  assert.equal(fmtPercent(0.00123), "+1.2e-3");
});

test("coefficients: real, purely imaginary and complex", () => {
  assert.equal(fmtSig(1.23456789e-7), "1.23457e-7");
  assert.equal(fmtSig(2.5e10), "2.5e10");
  assert.equal(fmtCoef(0.5), "0.5");
  assert.equal(fmtCoef({ re: 0, im: 1.25 }), "1.25 i");
  assert.equal(fmtCoef({ re: 2, im: 1e-12 }), "2");
  assert.equal(fmtCoef({ re: 1, im: -2 }), "1 - 2 i");
  assert.equal(fmtCoef({ re: 0, im: 0 }), "0");
});

test("paths read own properties only", () => {
  const r = { asymptote: { analytic: 293.9, exact: 294.7 } };
  assert.equal(getPath(r, "asymptote.exact"), 294.7);
  assert.equal(getPath(r, "asymptote.toString"), undefined);
  assert.equal(getPath(r, "__proto__.x"), undefined);
  assert.ok(Math.abs(relError(r, "analytic") - -0.27147) < 1e-4);
  assert.equal(readoutText("asymptote.analytic.error", r), "-0.27");
  assert.equal(readoutText("asymptote.analytic", r), "293.9");
  assert.equal(readoutText("vterm", null, 0.002), "22.4");
  assert.equal(readoutText("impact.exact.theta", { impact: { exact: { theta: -53.456 } } }), "-53.46");
  assert.equal(readoutText("working.b3", { working: { b3: { re: 0, im: 0.5 } } }), "0.5 i");
  assert.equal(readoutText("apex.exact.y", null), DASH);
});
