// Languages: each catalog shows the whole page in its language with its decimal comma,
// typed numbers accept the comma, and bad ?locale= values are ignored with an alert.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readout, useEnv, withPage } from "./lib.mjs";
import enFirst from "../../www/i18n/en.js";
import enMore from "../../www/i18n-more/en.js";
import { makeText } from "../../www/js/text.js";

const env = useEnv();
/** A language's words: the first view's and those shown on first use (www/i18n-more/). */
const en = { ...enFirst, ...enMore };
const LOCALES = ["ru", "es", "de", "fr"];
const KEY_RE = /\b(?:action|alert|chart|charts|check|col|controls|desc|embed|flag|flags|language|live|locale|page|param|planet|planets|preset|presets|probe|results|share|table|unit|url|working)\.[\w./^-]+/;

/** Latin words of four letters or more in the plain text of every value of a catalog. */
function words(catalog) {
  const text = makeText(catalog);
  const out = new Set();
  for (const key of Object.keys(catalog)) {
    for (const w of text.t(key).match(/[A-Za-z]{4,}/g) || []) out.add(w.toLowerCase());
  }
  return out;
}

/** The page's visible text (opened details included), without the language picker's names. */
async function visibleText(page) {
  await page.evaluate(() => document.querySelectorAll("details").forEach((d) => { d.open = true; }));
  await page.waitForTimeout(100);
  return page.evaluate(() => {
    const picker = document.querySelector('[data-action="locale"]');
    return document.body.innerText.replace(picker ? picker.innerText : "", "");
  });
}

for (const code of LOCALES) {
  test(`?locale=${code}: the whole page in its language, decimal comma, typed comma accepted`, () => withPage(env, { path: `?locale=${code}` }, async ({ page }) => {
    const catalog = { ...(await import(`../../www/i18n/${code}.js`)).default, ...(await import(`../../www/i18n-more/${code}.js`)).default };
    assert.equal(await page.getAttribute("html", "lang"), code);
    assert.equal(await page.getAttribute("[data-widget-root]", "lang"), code);
    assert.equal(await page.inputValue('[data-action="locale"]'), code);
    assert.equal(await page.title(), catalog["page.title"]);
    const body = await visibleText(page);
    assert.doesNotMatch(body, KEY_RE, "a catalog key is shown instead of its text");
    const mine = words(catalog);
    const english = [...new Set((body.match(/[A-Za-z]{4,}/g) || []).map((w) => w.toLowerCase()))]
      .filter((w) => words(en).has(w) && !mine.has(w));
    assert.deepEqual(english, [], "English words left on the page");
    assert.equal(await readout(page, "asymptote.analytic"), "293,9");
    assert.equal(await readout(page, "apex.exact.y"), "109,2");
    assert.equal(await page.inputValue("input[type=text][name=k]"), "0,000625");
    // A typed value with a decimal comma, and one with a point, are both read.
    await page.fill("input[type=text][name=k]", "0,002");
    await page.waitForFunction(() => document.querySelector('[data-readout="vterm"]').textContent === "22,4");
    await page.fill("input[type=text][name=k]", "0.000625");
    await page.waitForFunction(() => document.querySelector('[data-readout="asymptote.analytic"]').textContent === "293,9");
    assert.equal(await page.isVisible('[data-error="k"]'), false);
    await page.fill("input[type=text][name=k]", "1,5");
    await page.locator('[data-error="k"]').waitFor({ state: "visible" });
    assert.match(await page.textContent('[data-error="k"]'), /0,1/, "the message's numbers use the comma too");
  }));
}

for (const bad of ["%3Cscript%3Ealert(1)%3C%2Fscript%3E", "xx"]) {
  test(`?locale=${bad} is ignored with an alert; an English browser gets English`, () => withPage(env, { path: `?locale=${bad}` }, async ({ page }) => {
    assert.equal(await page.getAttribute("html", "lang"), "en");
    const alert = page.locator("#app-alert");
    await alert.waitFor({ state: "visible" });
    assert.match(await alert.textContent(), /locale: not one of en, de, es, fr, ru/);
    assert.equal(await page.locator("script:not([src])").count(), 0);
    assert.equal(await readout(page, "asymptote.analytic"), "293.9");
    await page.waitForFunction(() => !location.search.includes("locale"));
  }));
}

test("the browser's language decides when the URL says nothing; the picker switches and the URL keeps it", () => withPage(env, { context: { locale: "fr-FR" }, path: "" }, async ({ page }) => {
  assert.equal(await page.getAttribute("html", "lang"), "fr");
  assert.equal(await readout(page, "asymptote.analytic"), "293,9");
  await Promise.all([page.waitForURL(/locale=de/), page.selectOption('[data-action="locale"]', "de")]);
  await page.waitForSelector('html[data-app="ready"]');
  assert.equal(await page.getAttribute("html", "lang"), "de");
  assert.equal(await page.inputValue('[data-action="locale"]'), "de");
  assert.ok((await page.textContent("h1")).length > 5);
  assert.match(page.url(), /v0=120&theta0=45/, "the state survives the switch");
}));

test("mount({locale}) builds a widget in that language beside an English one", () => withPage(env, { path: "" }, async ({ page }) => {
  const r = await page.evaluate(async () => {
    const { mount } = await import("./widget.js");
    const el = document.createElement("div");
    document.body.append(el);
    const w = mount(el, { locale: "ru", charts: ["trajectory"] });
    const ok = await w.ready;
    document.dispatchEvent(new Event("projectile-build-all")); // the results' tables are built when first seen
    while (el.querySelector("[data-results][data-pending]")) await new Promise((done) => setTimeout(done, 20));
    const out = { ok, lang: el.lang, locale: w.locale, label: el.querySelector("label").textContent, x: el.querySelector('[data-readout="asymptote.analytic"]').textContent };
    w.destroy();
    return out;
  });
  assert.deepEqual([r.ok, r.lang, r.locale, r.x], [true, "ru", "ru", "293,9"]);
  assert.match(r.label, /[а-я]/);
  assert.equal(await page.getAttribute("[data-widget-root]", "lang"), "en");
}));
