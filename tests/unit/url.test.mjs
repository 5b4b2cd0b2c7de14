// URL state: what the query string sets, what it ignores and why, and the query for a state.
import { test } from "node:test";
import assert from "node:assert/strict";
import { DEFAULTS } from "../../www/js/params.js";
import { english as text } from "../../www/js/text.js";
import { queryFor, readUrl } from "../../www/js/url.js";

await text.more(); // the ignored parameters' words, as app.js loads them before it lists any

test("valid parameters set the state", () => {
  const u = readUrl("?v0=55&theta0=30&k=0.000625&vacuum=1&charts=sweep,trajectory&embed", text);
  assert.deepEqual(u.values, { v0: 55, theta0: 30, k: 0.000625, vacuum: true });
  assert.deepEqual(u.charts, ["trajectory", "sweep"]);
  assert.equal(u.embed, true);
  assert.deepEqual(u.ignored, []);
});

test("bad and unknown parameters are ignored, each with its reason", () => {
  const u = readUrl("?v0=abc&theta0=&k=1e9&g=NaN&compare=2&charts=pie&embed=x&%3Cimg%3E=1&v0=50", text);
  assert.deepEqual(u.values, {});
  assert.deepEqual(u.ignored, [
    "v0: not a number, using 120",
    "theta0: empty, using 45",
    "k: not between 0.00001 and 0.1 s²/m², using 0.000625",
    "g: not a number, using 9.81",
    "compare: expected 1 or 0, using 0",
    "charts: expected a comma-separated subset of trajectory, angle, approximation, sweep, speed, showing all",
    "embed: expected 1 or 0",
    "<img>: unknown parameter",
  ]);
  const long = readUrl(`?${"x".repeat(100)}=1`, text).ignored[0];
  assert.equal(long, `${"x".repeat(60)}…: unknown parameter`);
});

test("names of Object.prototype are unknown parameters (the page once failed to start on them)", () => {
  const u = readUrl("?constructor=1&toString=2&__proto__=3&v0=55&hasOwnProperty&valueOf=2", text);
  assert.deepEqual(u.values, { v0: 55 });
  assert.equal(Object.getPrototypeOf(u.values), Object.prototype, "no prototype was replaced");
  assert.deepEqual(u.ignored, ["constructor", "toString", "__proto__", "hasOwnProperty", "valueOf"].map((n) => `${n}: unknown parameter`));
});

test("queryFor says the world shown: the Moon without k or a stale air, no drag overlays", () => {
  assert.equal(queryFor({ ...DEFAULTS, g: 1.62, air: "moon", vacuum: true, compare: true }), "v0=120&theta0=45&g=1.62&h0=0&air=moon");
  const ball = queryFor({ ...DEFAULTS, ball: true, g: 1.62, rho: 0, air: "moon", twoterm: true });
  assert.match(ball, /rho=0&air=moon&ball=1$/);
  assert.equal(readUrl("?air=moon", text).values.air, "moon");
  assert.equal(queryFor({ ...DEFAULTS, g: 3.71, air: "mars", compare: true }), "v0=120&theta0=45&k=0.000625&g=3.71&h0=0&compare=1");
});

test("queryFor writes every parameter in schema order, flags only when on", () => {
  assert.equal(queryFor(DEFAULTS), "v0=120&theta0=45&k=0.000625&g=9.81&h0=0");
  assert.equal(queryFor({ ...DEFAULTS, compare: true }, { embed: true, charts: ["sweep"] }),
    "v0=120&theta0=45&k=0.000625&g=9.81&h0=0&compare=1&charts=sweep&embed=1");
  const again = readUrl(`?${queryFor({ ...DEFAULTS, v0: 55.5, h0: 25 })}`, text);
  assert.deepEqual(again.values, { v0: 55.5, theta0: 45, k: 0.000625, g: 9.81, h0: 25 });
});
