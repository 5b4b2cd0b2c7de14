// Challenge mode (www/js/challenge.js, docs/challenges.md) on the page: the best angle
// judged against the widget's own exact optimum, with air and without; seeded targets;
// a prediction; the lock on every path that sets a value; keyboard only, the live region;
// the score posted to an embedding page at the origin it named; and the default page
// loads none of the challenge's code until a task asks for it.
import { test } from "node:test";
import assert from "node:assert/strict";
import { mkdirSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { gotoReady, queryOf, useEnv, withPage } from "./lib.mjs";

const env = useEnv();
const DIST = fileURLToPath(new URL("../../dist/", import.meta.url));

/** The task's result line once it changes from `before`. */
async function resultAfter(page, act) {
  const before = await page.textContent('[data-readout="task.result"]');
  await act();
  await page.waitForFunction((b) => document.querySelector('[data-readout="task.result"]').textContent !== b, before);
  return page.textContent('[data-readout="task.result"]');
}

/** Record every projectile-score event of the page's widget in window.scores. */
const recordScores = (page) => page.evaluate(() => {
  window.scores = [];
  document.querySelector(".pw").addEventListener("projectile-score", (ev) => window.scores.push(ev.detail));
});

/** Type θ0 and check it; the score event it raised. */
async function checkAngle(page, theta) {
  await page.fill("input[type=text][name=theta0]", String(theta));
  const n = await page.evaluate(() => window.scores.length);
  await page.click('[data-action="task-check"]');
  await page.waitForFunction((k) => window.scores.length > k, n);
  return page.evaluate(() => window.scores.at(-1));
}

test("best angle at kV0² = 1: the exact optimum (40.978°) is accepted within 0.5°, 45° is not; the solution shows it", () => withPage(env, { path: "?task=best-angle&v0=40&k=0.000625" }, async ({ page }) => {
  await page.waitForSelector('[data-task="best-angle"]');
  // The widget's own exact best angle, from the page's solve().
  const exact = await page.evaluate(async () => (await (await import("/widget.js")).solve({ v0: 40, theta0: 45, k: 0.000625 })).optimum.exact.theta0);
  assert.ok(Math.abs(exact - 40.978) < 0.001, `exact best angle ${exact}`);
  // The results (which show the best angle) are hidden while the task is open.
  assert.equal(await page.isVisible(".pw .results"), false);
  await recordScores(page);
  for (const [theta, stars, success] of [[45, 0, false], [exact + 0.6, 2, false], [40.98, 3, true]]) {
    if (theta === 40.98) await page.click('[data-action="task-reset"]');
    const d = await checkAngle(page, Number(theta.toFixed(2)));
    assert.deepEqual([d.task, d.stars, d.success, d.maxScore], ["best-angle", stars, success, 3], `θ0 = ${theta}`);
  }
  for (const theta of [exact - 0.49, exact + 0.49]) {
    await page.click('[data-action="task-reset"]');
    const d = await checkAngle(page, Number(theta.toFixed(2)));
    assert.deepEqual([d.stars, d.success, d.score], [3, true, 3], `θ0 = ${theta.toFixed(2)} is within 0.5°`);
  }
  assert.match(await page.textContent('[data-readout="task.result"]'), /from the best angle: 3 of 3 stars\. Passed\.$/);
  await page.click('[data-action="task-solution"]');
  assert.equal(await page.textContent('[data-readout="task.solution"]'), `The best angle with this air is θ0 = ${(Math.round(exact * 100) / 100)}°, for a range of ${await page.evaluate(async () => Math.round((await (await import("/widget.js")).solve({ v0: 40, theta0: 45, k: 0.000625 })).optimum.exact.range * 100) / 100)} m.`);
  assert.equal(await page.isVisible(".pw .results"), true, "the results again once answered");
}));

test("best angle without air (the Moon): 45° is accepted, 40.98° is not", () => withPage(env, { path: "?task=best-angle&v0=40&air=moon" }, async ({ page }) => {
  await page.waitForSelector('[data-task="best-angle"]');
  await recordScores(page);
  const miss = await checkAngle(page, 40.98);
  assert.deepEqual([miss.stars, miss.success], [0, false]);
  const hit = await checkAngle(page, 45);
  assert.deepEqual([hit.stars, hit.success, hit.score], [3, true, 3]);
  assert.match(hit.response, /(^|&)theta0=45(&|$)/);
}));

test("keyboard only: the θ0 slider's arrows, then Tab to Check and Enter; the verdict is announced in the live region", () => withPage(env, { path: "?task=best-angle&v0=40&k=0.000625" }, async ({ page }) => {
  await page.waitForSelector('[data-task="best-angle"]');
  await recordScores(page);
  await page.focus("input[type=range][name=theta0]");
  for (let i = 0; i < 8; i++) await page.keyboard.press("ArrowLeft"); // 45 -> 41 in steps of 0.5
  assert.equal(await page.inputValue("input[type=text][name=theta0]"), "41");
  await page.focus('[data-action="task-check"]');
  await page.keyboard.press("Enter");
  await page.waitForFunction(() => window.scores.length === 1);
  const d = await page.evaluate(() => window.scores[0]);
  assert.deepEqual([d.stars, d.success], [3, true]);
  const live = await page.textContent("[data-live]");
  assert.equal(live, await page.textContent('[data-readout="task.result"]'));
  assert.match(live, /^θ0 = 41° is 0\.02° from the best angle: 3 of 3 stars\. Passed\.$/);
}));

test("the same seed gives the same target, another seed another; the target is a point of a flight that V0 can reach", () => withPage(env, {}, async ({ page }) => {
  const statement = async (q) => {
    await gotoReady(env, page, `?task=hit&${q}`);
    await page.waitForSelector('[data-task="hit"]');
    return page.textContent("[data-task-statement]");
  };
  const a = await statement("seed=11");
  const b = await statement("seed=11");
  const c = await statement("seed=12");
  assert.equal(a, b);
  assert.notEqual(a, c);
  assert.match(a, /^The target's centre is at x = [\d.]+ m, y = -?[\d.]+ m; its radius is [\d.]+ m\. V0 = 120 m\/s is fixed/);
  // The solution the seed chose hits its own target: three stars.
  await gotoReady(env, page, "?task=hit&seed=11&tries=1");
  await page.waitForSelector('[data-task="hit"]');
  await page.evaluate(() => document.querySelector('[data-action="task-solution"]').click());
  const solved = Number((await page.textContent('[data-readout="task.solution"]')).match(/θ0 = ([\d.]+)°/)[1]);
  await recordScores(page);
  await page.fill("input[type=text][name=theta0]", String(solved));
  await page.click('[data-action="task-launch"]');
  await page.waitForFunction(() => window.scores.length === 1);
  assert.equal(await page.evaluate(() => window.scores[0].stars), 3);
}));

test("θ0 given: the student finds V0; the seed's own V0 hits its target, and V0's field is the one left free", () => withPage(env, { path: "?task=hit&given=theta0&theta0=35&seed=4&tries=2" }, async ({ page }) => {
  await page.waitForSelector('[data-task="hit"]');
  assert.match(await page.textContent("[data-task-statement]"), /θ0 = 35° is fixed: find the launch speed V0/);
  assert.equal(await page.isDisabled("input[type=range][name=theta0]"), true);
  assert.equal(await page.isDisabled("input[type=range][name=v0]"), false);
  await page.evaluate(() => document.querySelector('[data-action="task-solution"]').click());
  const v0 = Number((await page.textContent('[data-readout="task.solution"]')).match(/V0 = ([\d.]+) m\/s/)[1]);
  await recordScores(page);
  await page.fill("input[type=text][name=v0]", String(v0));
  await page.click('[data-action="task-launch"]');
  await page.waitForFunction(() => window.scores.length === 1);
  const d = await page.evaluate(() => window.scores[0]);
  assert.deepEqual([d.stars, d.success], [3, true]);
  assert.match(d.response, new RegExp(`(^|&)v0=${v0}(&|$)`));
}));

test("predict the range: the results and the chart are hidden until checked; 1 % off gets 3 stars against solve()'s exact range", () => withPage(env, { path: "?task=predict&quantity=range&v0=40&theta0=30&k=0.000625" }, async ({ page }) => {
  await page.waitForSelector('[data-task="predict"]');
  assert.equal(await page.isVisible(".pw .results"), false);
  assert.equal(await page.isVisible('[data-figure="trajectory"]'), false, "the chart, its flight and clock hidden");
  assert.equal(await page.isVisible('[data-tools="trajectory"]'), false, "the probe and the chart's description hidden");
  assert.equal(await page.textContent("[data-live]"), "", "no summary of the launch in the live region");
  const exact = await page.evaluate(async () => (await (await import("/widget.js")).solve({ v0: 40, theta0: 30, k: 0.000625 })).impact.exact.x);
  await recordScores(page);
  await page.fill('input[name="task-answer"]', (exact * 1.01).toFixed(2));
  await page.keyboard.press("Enter");
  await page.waitForFunction(() => window.scores.length === 1);
  const d = await page.evaluate(() => window.scores[0]);
  assert.deepEqual([d.task, d.stars, d.success, d.completed], ["predict", 3, true, true]);
  assert.match(d.response, /(^|&)range=/);
  assert.equal(await page.isVisible(".pw .results"), true);
  // Every launch parameter of a prediction is fixed.
  for (const name of ["v0", "theta0", "k", "g", "h0"]) assert.equal(await page.isDisabled(`input[type=range][name=${name}]`), true, name);
}));

test("a locked parameter: not by its slider, its field, the keyboard, a preset, set(), the element's attribute; the URL keeps the lock", () => withPage(env, { path: "?v0=40&lock=v0" }, async ({ page }) => {
  const v0 = () => page.inputValue("input[type=text][name=v0]");
  assert.equal(await page.isDisabled("input[type=range][name=v0]"), true);
  assert.equal(await page.getAttribute("input[type=text][name=v0]", "readonly"), "");
  assert.equal(await page.textContent('[data-param="v0"] .hint'), "fixed by the task");
  await page.focus("input[type=text][name=v0]");
  await page.keyboard.press("End");
  await page.keyboard.type("5");
  await page.keyboard.press("Enter");
  await page.locator("input[type=range][name=v0]").press("ArrowRight").catch(() => {}); // disabled: not focusable
  await page.click('[data-preset="baseball"]');
  await page.waitForFunction(() => /v0=40(&|$)/.test(location.search) && /lock=v0/.test(location.search));
  assert.equal(await v0(), "40");
  assert.equal((await queryOf(page)).lock, "v0");
  // A reload of the page's own URL keeps it locked.
  await gotoReady(env, page, `${new URL(page.url()).search}`);
  assert.equal(await page.isDisabled("input[type=range][name=v0]"), true);
  // mount() and the element.
  const r = await page.evaluate(async () => {
    const { mount } = await import("/widget.js");
    const box = document.body.appendChild(document.createElement("div"));
    const h = mount(box, { v0: 40, lock: ["v0"] });
    await h.ready;
    let refused;
    try {
      h.set({ v0: 50 });
    } catch (e) {
      refused = [e.param, e.reason];
    }
    h.set({ theta0: 30 }); // what is not locked still changes
    const el = document.body.appendChild(document.createElement("projectile-widget"));
    el.setAttribute("v0", "40");
    el.setAttribute("lock", "v0");
    await new Promise((ok) => el.addEventListener("projectile-change", ok, { once: true }));
    el.setAttribute("v0", "60");
    await new Promise((ok) => setTimeout(ok, 300));
    let badLock;
    try {
      mount(document.body.appendChild(document.createElement("div")), { lock: "v0,wind" });
    } catch (e) {
      badLock = [e.param, e.reason, e.value];
    }
    return { refused, state: h.get(), element: [el.v0, el.getAttribute("v0")], badLock };
  });
  assert.deepEqual(r.refused, ["v0", "locked"]);
  assert.deepEqual([r.state.v0, r.state.theta0], [40, 30]);
  assert.deepEqual(r.element, [40, "40"]);
  assert.deepEqual(r.badLock, ["lock", "unknown", "wind"]);
}));

test("the iframe page posts each score to its parent, at the origin the embedder named, and nowhere else", () => withPage(env, {}, async ({ page }) => {
  mkdirSync(join(DIST, "task-embed"), { recursive: true });
  const origin = new URL(env.baseUrl).origin;
  writeFileSync(join(DIST, "task-embed/index.html"), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>embed</title><link rel="icon" href="data:,"></head><body>
<iframe id="right" title="right" width="900" height="600" src="../index.html?embed=1&task=best-angle&v0=40&k=0.000625&origin=${encodeURIComponent(origin)}"></iframe>
<iframe id="wrong" title="wrong" width="900" height="600" src="../index.html?embed=1&task=best-angle&v0=40&k=0.000625&origin=https://elsewhere.example"></iframe>
<script src="listen.js"></script></body></html>`);
  writeFileSync(join(DIST, "task-embed/listen.js"), "window.got = []; addEventListener('message', (ev) => window.got.push([ev.source === document.getElementById('right').contentWindow ? 'right' : 'wrong', ev.data]));\n");
  await page.goto(new URL("task-embed/index.html", env.baseUrl).href);
  for (const id of ["right", "wrong"]) {
    const frame = await (await page.waitForSelector(`#${id}`)).contentFrame();
    await frame.waitForSelector('[data-task="best-angle"]');
    await frame.fill("input[type=text][name=theta0]", "41");
    await frame.click('[data-action="task-check"]');
  }
  await page.waitForFunction(() => window.got.length >= 1);
  await page.waitForTimeout(300);
  const got = await page.evaluate(() => window.got);
  assert.equal(got.length, 1, JSON.stringify(got));
  assert.equal(got[0][0], "right");
  assert.deepEqual([got[0][1].type, got[0][1].task, got[0][1].score, got[0][1].maxScore, got[0][1].success], ["projectile-score", "best-angle", 3, 3, true]);
}));

test("the default page fetches none of the challenge's files; a task page fetches them", () => withPage(env, {}, async ({ page }) => {
  const fetched = [];
  page.on("request", (r) => fetched.push(new URL(r.url()).pathname));
  await gotoReady(env, page, "");
  await page.waitForTimeout(500);
  assert.deepEqual(fetched.filter((p) => /challenge|i18n-task|chart-frame/.test(p)), []);
  await gotoReady(env, page, "?task=best-angle");
  await page.waitForSelector('[data-task="best-angle"]');
  assert.ok(fetched.some((p) => p.endsWith("/js/challenge.js")) && fetched.some((p) => p.endsWith("/i18n-task/en.js")), fetched.join("\n"));
}));
