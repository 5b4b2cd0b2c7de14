// The H5P content type (xtask/npm/h5p.mjs): dist/projectile-widget.h5p read back with a small
// zip reader and checked as an H5P host would (h5p.json, the library folder, the file-type
// whitelist, no .wasm), then played by a real H5P player, h5p-standalone, from the extracted
// folder dist/h5p/: the charts are drawn and the content's parameters are applied.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, readdirSync } from "node:fs";
import { join, relative } from "node:path";
import { pathToFileURL } from "node:url";
import { crc32, inflateRawSync } from "node:zlib";
import { DIST, LIBRARY, ROOT, play, playerIn } from "./h5p-player.mjs";
import { canvasInfo, readout, useEnv, withPage } from "./lib.mjs";

const env = useEnv();
const { PARAMS, FLAGS, CHARTS } = await import(pathToFileURL(join(ROOT, "www/js/schema.js")).href);
const { LOCALES } = await import(pathToFileURL(join(ROOT, "www/js/locales.js")).href);

// H5P core's default whitelists (h5p-php-library, H5PCore::$defaultContentWhitelist and
// $defaultLibraryWhitelistExtras). Older cores (as in most installed Moodles) list svg and
// xml for content; current ones moved them to libraries only and added gltf glb. A file
// must pass both.
const OLD_CONTENT = "json png jpg jpeg gif bmp tif tiff svg eot ttf woff woff2 otf webm mp4 ogg mp3 m4a wav txt pdf rtf doc docx xls xlsx ppt pptx odt ods odp xml csv diff patch swf md textile vtt webvtt";
const NEW_CONTENT = "json png jpg jpeg gif bmp tif tiff eot ttf woff woff2 otf webm mp4 ogg mp3 m4a wav txt pdf rtf doc docx xls xlsx ppt pptx odt ods odp csv diff patch swf md textile vtt webvtt gltf glb";
const WHITELISTS = [
  { content: OLD_CONTENT.split(" "), library: `${OLD_CONTENT} js css`.split(" ") },
  { content: NEW_CONTENT.split(" "), library: `${NEW_CONTENT} js css svg xml`.split(" ") },
];

/** The entries of a zip: {name: Buffer}, each inflated and its CRC-32 checked. */
function unzip(buf) {
  const end = buf.lastIndexOf(Buffer.from([0x50, 0x4b, 0x05, 0x06]));
  assert.ok(end >= 0, "no end of central directory");
  const count = buf.readUInt16LE(end + 10);
  let at = buf.readUInt32LE(end + 16);
  const entries = {};
  for (let i = 0; i < count; i++) {
    assert.equal(buf.readUInt32LE(at), 0x02014b50, "central directory header");
    const [flags, method, crc, size, length] = [buf.readUInt16LE(at + 8), buf.readUInt16LE(at + 10), buf.readUInt32LE(at + 16), buf.readUInt32LE(at + 20), buf.readUInt32LE(at + 24)];
    const [nameLen, extraLen, commentLen, offset] = [buf.readUInt16LE(at + 28), buf.readUInt16LE(at + 30), buf.readUInt16LE(at + 32), buf.readUInt32LE(at + 42)];
    const name = buf.toString("utf8", at + 46, at + 46 + nameLen);
    assert.equal(flags & 1, 0, `${name}: not encrypted`);
    assert.equal(buf.readUInt32LE(offset), 0x04034b50, `${name}: local header`);
    const start = offset + 30 + buf.readUInt16LE(offset + 26) + buf.readUInt16LE(offset + 28);
    const raw = buf.subarray(start, start + size);
    assert.ok(method === 0 || method === 8, `${name}: stored or deflated`);
    const data = method === 8 ? inflateRawSync(raw) : raw;
    assert.equal(data.length, length, `${name}: size`);
    assert.equal(crc32(data), crc, `${name}: CRC-32`);
    assert.ok(!(name in entries), `${name}: once`);
    entries[name] = data;
    at += 46 + nameLen + extraLen + commentLen;
  }
  return entries;
}

/** Every file below `dir`, as {relative/path: Buffer}. */
function tree(dir) {
  const out = {};
  for (const e of readdirSync(dir, { recursive: true, withFileTypes: true })) {
    if (e.isFile()) {
      const path = join(e.parentPath ?? e.path, e.name);
      out[relative(dir, path).split("\\").join("/")] = readFileSync(path);
    }
  }
  return out;
}

const entries = unzip(readFileSync(join(DIST, "projectile-widget.h5p")));
const parse = (name) => JSON.parse(entries[name].toString("utf8"));

test("the .h5p is a zip with h5p.json, the content and the library, every file whitelisted", () => {
  const names = Object.keys(entries);
  assert.equal(names[0], "h5p.json", "h5p.json first, at the root");
  for (const name of names) {
    assert.match(name, /^[\w.-]+(\/[\w.-]+)*$/, `${name}: a file path with forward slashes`);
    // H5P skips any path segment starting with . or _ without a word: none may.
    assert.doesNotMatch(name, /(^|\/)[._]/, `${name}: no hidden file`);
    assert.doesNotMatch(name, /\.wasm$/i, `${name}: no .wasm (the wasm is base64 in a .js)`);
    const ext = name.split(".").pop().toLowerCase();
    const list = name.startsWith("content/") || !name.includes("/") ? "content" : "library";
    for (const w of WHITELISTS) assert.ok(w[list].includes(ext), `${name}: .${ext} not in H5P's ${list} whitelist`);
    if (name.endsWith(".json")) assert.doesNotThrow(() => parse(name), `${name}: JSON`);
  }
  assert.deepEqual(names.filter((n) => !n.includes("/")), ["h5p.json"], "only h5p.json at the root");
  assert.ok(entries["content/content.json"], "content/content.json");
  assert.deepEqual([...new Set(names.filter((n) => n.includes("/")).map((n) => n.split("/")[0]))].sort(), [LIBRARY, "content"].sort());

  // h5p.json: H5PValidator's required fields and patterns.
  const h5p = parse("h5p.json");
  assert.match(h5p.title, /^.{1,255}$/);
  assert.match(h5p.language, /^[-a-zA-Z]{1,10}$/);
  assert.equal(h5p.mainLibrary, "H5P.ProjectileWidget");
  assert.ok(h5p.embedTypes.length > 0 && h5p.embedTypes.every((t) => ["div", "iframe"].includes(t)));
  assert.match(h5p.license, /^(CC BY|CC BY-SA|CC BY-ND|CC BY-NC|CC BY-NC-SA|CC BY-NC-ND|CC0 1\.0|GNU GPL|PD|ODC PDDL|CC PDM|U|C)$/);
  assert.deepEqual(h5p.preloadedDependencies, [{ machineName: "H5P.ProjectileWidget", majorVersion: 1, minorVersion: 0 }]);

  // library.json: the folder is machineName-major.minor, the runnable's files are there.
  const lib = parse(`${LIBRARY}/library.json`);
  assert.equal(`${lib.machineName}-${lib.majorVersion}.${lib.minorVersion}`, LIBRARY);
  for (const key of ["majorVersion", "minorVersion", "patchVersion"]) assert.match(String(lib[key]), /^[0-9]{1,5}$/, key);
  assert.match(lib.title, /^.{1,255}$/);
  assert.equal(lib.runnable, 1);
  assert.deepEqual(lib.embedTypes, h5p.embedTypes);
  assert.match(`${lib.coreApi.majorVersion}.${lib.coreApi.minorVersion}`, /^[0-9]+\.[0-9]+$/);
  assert.match(lib.license, /^(cc-by|cc-by-sa|cc-by-nd|cc-by-nc|cc-by-nc-sa|cc-by-nc-nd|pd|cr|MIT|GPL1|GPL2|GPL3|MPL|MPL2)$/);
  for (const [key, ext] of [["preloadedJs", "js"], ["preloadedCss", "css"]]) {
    assert.ok(lib[key].length > 0, key);
    for (const { path } of lib[key]) {
      assert.match(path, new RegExp(`^[a-z_\\-\\s0-9.]+\\.${ext}$`, "i"), path);
      assert.ok(entries[`${LIBRARY}/${path}`], `${key} ${path} is in the package`);
    }
  }
  // The ES module the runnable imports is the self-contained build, byte for byte.
  assert.ok(entries[`${LIBRARY}/projectile-widget.js`].equals(readFileSync(join(DIST, "standalone/projectile-widget.js"))));
  for (const name of names.filter((n) => n.startsWith(`${LIBRARY}/language/`))) assert.match(name.split("/").pop(), /^(-?[a-z]+){1,7}\.json$/i);
});

test("semantics.json: the launch with the schema's ranges and defaults, the charts, the language", () => {
  const fields = parse(`${LIBRARY}/semantics.json`);
  assert.deepEqual(fields.map((f) => f.name), ["launch", "task", "lock", "charts", "locale"]);
  const [launch, charts, locale] = ["launch", "charts", "locale"].map((n) => fields.find((f) => f.name === n));
  assert.equal(launch.type, "group");
  assert.deepEqual(launch.fields.map((f) => f.name), [...PARAMS.map((p) => p.name), ...FLAGS]);
  for (const p of PARAMS) {
    const f = launch.fields.find((x) => x.name === p.name);
    assert.deepEqual([f.type, f.min, f.max, f.default], ["number", p.page.min, p.page.max, p.default], p.name);
    assert.ok(f.decimals >= 2 && Number(f.default.toFixed(f.decimals)) === f.default, `${p.name}: decimals keep the default`);
    assert.equal(f.step, undefined, `${p.name}: no step (H5P's PHP validator takes it modulo as an integer)`);
  }
  for (const flag of FLAGS) assert.deepEqual(launch.fields.find((x) => x.name === flag).type, "boolean");
  assert.deepEqual([charts.type, charts.fields.map((f) => [f.name, f.type])], ["group", CHARTS.map((c) => [c, "boolean"])]);
  assert.deepEqual([locale.type, locale.options.map((o) => o.value).sort()], ["select", LOCALES.map((l) => l.code).sort()]);

  // The editor's translations repeat the same fields.
  const shape = (fields) => fields.map((f) => [f.name, f.type, f.fields && shape(f.fields)]);
  for (const name of Object.keys(entries).filter((n) => n.startsWith(`${LIBRARY}/language/`))) {
    assert.deepEqual(shape(parse(name).semantics), shape(fields), name);
  }

  // The shipped content fits its own semantics: the paper's Fig. 6 baseball at 30°.
  const content = parse("content/content.json");
  for (const f of launch.fields) {
    const v = content.launch[f.name];
    if (f.type === "number") assert.ok(v >= f.min && v <= f.max, `${f.name} = ${v}`);
    else assert.equal(typeof v, "boolean", f.name);
  }
  assert.deepEqual([content.launch.v0, content.launch.theta0], [55, 30]);
  assert.ok(CHARTS.every((c) => content.charts[c] === true));
  assert.ok(LOCALES.some((l) => l.code === content.locale));
});

test("dist/h5p/, the folder the player uses, holds exactly the zip's files", () => {
  const extracted = tree(join(DIST, "h5p"));
  assert.deepEqual(Object.keys(extracted).sort(), Object.keys(entries).sort());
  for (const [name, data] of Object.entries(entries)) assert.ok(extracted[name].equals(data), `${name} differs`);
});

// ---- played by h5p-standalone ----------------------------------------------------------

const copy = playerIn("h5p-test");

test("h5p-standalone plays the package: drawn charts, the content's launch, no errors", () => withPage(env, {}, async (s) => {
  copy("package");
  const { frame, requests } = await play(env, s, "h5p-test", "package");
  const charts = await canvasInfo(frame);
  assert.deepEqual(charts.map((c) => c.chart), CHARTS);
  for (const c of charts) assert.ok(c.width > 0 && c.colours > 1, `${c.chart} drawn: ${JSON.stringify(c)}`);
  assert.equal(await readout(frame, "asymptote.analytic"), "225.5", "v0 = 55, theta0 = 30 from content.json");
  assert.equal(await frame.inputValue("input[type=text][name=v0]"), "55");
  assert.equal(await frame.getAttribute(".pw", "lang"), "en");
  // The module came from the library folder, with the wasm inside: no .wasm was fetched.
  assert.ok(requests.includes(`/h5p-test/package/${LIBRARY}/projectile-widget.js`), requests.join("\n"));
  assert.deepEqual(requests.filter((p) => p.endsWith(".wasm")), []);
  // The runnable's "resize" events let H5P fit the iframe to the widget.
  const height = await s.page.$eval("iframe.h5p-iframe", (f) => f.getBoundingClientRect().height);
  assert.ok(height > 400, `iframe height ${height}`);
}));

test("the editor's fields reach the widget: a chart subset, the flags, the language", () => withPage(env, {}, async (s) => {
  const content = {
    launch: { v0: 70, theta0: 30, k: 0.002, g: 9.81, h0: 0, vacuum: true, compare: false },
    charts: Object.fromEntries(CHARTS.map((c) => [c, c === "trajectory" || c === "sweep"])),
    locale: "de",
  };
  copy("variant", content);
  const { frame } = await play(env, s, "h5p-test", "variant");
  assert.deepEqual((await canvasInfo(frame)).map((c) => c.chart), ["trajectory", "sweep"]);
  assert.equal(await frame.getAttribute(".pw", "lang"), "de");
  assert.equal(await frame.inputValue("input[type=text][name=v0]"), "70");
  assert.equal(await frame.isChecked("input[type=checkbox][name=vacuum]"), true);
  assert.equal(await frame.isChecked("input[type=checkbox][name=compare]"), false);
}));

test("content with out-of-range values falls back to the defaults, as the URL does, with a note naming them", () => withPage(env, {}, async (s) => {
  const content = { launch: { v0: 5000, theta0: 30, k: 5, g: 9.81, h0: 0, constructor: 1 }, locale: "en" };
  copy("ranges", content);
  const { frame } = await play(env, s, "h5p-test", "ranges");
  const note = await frame.textContent(".h5p-projectile-widget-note");
  assert.match(note, /^Some values of this content were ignored: v0: not between 1 and 300, using 120; k: not between 0\.00001 and 0\.1, using 0\.000625\. /);
  assert.equal(await frame.inputValue("input[type=text][name=v0]"), "120");
  assert.equal(await frame.inputValue("input[type=text][name=theta0]"), "30");
  assert.equal(await frame.inputValue("input[type=text][name=k]"), "0.000625");
}));
