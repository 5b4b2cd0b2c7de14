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
import { zipSync } from "fflate";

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
// Each language's words: the first view's (www/i18n/), those shown on first use (www/i18n-more/)
// and the challenge's (www/i18n-task/: the task fields).
const catalogs = Object.fromEntries(await Promise.all(LOCALES.map(async ({ code }) => [code, {
  ...(await source(`www/i18n/${code}.js`)).default,
  ...(await source(`www/i18n-more/${code}.js`)).default,
  ...(await source(`www/i18n-task/${code}.js`)).default,
}])));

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
  // The task's fields: each shown only where it applies (H5P's showWhen widget, an editor
  // dependency: H5PEditor.ShowWhen). Their names are the task settings of www/js/task.js.
  const when = (field, equals) => ({ widget: "showWhen", showWhen: { rules: [{ field, equals }] } });
  const both = (field, equals) => ({ widget: "showWhen", showWhen: { type: "and", rules: [{ field: "task", equals: "hit" }, { field, equals }] } });
  const choice = (name, prefix, values, more = {}) => ({
    name, type: "select", label: t(`editor.${name}`), default: values[0], options: values.map((v) => ({ value: v, label: t(`${prefix}.${v}`) })), ...more,
  });
  const whole = (name, min, max, dflt, more = {}) => ({ name, type: "number", label: t(`editor.${name}`), min, max, ...(dflt === undefined ? {} : { default: dflt }), ...more });
  const metres = (name, min, dflt) => ({ name, type: "number", label: t(`editor.target.${name}`), min, max: 100000, default: dflt, decimals: 1 });
  const band = (n) => ({ name: `band${n}`, type: "number", label: t(`editor.band${n}`), min: 0.01, max: 100, decimals: 2, optional: true });
  const task = {
    name: "task", type: "group", label: t("editor.task"), importance: "high", expanded: true, fields: [
      { name: "task", type: "select", label: t("editor.task"), description: t("editor.task.description"), default: "none",
        options: ["none", "hit", "predict", "best-angle"].map((v) => ({ value: v, label: t(v === "none" ? "editor.task.none" : `task.${v}.title`) })) },
      choice("given", "editor.given", ["v0", "theta0"], when("task", "hit")),
      choice("quantity", "editor.quantity", ["range", "apex", "time"], when("task", "predict")),
      { name: "random", type: "boolean", label: t("editor.random"), description: t("editor.random.description"), default: true, ...when("task", "hit") },
      whole("seed", 0, 4294967295, 1, both("random", true)),
      { name: "target", type: "group", label: t("editor.target"), expanded: true, ...both("random", false), fields: [metres("x", 0.1, 100), metres("y", -100000, 0), metres("r", 0.1, 4)] },
      // Left empty, the task's own default (challenge-score.js: 3 tries, 1 star; 1 try to
      // predict; 3 stars for the best angle).
      whole("tries", 1, 20, undefined, { optional: true, description: t("editor.tries.description"), ...when("task", ["hit", "predict", "best-angle"]) }),
      whole("pass", 1, 3, undefined, { optional: true, description: t("editor.pass.description"), ...when("task", ["hit", "predict", "best-angle"]) }),
      { name: "bands", type: "group", label: t("editor.bands"), description: t("editor.bands.description"), ...when("task", ["predict", "best-angle"]),
        fields: [band(3), band(2), band(1)] },
    ],
  };
  const lock = { name: "lock", type: "group", label: t("editor.lock"), description: t("editor.lock.description"), importance: "low",
    fields: PARAMS.map((p) => ({ name: p.name, type: "boolean", label: `${t(`param.${p.name}.label`)}, ${t(`unit.${p.unit}`)}`, default: false })) };
  return [
    { name: "launch", type: "group", label: t("controls.heading"), importance: "high", expanded: true, fields: [...PARAMS.map(param), ...FLAGS.map(flag)] },
    task,
    lock,
    { name: "charts", type: "group", label: t("charts.aria"), importance: "medium", expanded: true,
      fields: CHARTS.map((c) => ({ name: c, type: "boolean", label: t(`chart.${c}.title`), default: true })) },
    { name: "locale", type: "select", label: t("locale.label"), importance: "low", default: "en",
      options: LOCALES.map((l) => ({ value: l.code, label: l.name })) },
  ];
}

// ---- the package ---------------------------------------------------------------------

const json = (v) => Buffer.from(`${JSON.stringify(v, null, 2)}\n`);
// The paper's Fig. 6 launch: V0 = 55 m/s at 30°, every other parameter at its default.
const fig6 = {
  ...Object.fromEntries(PARAMS.map((p) => [p.name, p.default])), v0: 55, theta0: 30,
  ...Object.fromEntries(FLAGS.map((f) => [f, false])),
};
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
    // The editor's showWhen widget (the task's fields); every H5P host that has Course
    // Presentation or Interactive Video has it installed.
    editorDependencies: [{ machineName: "H5PEditor.ShowWhen", majorVersion: 1, minorVersion: 0 }],
    preloadedJs: [{ path: "projectile-widget-h5p.js" }],
    preloadedCss: [{ path: "projectile-widget-h5p.css" }],
  })],
  [`${LIBRARY}/semantics.json`, json(semantics("en"))],
  ...LOCALES.filter((l) => l.code !== "en").map((l) => [`${LIBRARY}/language/${l.code}.json`, json({ semantics: semantics(l.code) })]),
  [`${LIBRARY}/projectile-widget-h5p.js`, entry],
  [`${LIBRARY}/projectile-widget-h5p.css`, readFileSync(join(root, "xtask/npm/h5p/projectile-widget-h5p.css"))],
  [`${LIBRARY}/projectile-widget.js`, readFileSync(join(dist, "standalone/projectile-widget.js"))],
];

/** The zip (fflate): every file deflated at level 9 (they are all text), with a fixed date
 * (1980-01-01) so that the same files give the same bytes. */
function zip(entries) {
  const options = { level: 9, mtime: new Date(1980, 0, 1) };
  return Buffer.from(zipSync(Object.fromEntries(entries.map(([name, data]) => [name, [data, options]]))));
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
