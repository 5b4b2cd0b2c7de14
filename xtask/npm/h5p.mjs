// node xtask/npm/h5p.mjs DIST: the H5P content type, made of the self-contained build
// (DIST/standalone/projectile-widget.js, which `cargo xtask dist` has just written):
//   DIST/projectile-widget.h5p   the package to upload to Moodle, Drupal or WordPress
//   DIST/h5p/                    the same files extracted: the folder a static H5P player
//                                (h5p-standalone) takes as h5pJsonPath
// Both hold:
//   h5p.json                     the package: title, language, main library, embed type
//   content/content.json         the content's parameters (the paper's Fig. 6 baseball)
//   H5P.ProjectileWidget-1.0/    the library: library.json, semantics.json (the editor's
//     fields, ranges and defaults from www/js/schema.js, labels from the catalogs),
//     language/<code>.json (the editor's labels in the other languages),
//     projectile-widget-h5p.js and .css (xtask/npm/h5p/: the classic-script runnable that
//     H5P loads) and projectile-widget.js (the ES module it imports).
// H5P hosts accept only whitelisted file types (no .wasm): the wasm travels as base64 inside
// projectile-widget.js. tests/e2e/h5p.test.mjs checks the zip and plays it with h5p-standalone.
import { mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { crc32, deflateRawSync } from "node:zlib";

const dist = process.argv[2];
if (!dist) {
  console.error("usage: node h5p.mjs DIST");
  process.exit(2);
}
const root = fileURLToPath(new URL("../../", import.meta.url));
const source = (rel) => import(pathToFileURL(join(root, rel)).href);
const { PARAMS, FLAGS, CHARTS } = await source("www/js/schema.js");
const { LOCALES } = await source("www/js/locales.js");
const { plainText } = await source("www/js/text.js");
const catalogs = Object.fromEntries(await Promise.all(LOCALES.map(async ({ code }) => [code, (await source(`www/i18n/${code}.js`)).default])));

const MACHINE = "H5P.ProjectileWidget";
const [MAJOR, MINOR] = [1, 0];
const LIBRARY = `${MACHINE}-${MAJOR}.${MINOR}`;
// Hosts replace an installed library only by a higher patchVersion: follow the crate's
// version (0.1.0 -> 100, 1.2.3 -> 10203), so every release of the widget updates it.
const crate = readFileSync(join(root, "Cargo.toml"), "utf8").match(/^version = "(\d+)\.(\d+)\.(\d+)"/m).slice(1).map(Number);
const PATCH = crate[0] * 10000 + crate[1] * 100 + crate[2];
const TITLE = "Projectile motion with quadratic drag";

// ---- the editor's fields -------------------------------------------------------------

/** A catalog's word in plain text: the catalogs' math notation removed (text.js plainText). */
const wordsOf = (code) => (key) => {
  const s = catalogs[code][key] ?? catalogs.en[key];
  if (typeof s !== "string") throw new Error(`catalog ${code}: no ${key}`);
  return plainText(s);
};
const sentence = (s) => `${s[0].toUpperCase()}${s.slice(1)}.`;
const places = (x) => (String(x).split(".")[1] || "").length;

/** semantics.json in one language (H5P's language files repeat its shape, translated). */
function semantics(code) {
  const t = wordsOf(code);
  const number = (x) => String(x).replace(".", t("number.decimal"));
  const param = (p) => ({
    name: p.name,
    type: "number",
    label: `${t(`param.${p.name}.label`)}, ${t(`unit.${p.unit}`)}`,
    description: sentence(t("check.range").replace("{min}", number(p.page.min)).replace("{max}", number(p.page.max)).replace("{unit}", t(`unit.${p.unit}`))),
    min: p.page.min,
    max: p.page.max,
    default: p.default,
    // No `step`: H5P's PHP validator takes it modulo as an integer (0.5 would divide by
    // zero). Without `decimals` the editor accepts integers only; log-scale k keeps 2 more.
    decimals: Math.max(2, places(p.default), places(p.step), places(p.page.min) + (p.log ? 2 : 0)),
  });
  const flag = (name) => ({ name, type: "boolean", label: t(`flag.${name}`), default: false });
  return [
    { name: "launch", type: "group", label: t("controls.heading"), importance: "high", expanded: true, fields: [...PARAMS.map(param), ...FLAGS.map(flag)] },
    { name: "charts", type: "group", label: t("charts.aria"), importance: "medium", expanded: true,
      fields: CHARTS.map((c) => ({ name: c, type: "boolean", label: t(`chart.${c}.title`), default: true })) },
    { name: "locale", type: "select", label: t("locale.label"), importance: "low", default: "en",
      options: LOCALES.map((l) => ({ value: l.code, label: l.name })) },
  ];
}

// ---- the package ---------------------------------------------------------------------

const json = (v) => Buffer.from(`${JSON.stringify(v, null, 2)}\n`);
const fig6 = { v0: 55, theta0: 30, k: 0.000625, g: 9.81, h0: 0, ...Object.fromEntries(FLAGS.map((f) => [f, false])) };
const entry = readFileSync(join(root, "xtask/npm/h5p/projectile-widget-h5p.js"));
if (!entry.includes(`"${LIBRARY}"`)) throw new Error(`xtask/npm/h5p/projectile-widget-h5p.js must name ${LIBRARY}`);

// [path in the package, bytes]: h5p.json first, forward slashes, no directory entries.
const files = [
  ["h5p.json", json({
    title: TITLE,
    language: "en",
    mainLibrary: MACHINE,
    // An iframe keeps the host page's CSS and the widget's apart; H5P sizes the frame
    // from the runnable's "resize" events.
    embedTypes: ["iframe"],
    license: "U",
    preloadedDependencies: [{ machineName: MACHINE, majorVersion: MAJOR, minorVersion: MINOR }],
  })],
  ["content/content.json", json({ launch: fig6, charts: Object.fromEntries(CHARTS.map((c) => [c, true])), locale: "en" })],
  [`${LIBRARY}/library.json`, json({
    title: TITLE,
    description: "Projectile trajectories under quadratic air drag: the paper's analytic formulas against RK4 and an exact quadrature, drawn on canvases (WebAssembly).",
    machineName: MACHINE,
    majorVersion: MAJOR,
    minorVersion: MINOR,
    patchVersion: PATCH,
    runnable: 1,
    license: "MIT",
    embedTypes: ["iframe"],
    coreApi: { majorVersion: 1, minorVersion: 19 },
    preloadedJs: [{ path: "projectile-widget-h5p.js" }],
    preloadedCss: [{ path: "projectile-widget-h5p.css" }],
  })],
  [`${LIBRARY}/semantics.json`, json(semantics("en"))],
  ...LOCALES.filter((l) => l.code !== "en").map((l) => [`${LIBRARY}/language/${l.code}.json`, json({ semantics: semantics(l.code) })]),
  [`${LIBRARY}/projectile-widget-h5p.js`, entry],
  [`${LIBRARY}/projectile-widget-h5p.css`, readFileSync(join(root, "xtask/npm/h5p/projectile-widget-h5p.css"))],
  [`${LIBRARY}/projectile-widget.js`, readFileSync(join(dist, "standalone/projectile-widget.js"))],
];

/** A standard zip (PKZIP 2.0: deflate or store, no directory entries, fixed 1980 dates). */
function zip(entries) {
  const locals = [];
  const centrals = [];
  let offset = 0;
  for (const [name, data] of entries) {
    const deflated = deflateRawSync(data, { level: 9 });
    const [method, body] = deflated.length < data.length ? [8, deflated] : [0, data];
    const nameBytes = Buffer.from(name, "utf8");
    const common = Buffer.alloc(26); // version needed .. extra length, shared by both headers
    common.writeUInt16LE(20, 0); // version needed: 2.0
    common.writeUInt16LE(0, 2); // flags
    common.writeUInt16LE(method, 4);
    common.writeUInt16LE(0, 6); // time 00:00
    common.writeUInt16LE((0 << 9) | (1 << 5) | 1, 8); // date 1980-01-01
    common.writeUInt32LE(crc32(data), 10);
    common.writeUInt32LE(body.length, 14);
    common.writeUInt32LE(data.length, 18);
    common.writeUInt16LE(nameBytes.length, 22);
    common.writeUInt16LE(0, 24); // extra length
    const local = Buffer.concat([u32(0x04034b50), common, nameBytes, body]);
    const tail = Buffer.alloc(10); // comment length, disk, internal and external attributes
    centrals.push(Buffer.concat([u32(0x02014b50), u16(20), common, tail, u32(offset), nameBytes]));
    locals.push(local);
    offset += local.length;
  }
  const directory = Buffer.concat(centrals);
  const end = Buffer.alloc(22);
  end.writeUInt32LE(0x06054b50, 0);
  end.writeUInt16LE(entries.length, 8);
  end.writeUInt16LE(entries.length, 10);
  end.writeUInt32LE(directory.length, 12);
  end.writeUInt32LE(offset, 16);
  return Buffer.concat([...locals, directory, end]);
}
function u16(n) {
  const b = Buffer.alloc(2);
  b.writeUInt16LE(n);
  return b;
}
function u32(n) {
  const b = Buffer.alloc(4);
  b.writeUInt32LE(n);
  return b;
}

const h5p = zip(files);
writeFileSync(join(dist, "projectile-widget.h5p"), h5p);
const extracted = join(dist, "h5p");
rmSync(extracted, { recursive: true, force: true });
for (const [name, data] of files) {
  mkdirSync(dirname(join(extracted, name)), { recursive: true });
  writeFileSync(join(extracted, name), data);
}
console.log(`projectile-widget.h5p ${h5p.length} bytes (${files.length} files; extracted in h5p/)`);
