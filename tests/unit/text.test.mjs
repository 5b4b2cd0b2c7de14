// The text catalogs: every key the page and the charts use exists, every catalog
// has the keys and placeholders of English, and no catalog text becomes markup.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, readdirSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import en from "../../www/i18n/en.js";
import labEn from "../../www/i18n-lab/en.js";
import moreEn from "../../www/i18n-more/en.js";
import taskEn from "../../www/i18n-task/en.js";
import audioEn from "../../www/i18n-audio/en.js";
import modelsEn from "../../www/i18n-models/en.js";
import { CHARTS, FLAGS, PARAMS, PLANETS, PROJECTILES } from "../../www/js/schema.js";
import { escapeHtml, makeText, mathHtml, placeholders, plainText } from "../../www/js/text.js";

const ROOT = fileURLToPath(new URL("../../", import.meta.url));
const I18N = join(ROOT, "www/i18n");
/** The words shown on first use, a catalog per language (js/text.js more()). */
const MORE = join(ROOT, "www/i18n-more");

function sources(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory() ? sources(join(dir, e.name)) : e.name.endsWith(".js") ? [join(dir, e.name)] : []);
}

test("every literal key the page's modules use is in the English catalog", () => {
  const used = new Set();
  for (const file of sources(join(ROOT, "www")).filter((f) => !f.includes("/i18n/") && !f.includes("/i18n-more/"))) {
    for (const m of readFileSync(file, "utf8").matchAll(/\b(?:t|html|has)\(\s*"([\w.\-/^]+)"/g)) used.add(m[1]);
  }
  assert.ok(used.size > 80, `found ${used.size} keys`);
  // The lab's words (lab.*) are in its own catalog, loaded with it (www/i18n-lab/), the
  // challenge's (task.*) in www/i18n-task/, the audio trace's, spoken results' and keys dialog's
  // in www/i18n-audio/, the models' (models.*, model.*) in www/i18n-models/; the words shown
  // on first use are in www/i18n-more/.
  const missing = [...used].filter((k) => !(k in en) && !(k in moreEn) && !(k.startsWith("lab.") && k in labEn) && !(k.startsWith("task.") && k in taskEn) && !(k in audioEn) && !(k.startsWith("model") && k in modelsEn));
  assert.deepEqual(missing, []);
});

for (const [feature, english] of [["lab", labEn], ["task", taskEn], ["audio", audioEn], ["models", modelsEn]]) {
  test(`the ${feature}'s catalogs (www/i18n-${feature}/) have English's keys and placeholders, in every language of www/i18n`, async () => {
    const DIR = join(ROOT, `www/i18n-${feature}`);
    const codes = readdirSync(I18N).filter((f) => f.endsWith(".js")).sort();
    assert.deepEqual(readdirSync(DIR).filter((f) => f.endsWith(".js")).sort(), codes);
    for (const file of codes) {
      const src = readFileSync(join(DIR, file), "utf8");
      const parsed = JSON.parse(src.slice(src.indexOf("{", src.indexOf("export default")), src.lastIndexOf("}") + 1));
      assert.deepEqual(Object.keys(parsed).sort(), Object.keys(english).sort(), `${feature}/${file}: keys`);
      for (const [k, v] of Object.entries(parsed)) {
        assert.deepEqual(placeholders(v), placeholders(english[k]), `${feature}/${file}: ${k}'s placeholders`);
        assert.ok(!/[<>]/.test(v), `${feature}/${file}: ${k} has markup`);
      }
    }
  });
}

test("every key built from the schema is in the English catalog", () => {
  const keys = [];
  for (const p of PARAMS) {
    keys.push(`param.${p.name}.label`, `param.${p.name}.aria`, `unit.${p.unit}`, `unit.${p.unit}.words`, `unit.${p.unit}.spoken`);
  }
  for (const c of CHARTS) keys.push(`chart.${c}.title`, `chart.${c}.name`, `chart.${c}.caption`, `desc.${c}`);
  for (const f of FLAGS) keys.push(`flag.${f}`);
  for (const p of PROJECTILES) keys.push(`preset.${p.id}`);
  for (const p of PLANETS) keys.push(`planet.${p.id}`);
  assert.deepEqual(keys.filter((k) => !(k in en)), []);
});

test("every key the Rust charts draw (chart::text::KEYS) is in the English catalog", () => {
  const rust = readFileSync(join(ROOT, "src/chart/text.rs"), "utf8");
  const block = rust.slice(rust.indexOf("pub const KEYS"), rust.indexOf("];", rust.indexOf("pub const KEYS")));
  const keys = [...block.matchAll(/"([^"]+)"/g)].map((m) => m[1]);
  assert.ok(keys.length > 20);
  assert.deepEqual(keys.filter((k) => !(k in en)), []);
});

test("every catalog is strict JSON inside `export default`, with English's keys and placeholders", async () => {
  const files = readdirSync(I18N).filter((f) => f.endsWith(".js"));
  assert.ok(files.includes("en.js"));
  for (const file of files) {
    const src = readFileSync(join(I18N, file), "utf8");
    const start = src.indexOf("{", src.indexOf("export default"));
    const parsed = JSON.parse(src.slice(start, src.lastIndexOf("}") + 1)); // what the Rust figures read
    const { default: catalog } = await import(join(I18N, file));
    assert.deepEqual(parsed, catalog, `${file}: the module and its JSON agree`);
    assert.deepEqual(Object.keys(catalog).filter((k) => !(k in en)), [], `${file}: keys English lacks`);
    assert.deepEqual(Object.keys(en).filter((k) => !(k in catalog)), [], `${file}: keys missing`);
    for (const [k, v] of Object.entries(catalog)) {
      assert.equal(typeof v, "string", `${file} ${k}`);
      assert.deepEqual(placeholders(v), placeholders(en[k]), `${file} ${k}: placeholders`);
    }
  }
});

test("the first-use catalogs (www/i18n-more/) are strict JSON with English's keys and placeholders, and share no key with www/i18n", async () => {
  const codes = readdirSync(I18N).filter((f) => f.endsWith(".js")).sort();
  assert.deepEqual(readdirSync(MORE).filter((f) => f.endsWith(".js")).sort(), codes);
  assert.ok(Object.keys(moreEn).length > 10);
  assert.deepEqual(Object.keys(moreEn).filter((k) => k in en), [], "a key in both halves of English");
  for (const file of codes) {
    const src = readFileSync(join(MORE, file), "utf8");
    const parsed = JSON.parse(src.slice(src.indexOf("{", src.indexOf("export default")), src.lastIndexOf("}") + 1));
    const { default: catalog } = await import(join(MORE, file));
    assert.deepEqual(parsed, catalog, `i18n-more/${file}: the module and its JSON agree`);
    assert.deepEqual(Object.keys(catalog).sort(), Object.keys(moreEn).sort(), `i18n-more/${file}: keys`);
    for (const [k, v] of Object.entries(catalog)) {
      assert.equal(typeof v, "string", `i18n-more/${file} ${k}`);
      assert.deepEqual(placeholders(v), placeholders(moreEn[k]), `i18n-more/${file} ${k}: placeholders`);
    }
  }
});

test("more() brings a language's first-use words, and English's where it lacks one", async () => {
  const { default: de } = await import("../../www/i18n/de.js");
  const { default: deMore } = await import("../../www/i18n-more/de.js");
  const key = Object.keys(moreEn)[0];
  const text = makeText(de, en, "de");
  assert.equal(text.has(key), false, "not before more()");
  await text.more();
  assert.equal(text.t(key, {}), plainText(deMore[key]));
  const partial = makeText({ "number.decimal": "," }, en, "xx"); // not a language of the page: English's words
  await partial.more();
  assert.equal(partial.html(key), makeText(moreEn).html(key));
});

test("html() escapes the text and its arguments, then renders the math notation", () => {
  const text = makeText({ a: "Launch speed *V*_{0} <b>&", b: "{x} m, *{y}*" });
  assert.equal(text.html("a"), "Launch speed <i>V</i><sub>0</sub> &lt;b&gt;&amp;");
  assert.equal(text.html("b", { x: "<img src=x onerror=alert(1)>", y: "*z*" }), "&lt;img src=x onerror=alert(1)&gt; m, <i>*z*</i>");
  assert.equal(text.t("a"), "Launch speed V0 <b>&");
  assert.equal(text.t("b", { x: 1 }), "1 m, {y}", "a missing argument stays visible");
  assert.equal(plainText("*x*_{as}(*θ*_{0})"), "xas(θ0)");
  assert.equal(escapeHtml(`"'`), "&quot;&#39;");
});

test("a key missing from a catalog falls back to English, then to the key itself", () => {
  const text = makeText({ "probe.angle": "θ = {theta}° (test)" });
  assert.equal(text.t("probe.angle", { theta: "1.00" }), "θ = 1.00° (test)");
  assert.equal(text.t("probe.angle_off"), "off");
  assert.equal(text.t("no.such.key"), "no.such.key");
  assert.equal(text.has("no.such.key"), false);
});

test("num() writes the decimal comma only inside numbers", async () => {
  const { default: de } = await import("../../www/i18n/de.js");
  const text = makeText(de, en, "de");
  assert.equal(text.decimal, ",");
  assert.equal(text.num("L = 252.5 m. Fertig. -0.28 % and 1.2e-3"), "L = 252,5 m. Fertig. -0,28 % and 1,2e-3");
  assert.equal(makeText(en).num("252.5 m."), "252.5 m.");
});

test("index.html shows the English catalog's words where it names a key", () => {
  const html = readFileSync(join(ROOT, "www/index.html"), "utf8");
  const english = makeText(en);
  const norm = (s) => s.replace(/\s+/g, " ").replace(/&#39;/g, "'").replace(/&quot;/g, '"').trim();
  const found = [...html.matchAll(/<(\w+)[^>]*\bdata-text="([\w.]+)"[^>]*>([\s\S]*?)<\/\1>/g)];
  assert.ok(found.length >= 10, `${found.length} elements`);
  for (const [, , key, inner] of found) {
    assert.ok(key in en, `index.html names ${key}, which en.js lacks`);
    assert.equal(norm(inner), norm(english.html(key).replace(/'/g, "&#39;")), `index.html's ${key} differs from en.js`);
  }
});

test("index.html preloads every module of www/js (the module graph arrives in one round)", () => {
  const html = readFileSync(join(ROOT, "www/index.html"), "utf8");
  const preloaded = new Set([...html.matchAll(/<link rel="modulepreload" href="([^"]+)">/g)].map((m) => m[1]));
  const modules = readdirSync(join(ROOT, "www/js")).filter((f) => f.endsWith(".js")).map((f) => `js/${f}`);
  assert.deepEqual(modules.filter((m) => !preloaded.has(m)), []);
  for (const m of ["js/mount.js", "i18n/en.js", "pkg/projectile_widget.js"]) assert.ok(preloaded.has(m), m);
});

test("language-neutral math (the working panel's symbols) renders with the same notation, escaped", () => {
  assert.equal(mathHtml("*b*_{3} = √(−1 − 4*b*_{1}*b*_{2})"), "<i>b</i><sub>3</sub> = √(−1 − 4<i>b</i><sub>1</sub><i>b</i><sub>2</sub>)");
  assert.equal(mathHtml("<x> & *y*"), "&lt;x&gt; &amp; <i>y</i>");
});

test("every model of physics::approx (its key()) has its name and claim in the models' catalog", () => {
  const dir = join(ROOT, "src/physics/approx");
  const keys = readdirSync(dir).filter((f) => f.endsWith(".rs")).flatMap((f) =>
    [...readFileSync(join(dir, f), "utf8").matchAll(/fn key\(&self\) -> &'static str \{\s*"(\w+)"/g)].map((m) => m[1]));
  assert.ok(keys.length >= 5, `found ${keys}`);
  assert.deepEqual(keys.flatMap((k) => [`model.${k}`, `model.${k}.claim`]).filter((k) => !(k in modelsEn)), []);
});
