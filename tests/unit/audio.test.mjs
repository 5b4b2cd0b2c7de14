// The audio trace's pure parts: the plan of a curve (www/js/sonify.js, planTrace) and the
// words of every key the shortcuts dialog lists (www/js/keys-dialog.js, KEY_GROUPS).
import { test } from "node:test";
import assert from "node:assert/strict";
import { EARCON, PITCH, planTrace } from "../../www/js/sonify.js";
import { KEY_GROUPS } from "../../www/js/keys-dialog.js";
import audioEn from "../../www/i18n-audio/en.js";

// A drag-free parabola from 20 m up: v0x = 10, v0y = 20 m/s, g = 10 m/s^2, apex at t = 2 s
// (y = 40 m), back at the launch level at t = 4 s, at y = -20 m at t = 2 + sqrt(12) s.
const T = 2 + Math.sqrt(12);
const points = Array.from({ length: 201 }, (_, i) => {
  const t = (T * i) / 200;
  return { t, x: 10 * t, y: 20 * t - 5 * t * t };
});
const marks = { apex: { t: 2, x: 20, y: 20 }, impact: { t: T, x: 10 * T } };

test("time with the flight: audio time = t / speed; pitch up to the apex and down, pan -1 to +1", () => {
  for (const speed of [1, 2, 0.5]) {
    const plan = planTrace(points, marks, { speed });
    assert.ok(Math.abs(plan.duration - T / speed) < 1e-12);
    const top = plan.steps.reduce((a, b) => (b.f > a.f ? b : a));
    assert.ok(Math.abs(top.at - 2 / speed) < (T / 200) / speed, `top at ${top.at}`);
    assert.ok(Math.abs(top.f - PITCH.high) < 1e-9 && Math.abs(plan.steps.at(-1).f - PITCH.low) < 1e-9, "the apex at the top, the lowest point at the bottom");
    assert.deepEqual([plan.steps[0].pan, plan.steps.at(-1).pan], [-1, 1]);
    assert.ok(plan.steps.every((s, i) => i === 0 || s.pan > plan.steps[i - 1].pan));
  }
});

test("earcons: every whole second, the apex, the launch level on the way down, the impact", () => {
  const plan = planTrace(points, marks, { speed: 2 });
  const at = (kind) => plan.earcons.filter((e) => e.kind === kind).map((e) => e.at);
  assert.deepEqual(at("second").map((t) => Math.round(t * 2)), [1, 2, 3, 4, 5]);
  assert.deepEqual(at("apex"), [1]);
  assert.equal(at("level").length, 1);
  assert.ok(Math.abs(at("level")[0] - 2) < 1e-3, `launch level at ${at("level")[0]} s (t = 4 s at x2)`);
  assert.ok(Math.abs(at("impact")[0] - T / 2) < 1e-12);
  assert.ok(Object.values(EARCON).every((e) => e.f > PITCH.high * 2), "above the tone's range");
});

test("time with x: the apex at x_a / L of the trace; the hum only after the apex, as x nears x_as", () => {
  const plan = planTrace(points, { ...marks, asymptote: 10 * T * 1.1 }, { axis: "x" });
  const apex = plan.earcons.find((e) => e.kind === "apex");
  assert.ok(Math.abs(apex.at - (plan.duration * 20) / (10 * T)) < 1e-9);
  assert.ok(plan.steps.filter((s, i) => points[i].t <= 2).every((s) => s.drone === 0));
  assert.ok(plan.steps.at(-1).drone > 0.5 && plan.steps.at(-1).drone <= 1);
});

test("every row of the shortcuts dialog has its keys and its action in the English catalog", () => {
  const missing = [];
  for (const [group, rows] of KEY_GROUPS) {
    if (!(`keys.group.${group}` in audioEn)) missing.push(`keys.group.${group}`);
    for (const row of rows) for (const k of [`keys.${row}`, `keys.${row}.key`]) if (!(k in audioEn)) missing.push(k);
  }
  assert.deepEqual(missing, []);
});
