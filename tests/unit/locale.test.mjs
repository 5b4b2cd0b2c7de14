// Choosing the language, and reading numbers typed with a decimal comma.
import { test } from "node:test";
import assert from "node:assert/strict";
import { chooseLocale, localeOf } from "../../www/js/locale.js";
import { LOCALES } from "../../www/js/locales.js";
import { parseNumber } from "../../www/js/params.js";
import { english, loadText } from "../../www/js/text.js";
import { readUrl, urlLocale } from "../../www/js/url.js";

await english.more(); // the ignored parameters' words, as app.js loads them before it lists any

test("the generated list names English first and every catalog", () => {
  assert.equal(LOCALES[0].code, "en");
  assert.deepEqual(LOCALES.map((l) => l.code).sort(), ["de", "en", "es", "fr", "ru"]);
});

test("language tags map to catalogs; anything else is null", () => {
  assert.equal(localeOf("ru"), "ru");
  assert.equal(localeOf("de-AT"), "de");
  assert.equal(localeOf("FR"), "fr");
  for (const bad of ["xx", "<script>", "", "../en", "en/../../x", null, 5, "e".repeat(100)]) assert.equal(localeOf(bad), null, String(bad));
});

test("the URL, then the option, then the browser, then English", () => {
  assert.deepEqual(chooseLocale({ url: "ru", option: "de", languages: ["fr"] }), { code: "ru", from: "url" });
  assert.deepEqual(chooseLocale({ url: "xx", option: "de", languages: ["fr"] }), { code: "de", from: "option" });
  assert.deepEqual(chooseLocale({ url: "<script>", option: "zz", languages: ["pt-BR", "es-MX", "fr"] }), { code: "es", from: "browser" });
  assert.deepEqual(chooseLocale({ languages: ["ja"] }), { code: "en", from: "default" });
  assert.equal(urlLocale("?v0=1&locale=de"), "de");
  assert.equal(urlLocale("?locale=%3Cscript%3E"), null);
});

test("an unknown or hostile ?locale= is ignored with a message naming the parameter", () => {
  const u = readUrl("?locale=%3Cscript%3E", english);
  assert.equal(u.locale, null);
  assert.deepEqual(u.ignored, ["locale: not one of en, de, es, fr, ru, ignored"]);
  assert.equal(readUrl("?locale=fr", english).locale, "fr");
});

test("loadText imports a catalog of the list, and only those", async () => {
  const ru = await loadText("ru");
  assert.equal(ru.code, "ru");
  assert.equal(ru.decimal, ",");
  assert.notEqual(ru.t("results.heading"), english.t("results.heading"));
  assert.equal(await loadText("../../etc/passwd"), english);
});

test("typed numbers: a decimal comma where the reader writes one, strictly", () => {
  assert.equal(parseNumber("0,000625", ","), 0.000625);
  assert.equal(parseNumber("0.000625", ","), 0.000625);
  assert.equal(parseNumber("-1,5e-3", ","), -0.0015);
  assert.equal(parseNumber(",5", ","), 0.5);
  for (const bad of ["1,000,5", "1,2.5", "1.000,5", "1,", "abc"]) assert.ok(Number.isNaN(parseNumber(bad, ",")), bad);
  assert.ok(Number.isNaN(parseNumber("0,000625")), "English reads no comma");
});
