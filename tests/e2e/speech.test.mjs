// Spoken results (js/speech.js), with speechSynthesis.speak stubbed: off by default; once
// on, each result the live region announces is spoken, in the page's language, at the
// detail chosen (brief, the results as announced, or those and the audio trace's
// readings); the choice is remembered across visits and forgotten when turned off.
import { test } from "node:test";
import assert from "node:assert/strict";
import { useEnv, withPage } from "./lib.mjs";

const env = useEnv();

/** speechSynthesis replaced by a recorder (window.__spoken: {text, lang} per utterance). */
const stub = ({ page }) => page.addInitScript(() => {
  window.__spoken = [];
  Object.defineProperty(window, "speechSynthesis", {
    configurable: true,
    value: { speak: (u) => window.__spoken.push({ text: u.text, lang: u.lang }), cancel() {}, getVoices: () => [] },
  });
});
const spoken = (page) => page.evaluate(() => window.__spoken);
const live = (page) => page.textContent("[data-live]");

async function openPanel(page) {
  await page.focus("input[type=range][name=v0]");
  await page.keyboard.press("Alt+Shift+A");
  await page.waitForSelector("[data-audio-point]:focus", { timeout: 10000 });
}

/** A new launch typed in V0's field; resolves once the live region has said it. */
async function launch(page, v0) {
  const before = await live(page);
  await page.fill("input[type=text][name=v0]", String(v0));
  await page.waitForFunction((b) => document.querySelector("[data-live]").textContent !== b, before, { timeout: 5000 });
}

test("off by default; on, each announced result is spoken as the live region says it; brief and full detail", () => withPage(env, { before: stub, path: "" }, async ({ page }) => {
  await page.waitForFunction(() => document.querySelector("[data-live]").textContent !== "");
  await launch(page, 100);
  assert.deepEqual(await spoken(page), [], "nothing is spoken while it is off");
  await openPanel(page);
  assert.equal(await page.isChecked("[data-speech]"), false);
  await page.focus("[data-speech]");
  await page.keyboard.press("Space");
  assert.equal(await page.isChecked("[data-speech]"), true);
  await launch(page, 110);
  const said = await spoken(page);
  assert.deepEqual(said, [{ text: await live(page), lang: "en" }]);
  assert.match(said[0].text, /^Asymptote .* Height .* range .* flight time/);
  // Brief: range, apex and asymptote in spoken units.
  await page.selectOption('[data-audio-setting="speech-level"]', "brief");
  await launch(page, 120);
  const brief = (await spoken(page)).at(-1);
  const r = async (key) => page.textContent(`[data-readout="${key}"]`);
  assert.equal(brief.text, `Range ${await r("impact.exact.x")} metres, apex ${await r("apex.exact.y")} metres, asymptote ${await r("asymptote.exact")} metres.`);
  assert.equal(brief.text, "Range 252.5 metres, apex 109.2 metres, asymptote 294.7 metres.");
  // All: the audio trace's readings too, as it steps.
  await page.selectOption('[data-audio-setting="speech-level"]', "all");
  await page.focus("[data-audio-point]");
  const n = (await spoken(page)).length;
  await page.keyboard.press("ArrowRight");
  const step = (await spoken(page)).slice(n);
  assert.equal(step.length, 1);
  assert.equal(step[0].text, await page.getAttribute("[data-audio-point]", "aria-valuetext"));
  assert.match(step[0].text, /^Point 2 of 101/);
}));

test("the choice is remembered across visits, and forgotten when turned off", () => withPage(env, { before: stub, path: "" }, async ({ page }) => {
  await openPanel(page);
  await page.focus("[data-speech]");
  await page.keyboard.press("Space");
  assert.equal(await page.evaluate(() => localStorage.getItem("projectile-widget.speech")), "results");
  await page.reload();
  await page.waitForSelector('html[data-app="ready"]');
  // No panel opened: the first result of the visit is spoken.
  await page.waitForFunction(() => window.__spoken.length > 0, null, { timeout: 5000 });
  assert.equal((await spoken(page))[0].text, await live(page));
  assert.equal(await page.isVisible("[data-audio]"), false);
  await openPanel(page);
  assert.equal(await page.isChecked("[data-speech]"), true, "the panel shows it on");
  await page.focus("[data-speech]");
  await page.keyboard.press("Space");
  assert.equal(await page.evaluate(() => localStorage.getItem("projectile-widget.speech")), null);
  const n = (await spoken(page)).length;
  await launch(page, 90);
  assert.equal((await spoken(page)).length, n, "off again: silent");
}));

test("spoken in the page's language", () => withPage(env, { before: stub, path: "?locale=de" }, async ({ page }) => {
  await openPanel(page);
  await page.selectOption('[data-audio-setting="speech-level"]', "brief");
  await page.focus("[data-speech]");
  await page.keyboard.press("Space");
  await launch(page, 119);
  await launch(page, 120);
  const last = (await spoken(page)).at(-1);
  assert.deepEqual(last, { text: "Weite 252,5 Meter, Scheitel 109,2 Meter, Asymptote 294,7 Meter.", lang: "de" });
}));
