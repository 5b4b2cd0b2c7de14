// The audio trace (js/audio-panel.js, js/sonify.js): the Figure 4 launch's trace rendered
// by the product's own graph on an OfflineAudioContext (renderTrace: playPlan, the function
// the live AudioContext plays through), then read back by a short-time FFT here: the pitch
// rises while the ball climbs and falls after the apex, its highest point within 0.1 s of
// the apex time (scaled to the speed), the sound pans from left to right, and the earcons
// sit at the seconds, the apex and the impact. Also: the points of interest and the point
// slider with the probe following.
import { test } from "node:test";
import assert from "node:assert/strict";
import { useEnv, withPage } from "./lib.mjs";

const env = useEnv();
const RATE = 22050;
const N = 2048; // FFT frame (93 ms)
const HOP = 256;
// The product's constants, read from the module itself (js/sonify.js).
const sonify = (page) => page.evaluate(async () => {
  const m = await import(new URL("js/sonify.js", location.href).href);
  return { PITCH: m.PITCH, EARCON: m.EARCON, DRONE: m.DRONE, SPEEDS: m.SPEEDS };
});

/** In-place radix-2 FFT of (re, im), length a power of two. */
function fft(re, im) {
  const n = re.length;
  for (let i = 1, j = 0; i < n; i++) {
    let bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) {
      [re[i], re[j]] = [re[j], re[i]];
      [im[i], im[j]] = [im[j], im[i]];
    }
  }
  for (let len = 2; len <= n; len <<= 1) {
    const a = (-2 * Math.PI) / len;
    for (let i = 0; i < n; i += len) {
      for (let k = 0; k < len / 2; k++) {
        const [c, s] = [Math.cos(a * k), Math.sin(a * k)];
        const [p, q] = [i + k, i + k + len / 2];
        const tr = re[q] * c - im[q] * s;
        const ti = re[q] * s + im[q] * c;
        re[q] = re[p] - tr;
        im[q] = im[p] - ti;
        re[p] += tr;
        im[p] += ti;
      }
    }
  }
}

/** Magnitude spectra of one channel, frame by frame (Hann window): [{t, mag}]. */
function spectra(x) {
  const hann = Float64Array.from({ length: N }, (_, i) => 0.5 - 0.5 * Math.cos((2 * Math.PI * i) / (N - 1)));
  const out = [];
  for (let s = 0; s + N <= x.length; s += HOP) {
    const re = new Float64Array(N);
    const im = new Float64Array(N);
    for (let i = 0; i < N; i++) re[i] = x[s + i] * hann[i];
    fft(re, im);
    const mag = new Float64Array(N / 2);
    for (let k = 0; k < N / 2; k++) mag[k] = Math.hypot(re[k], im[k]);
    out.push({ t: (s + N / 2) / RATE, mag });
  }
  return out;
}

const bin = (f) => Math.round((f * N) / RATE);
/** Energy within ±2 bins of f. */
const near = (mag, f) => {
  let e = 0;
  for (let k = bin(f) - 2; k <= bin(f) + 2; k++) e += mag[k] ** 2;
  return e;
};

/** The tone's frequency in [lo, hi] Hz (peak bin, parabolic interpolation on log magnitude). */
function peak(mag, lo, hi) {
  let k = bin(lo);
  for (let j = bin(lo); j <= bin(hi); j++) if (mag[j] > mag[k]) k = j;
  const [a, b, c] = [mag[k - 1], mag[k], mag[k + 1]].map((v) => Math.log(v + 1e-12));
  const d = (a - c) / (2 * (a - 2 * b + c) || 1);
  return { f: ((k + d) * RATE) / N, m: mag[k] };
}

/** Vertex of the least-squares parabola through (t, y). */
function vertex(points) {
  // y = a + b t + c t^2 by the normal equations
  const S = Array.from({ length: 5 }, (_, p) => points.reduce((s, q) => s + q.t ** p, 0));
  const T = Array.from({ length: 3 }, (_, p) => points.reduce((s, q) => s + q.y * q.t ** p, 0));
  const M = [[S[0], S[1], S[2]], [S[1], S[2], S[3]], [S[2], S[3], S[4]]];
  const det = (m) => m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  const col = (i) => M.map((r, j) => r.map((v, k) => (k === i ? T[j] : v)));
  const D = det(M);
  const [b, c] = [det(col(1)) / D, det(col(2)) / D];
  return -b / (2 * c);
}

/** Opens the audio panel (Alt+Shift+A from the widget) and renders its trace offline. */
async function render(page) {
  return page.evaluate(async (rate) => {
    const m = await import(new URL("js/audio-panel.js", location.href).href);
    const r = await m.renderTrace(document.querySelector(".pw"), rate);
    const { buffer, plan } = r;
    return { left: Array.from(buffer.getChannelData(0)), right: Array.from(buffer.getChannelData(1)), plan, rate: buffer.sampleRate };
  }, RATE);
}

async function openPanel(page) {
  await page.focus("input[type=range][name=v0]");
  await page.keyboard.press("Alt+Shift+A");
  await page.waitForSelector("[data-audio-point]:focus", { timeout: 10000 });
}

/** The analysis of a rendered trace: pitch track, pan track and earcon energies. */
function analyse({ left, right }, c) {
  const L = spectra(left);
  const R = spectra(right);
  return L.map((fl, i) => {
    const fr = R[i];
    const sum = fl.mag.map((v, k) => v + fr.mag[k]);
    const tone = peak(sum, c.PITCH.low * 0.9, c.PITCH.high * 1.1);
    const k = bin(tone.f);
    const [l, r] = [fl.mag[k], fr.mag[k]];
    return {
      t: fl.t,
      f: tone.f,
      loud: tone.m,
      pan: (r * r - l * l) / (r * r + l * l || 1),
      ...Object.fromEntries(Object.entries(c.EARCON).map(([kind, e]) => [kind, near(sum, e.f)])),
      drone: near(sum, c.DRONE.f),
    };
  });
}

/** Times of the local maxima of `key`'s energy above a tenth of its largest value. */
function bursts(track, key) {
  const top = Math.max(...track.map((p) => p[key]));
  const out = [];
  for (let i = 1; i < track.length - 1; i++) {
    const e = track[i][key];
    if (e > top / 10 && e >= track[i - 1][key] && e > track[i + 1][key] && (!out.length || track[i].t - out[out.length - 1] > 0.15)) out.push(track[i].t);
  }
  return out;
}

test("the Figure 4 trace, rendered offline: pitch up to the apex and down after it, its top at t_a, left to right, earcons at the seconds, the apex and the impact", (t) => withPage(env, { path: "" }, async ({ page }) => {
  const ta = Number(await page.textContent('[data-readout="apex.exact.t"]'));
  const T = Number(await page.textContent('[data-readout="impact.exact.t"]'));
  assert.ok(Math.abs(ta - 3.83) < 0.005, `t_a of the exact model: ${ta}`);
  const c = await sonify(page);
  await openPanel(page);
  const out = await render(page);
  assert.equal(out.rate, RATE);
  assert.ok(Math.abs(out.plan.duration - T) < 0.02, `at ×1 the trace lasts the flight: ${out.plan.duration} s, T = ${T} s`);
  const track = analyse(out, c).filter((p) => p.t > 0.1 && p.t < T - 0.1 && p.loud > 1);
  // The pitch: rising to the apex, falling after it (sampled every half second).
  const at = (t) => track.reduce((best, p) => (Math.abs(p.t - t) < Math.abs(best.t - t) ? p : best)).f;
  const up = [];
  for (let t = 0.25; t < ta - 0.25; t += 0.5) up.push(at(t));
  const down = [];
  for (let t = ta + 0.25; t < T - 0.2; t += 0.5) down.push(at(t));
  assert.ok(up.every((f, i) => i === 0 || f > up[i - 1]), `rising while the ball climbs: ${up.map((f) => f.toFixed(0))}`);
  assert.ok(down.every((f, i) => i === 0 || f < down[i - 1]), `falling after the apex: ${down.map((f) => f.toFixed(0))}`);
  const [lowest, highest] = [Math.min(...track.map((p) => p.f)), Math.max(...track.map((p) => p.f))];
  assert.ok(lowest < c.PITCH.low * 1.1 && highest > c.PITCH.high * 0.97, `from the bottom of the range to its top: ${lowest} to ${highest} Hz`);
  // Its highest point: the vertex of the pitch track (log frequency) within ±0.6 s of its top.
  const top = track.reduce((a, b) => (b.f > a.f ? b : a));
  const apexHeard = vertex(track.filter((p) => Math.abs(p.t - top.t) < 0.6).map((p) => ({ t: p.t, y: Math.log(p.f) })));
  assert.ok(Math.abs(apexHeard - ta) < 0.1, `highest pitch at ${apexHeard.toFixed(3)} s, apex at ${ta} s`);
  t.diagnostic(`highest pitch at ${apexHeard.toFixed(3)} s (t_a = ${ta} s), ${lowest.toFixed(1)} to ${highest.toFixed(1)} Hz`);
  // Pan: left at the launch, right at the impact, and moving right all along.
  const pans = [];
  for (let t = 0.25; t < T - 0.2; t += 1) pans.push(track.reduce((best, p) => (Math.abs(p.t - t) < Math.abs(best.t - t) ? p : best)).pan);
  assert.ok(pans[0] < -0.8 && pans[pans.length - 1] > 0.8, `from left to right: ${pans.map((p) => p.toFixed(2))}`);
  assert.ok(pans.every((p, i) => i === 0 || p > pans[i - 1]), `always moving right: ${pans.map((p) => p.toFixed(2))}`);
  // Earcons: the apex's once, at t_a; the impact's once, at T; a tick each whole second.
  const full = analyse(out, c);
  const apexEar = bursts(full, "apex");
  const impactEar = bursts(full, "impact");
  const ticks = bursts(full, "second");
  assert.equal(apexEar.length, 1, `one apex earcon: ${apexEar}`);
  assert.ok(Math.abs(apexEar[0] - (ta + c.EARCON.apex.len / 2)) < 0.1, `apex earcon at ${apexEar[0].toFixed(3)} s (apex ${ta} s)`);
  assert.equal(impactEar.length, 1, `one impact earcon: ${impactEar}`);
  assert.ok(Math.abs(impactEar[0] - (T + c.EARCON.impact.len / 2)) < 0.1, `impact earcon at ${impactEar[0].toFixed(3)} s (T = ${T} s)`);
  t.diagnostic(`earcons: apex ${apexEar[0].toFixed(3)} s, impact ${impactEar[0].toFixed(3)} s (centres; T = ${T} s); pan ${pans.map((p) => p.toFixed(2))}`);
  assert.deepEqual(ticks.map((t) => Math.round(t - c.EARCON.second.len / 2)), Array.from({ length: Math.floor(T) }, (_, i) => i + 1), `ticks: ${ticks}`);
  // From the ground, the launch level is crossed only at the impact: no earcon of its own.
  const most = (key) => Math.max(...full.map((p) => p[key]));
  assert.ok(most("level") < most("apex") / 100, `no launch-level earcon from the ground (only the apex's spill: ${most("level")} against ${most("apex")})`);
  // The asymptote's hum: silent while climbing, swelling as x nears x_as.
  const hum = (t) => full.reduce((best, p) => (Math.abs(p.t - t) < Math.abs(best.t - t) ? p : best)).drone;
  assert.ok(hum(ta - 1) < 1e-6 && hum(T - 0.3) > hum(T - 1.5) && hum(T - 1.5) > 0, `the hum swells: ${hum(ta - 1)}, ${hum(T - 1.5)}, ${hum(T - 0.3)}`);
}));

test("speed scales the trace (Alt+7: ×2, highest pitch at t_a / 2), time with x spreads it evenly in x, and a launch from a height has its launch-level earcon", (t) => withPage(env, { path: "" }, async ({ page }) => {
  const ta = Number(await page.textContent('[data-readout="apex.exact.t"]'));
  const T = Number(await page.textContent('[data-readout="impact.exact.t"]'));
  const c = await sonify(page);
  await openPanel(page);
  await page.keyboard.press("Alt+7");
  assert.equal(await page.inputValue('[data-audio-setting="speed"]'), String(c.SPEEDS.indexOf(2)));
  const out = await render(page);
  assert.ok(Math.abs(out.plan.duration - T / 2) < 0.02, `×2: ${out.plan.duration} s for T = ${T} s`);
  const track = analyse(out, c).filter((p) => p.t > 0.1 && p.t < T / 2 - 0.1 && p.loud > 1);
  const top = track.reduce((a, b) => (b.f > a.f ? b : a));
  const apexHeard = vertex(track.filter((p) => Math.abs(p.t - top.t) < 0.4).map((p) => ({ t: p.t, y: Math.log(p.f) })));
  assert.ok(Math.abs(apexHeard - ta / 2) < 0.1, `×2: highest pitch at ${apexHeard.toFixed(3)} s, t_a / 2 = ${ta / 2} s`);
  t.diagnostic(`×2: highest pitch at ${apexHeard.toFixed(3)} s (t_a / 2 = ${ta / 2} s)`);
  // Time with x: the apex is heard at x_a / L of the trace.
  await page.selectOption('[data-audio-setting="axis"]', "x");
  const byX = await render(page);
  const xa = Number(await page.textContent('[data-readout="apex.numeric.x"]'));
  const l = Number(await page.textContent('[data-readout="impact.numeric.x"]'));
  const apexAt = byX.plan.earcons.find((e) => e.kind === "apex").at;
  assert.ok(Math.abs(apexAt - (byX.plan.duration * xa) / l) < 0.02, `with x: apex at ${apexAt} s of ${byX.plan.duration} s (x_a / L = ${xa / l})`);
  // From 30 m up, the ball passes the launch level on its way down: that earcon, before the impact.
  await page.fill("input[type=text][name=h0]", "30");
  await page.waitForFunction(() => document.querySelector("[data-audio-mark=level]"), null, { timeout: 5000 });
  const high = await render(page);
  const level = high.plan.earcons.filter((e) => e.kind === "level");
  const impact = high.plan.earcons.find((e) => e.kind === "impact");
  assert.equal(level.length, 1);
  assert.ok(level[0].at > high.plan.earcons.find((e) => e.kind === "apex").at && level[0].at < impact.at - 0.1, "between the apex and the impact");
  const e = analyse(high, c);
  const heard = bursts(e, "level");
  assert.equal(heard.length, 1, `heard once: ${heard}`);
  assert.ok(Math.abs(heard[0] - (level[0].at + c.EARCON.level.len / 2)) < 0.1, `heard at ${heard[0]} s, planned at ${level[0].at} s`);
}));

test("the point slider steps point by point with the probe following and the reading announced; N and the points of interest reach the apex, impact and asymptote", () => withPage(env, { path: "" }, async ({ page }) => {
  await openPanel(page);
  const text = () => page.getAttribute("[data-audio-point]", "aria-valuetext");
  assert.match(await text(), /^Point 1 of 101: t = 0(\.0+)? s, x = 0(\.0+)? m, y = 0(\.0+)? m$/);
  await page.keyboard.press("ArrowRight");
  assert.match(await text(), /^Point 2 of 101: t = 0\.\d+ s/);
  // the probe follows: its panel shows that point
  await page.waitForFunction(() => document.querySelector("[data-probe-panel]").classList.contains("active"));
  const probeT = await page.textContent('[data-probe="t"]');
  assert.ok((await text()).includes(`t = ${probeT} s`), `probe t ${probeT} in ${await text()}`);
  await page.keyboard.press("End");
  assert.match(await text(), /^Point 101 of 101/);
  await page.keyboard.press("Home");
  await page.keyboard.press("n");
  const apexT = await page.textContent('[data-readout="apex.numeric.t"]');
  assert.match(await page.textContent("[data-audio-live]"), new RegExp(`^Apex: t = ${apexT.replace(".", "\\.")} s`));
  await page.keyboard.press("n");
  assert.match(await page.textContent("[data-audio-live]"), /^Impact: /);
  await page.keyboard.press("Shift+N");
  assert.match(await page.textContent("[data-audio-live]"), /^Apex: /);
  // The points of interest as buttons with their values, the asymptote's among them.
  const marks = await page.$$eval("[data-audio-mark]", (bs) => bs.map((b) => [b.dataset.audioMark, b.textContent]));
  assert.deepEqual(marks.map(([k]) => k), ["apex", "impact", "asymptote"]);
  const xas = await page.textContent('[data-readout="asymptote.numeric"]');
  assert.ok(marks[2][1].includes(`x = ${xas} m`), marks[2][1]);
  await page.focus('[data-audio-mark="impact"]');
  await page.keyboard.press("Enter");
  assert.match(await text(), /^Point 101 of 101/);
}));

test("the analytic curve and a kept flight are traced one at a time, each with its own marks", () => withPage(env, { path: "" }, async ({ page }) => {
  await page.click('[data-action="keep"]');
  await page.waitForSelector("[data-kept] li");
  await page.fill("input[type=text][name=v0]", "60");
  await page.waitForFunction(() => document.querySelector('[data-readout="impact.numeric.x"]').textContent !== "252.5");
  await openPanel(page);
  const sources = await page.$$eval('[data-audio-setting="source"] option', (os) => os.map((o) => o.value));
  assert.deepEqual(sources, ["numeric", "analytic", "kept0"]);
  const apexOf = async () => (await render(page)).plan.earcons.find((e) => e.kind === "apex").t;
  const numeric = await apexOf();
  await page.selectOption('[data-audio-setting="source"]', "analytic");
  const analytic = await apexOf();
  const shown = async (key) => Number(await page.textContent(`[data-readout="${key}"]`));
  assert.ok(Math.abs(analytic - (await shown("apex.analytic.t"))) < 0.001, `analytic apex ${analytic}`);
  assert.ok(Math.abs(numeric - (await shown("apex.numeric.t"))) < 0.001, `RK4 apex ${numeric}`);
  assert.notEqual(analytic, numeric, "two models, two curves");
  await page.selectOption('[data-audio-setting="source"]', "kept0");
  const kept = await apexOf();
  assert.ok(Math.abs(kept - 3.83) < 0.01, `the kept Figure 4 flight's apex: ${kept}`);
  assert.match(await page.getAttribute("[data-audio-point]", "aria-valuetext"), /of 101/);
}));
