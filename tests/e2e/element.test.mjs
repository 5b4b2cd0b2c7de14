// <projectile-widget>: attributes draw a launch, observed attributes redraw, properties and
// attributes stay in sync, elements stay independent, bad attributes alert without throwing.
import { test } from "node:test";
import assert from "node:assert/strict";
import { built, useEnv, withPage } from "./lib.mjs";

const env = useEnv();
const PAGE = "examples/element.html";
const ready = (page) => page.waitForFunction(() => ["a", "b"].every((id) => document.getElementById(id).dataset.state === "ready"));
const x11 = async (page, id) => {
  await built(page); // the results panel's tables are built when first seen
  return page.textContent(`#${id} [data-readout="asymptote.analytic"]`);
};

test("attributes draw the launch; setAttribute redraws; two elements stay independent", () => withPage(env, {}, async ({ page }) => {
  await page.goto(new URL(PAGE, env.baseUrl).href);
  await ready(page);
  assert.equal(await x11(page, "a"), "225.5", "v0=55 theta0=30: (11) gives 225.5 m");
  assert.deepEqual(await page.$$eval("#a canvas[data-chart]", (cs) => cs.map((c) => c.dataset.chart)), ["trajectory", "sweep"]);
  assert.equal(await page.getAttribute("#b", "lang"), "de");
  assert.match(await page.textContent('#b [data-readout="impact.exact.x"]'), /,/, "German decimal comma");
  const bBefore = await x11(page, "b");
  const events = await page.evaluate(async () => {
    const a = document.getElementById("a");
    const seen = [];
    a.addEventListener("projectile-change", (e) => seen.push(e.detail.params.theta0));
    a.setAttribute("theta0", "60");
    await new Promise((ok) => setTimeout(ok, 300));
    return seen;
  });
  assert.deepEqual(events, [60]);
  assert.notEqual(await x11(page, "a"), "225.5");
  assert.equal(await page.inputValue("#a input[type=text][name=theta0]"), "60");
  assert.equal(await x11(page, "b"), bBefore, "the other element is unchanged");
}));

test("properties and attributes stay in sync, both ways", () => withPage(env, {}, async ({ page }) => {
  await page.goto(new URL(PAGE, env.baseUrl).href);
  await ready(page);
  const r = await page.evaluate(async () => {
    const a = document.getElementById("a");
    const out = { v0: a.v0, h0: a.h0, vacuum: a.vacuum };
    a.v0 = 70;
    await new Promise((ok) => setTimeout(ok, 200));
    out.attr = a.getAttribute("v0");
    out.field = a.querySelector("input[type=text][name=v0]").value;
    // a control moves: the attribute follows
    const field = a.querySelector("input[type=text][name=k]");
    field.value = "0.002";
    field.dispatchEvent(new Event("input", { bubbles: true }));
    await new Promise((ok) => setTimeout(ok, 300));
    out.kAttr = a.getAttribute("k");
    out.kProp = a.k;
    return out;
  });
  assert.deepEqual(r, { v0: 55, h0: 0, vacuum: false, attr: "70", field: "70", kAttr: "0.002", kProp: 0.002 });
}));

test("a bad attribute shows the field's inline alert, throws nothing, and keeps the last valid state", () => withPage(env, {}, async ({ page }) => {
  await page.goto(new URL(PAGE, env.baseUrl).href);
  await ready(page);
  await page.evaluate(() => document.getElementById("a").setAttribute("theta0", "95"));
  const alert = page.locator('#a [data-error="theta0"]');
  await alert.waitFor({ state: "visible" });
  assert.match(await alert.textContent(), /^Launch angle θ0 must be between 0\.5 and 89\.5 deg, got 95\.$/);
  assert.equal(await x11(page, "a"), "225.5", "last valid state kept");
  await page.evaluate(() => document.getElementById("a").setAttribute("vacuum", "maybe"));
  await page.locator("#a [data-alert]").waitFor({ state: "visible" });
  assert.match(await page.textContent("#a [data-alert]"), /vacuum must be true or false/);
  // A bad attribute at creation: the element still draws, with the alert.
  const state = await page.evaluate(async () => {
    const el = document.createElement("projectile-widget");
    el.setAttribute("v0", "abc");
    el.setAttribute("charts", "trajectory");
    document.body.append(el);
    await new Promise((ok) => setTimeout(ok, 1500));
    return { state: el.dataset.state, v0: el.v0, error: el.querySelector('[data-error="v0"]').textContent };
  });
  assert.deepEqual(state, { state: "ready", v0: 120, error: "Launch speed V0 must be a number between 1 and 300 m/s." });
}));

test("removing the element destroys its widget; adding it again rebuilds it", () => withPage(env, {}, async ({ page }) => {
  await page.goto(new URL(PAGE, env.baseUrl).href);
  await ready(page);
  const r = await page.evaluate(async () => {
    const a = document.getElementById("a");
    a.remove();
    const emptied = a.childElementCount;
    document.body.append(a);
    await new Promise((ok) => setTimeout(ok, 1500));
    return { emptied, state: a.dataset.state, canvases: a.querySelectorAll("canvas[data-chart]").length };
  });
  assert.deepEqual(r, { emptied: 0, state: "ready", canvases: 2 });
}));

test("a bad attribute set while the widget is still loading alerts once it is built; a valid one clears it", () => withPage(env, {}, async ({ page }) => {
  await page.goto(new URL(PAGE, env.baseUrl).href);
  await ready(page);
  const r = await page.evaluate(async () => {
    const el = document.createElement("projectile-widget");
    el.setAttribute("charts", "trajectory");
    document.body.append(el);
    el.setAttribute("theta0", "95"); // before the DOM is built
    el.setAttribute("vacuum", "maybe");
    await new Promise((ok) => setTimeout(ok, 1500));
    const shown = { theta0: el.querySelector('[data-error="theta0"]').textContent, alert: el.querySelector("[data-alert]").textContent };
    el.setAttribute("vacuum", "1");
    await new Promise((ok) => setTimeout(ok, 300));
    return { ...shown, alertAfter: el.querySelector("[data-alert]").hidden };
  });
  assert.match(r.theta0, /^Launch angle θ0 must be between 0\.5 and 89\.5 deg, got 95\.$/);
  assert.match(r.alert, /vacuum must be true or false/);
  assert.equal(r.alertAfter, true, "the flag's alert goes once the attribute is valid");
}));

test("in ball mode the element behaves as in k mode: a bad attribute alerts, and k is never reflected as undefined", () => withPage(env, {}, async ({ page }) => {
  await page.goto(new URL(PAGE, env.baseUrl).href);
  await ready(page);
  const r = await page.evaluate(async () => {
    const make = async (ball) => {
      const el = document.createElement("projectile-widget");
      if (ball) el.setAttribute("ball", "1");
      el.setAttribute("theta0", "95"); // bad from the start
      el.setAttribute("charts", "trajectory");
      document.body.append(el);
      el.setAttribute("v0", "80");
      // The first result: in ball mode it brings the ball's k into the controls (which once
      // cleared every field's error, the attribute's with them).
      await new Promise((ok) => el.addEventListener("projectile-change", ok, { once: true }));
      await new Promise((ok) => setTimeout(ok, 200));
      const box = el.querySelector('[data-error="theta0"]');
      return { k: el.getAttribute("k"), error: box.hidden ? "" : box.textContent, v0: el.v0, state: el.dataset.state };
    };
    return { k: await make(false), ball: await make(true) };
  });
  for (const mode of ["k", "ball"]) {
    assert.equal(r[mode].state, "ready", mode);
    assert.notEqual(r[mode].k, "undefined", mode);
    assert.equal(r[mode].v0, 80, mode);
  }
  assert.equal(r.ball.error, r.k.error, "the same alert in both modes");
  assert.match(r.ball.error, /^Launch angle θ0 must be between 0\.5 and 89\.5 deg, got 95\.$/);
}));
