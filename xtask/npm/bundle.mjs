// node xtask/npm/bundle.mjs DIST: the self-contained builds, from the files `cargo xtask dist`
// has just put in DIST (www/ and pkg/), each one ES module with the wasm (base64) and the
// widget's CSS inside, and every catalog:
//   DIST/standalone/projectile-widget.js   mount, solve, <projectile-widget>; loads nothing
//   DIST/projectile-widget.html            the whole page in one file: opens from file://
//                                          offline; its CSP allows exactly its inline script
//                                          and style (sha256 hashes), no 'unsafe-inline'
import { createHash } from "node:crypto";
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { build, buildSync, transformSync } from "esbuild";

const dist = process.argv[2];
if (!dist) {
  console.error("usage: node bundle.mjs DIST");
  process.exit(2);
}
const read = (rel) => readFileSync(join(dist, rel));
const define = {
  __PW_INLINE_WASM__: JSON.stringify(read("pkg/projectile_widget_bg.wasm").toString("base64")),
  __PW_INLINE_CSS__: JSON.stringify(buildSync({ stdin: { contents: read("widget.css").toString(), loader: "css" }, minify: true, write: false, charset: "utf8" }).outputFiles[0].text),
};
// Recovery after a wasm trap (www/js/wasm.js) needs a fresh copy of the wasm-bindgen glue,
// which keeps one instance per copy. A bundle cannot import a file again, and the offline
// page's CSP refuses blob: and data: scripts, so each bundle carries the glue a second time
// as a function, __PW_MAKE_GLUE__, that evaluates a new copy on each call (the glue as an
// IIFE inside it; import.meta is unused there: the wasm is given as bytes).
const glue = read("pkg/projectile_widget.js").toString();
if (glue.split("import.meta.url").length !== 2) throw new Error("the glue no longer uses import.meta.url once");
const iife = transformSync(glue.replace("import.meta.url", "undefined"), { format: "iife", globalName: "glue", loader: "js", logLevel: "warning" }).code;
const scratch = mkdtempSync(join(tmpdir(), "pw-bundle-"));
const factory = join(scratch, "glue-factory.js");
writeFileSync(factory, `export function __PW_MAKE_GLUE__() {\n${iife}\nreturn glue;\n}\n`);
// The lab and the literature's models (js/lab.js, js/lab-panel.js, js/models.js,
// js/models-panel.js and their wasm module, loaded on first use) are not in the
// self-contained builds, which carry one wasm inline: a stub takes their place, whose every
// export rejects with reason "unavailable" (the page says so; docs/lab.md; solve() then has
// no `models`).
const noLab = {
  name: "no-lab",
  setup(b) {
    b.onResolve({ filter: /(^|\/)(lab|models)(-panel)?\.js$/ }, () => ({ path: "no-lab", namespace: "no-lab" }));
    b.onLoad({ filter: /.*/, namespace: "no-lab" }, () => ({
      contents: `const no = () => Promise.reject(Object.assign(new Error("The lab and the models are not part of this self-contained build: they need the full page (dist/index.html)."), { param: "lab", reason: "unavailable" }));
export const openLab = no, fit = no, parseTable = no, sampleTable = no, loadLab = no, openModels = no, estimates = no;`,
      loader: "js",
    }));
  },
};
const bundle = async (entry) => (await build({
  entryPoints: [join(dist, entry)],
  bundle: true,
  format: "esm",
  minify: true,
  charset: "utf8",
  legalComments: "none",
  define,
  inject: [factory],
  plugins: [noLab],
  write: false,
  logLevel: "warning",
})).outputFiles[0].text;

process.on("exit", () => rmSync(scratch, { recursive: true, force: true }));
mkdirSync(join(dist, "standalone"), { recursive: true });
const standalone = await bundle("widget.js");
writeFileSync(join(dist, "standalone/projectile-widget.js"), standalone);

// The offline page: index.html with its script and stylesheets inlined.
const sha = (s) => `'sha256-${createHash("sha256").update(s, "utf8").digest("base64")}'`;
const app = (await bundle("app.js")).replace(/<\/script/gi, "<\\/script");
const style = buildSync({ stdin: { contents: read("style.css").toString(), loader: "css" }, minify: true, write: false, charset: "utf8" }).outputFiles[0].text;
const csp = `default-src 'none'; script-src ${sha(app)} 'wasm-unsafe-eval'; style-src ${sha(style)}; img-src data: blob:; base-uri 'none'; form-action 'none'`;
/** `s` with `re` replaced; an index.html that no longer has it is an error, not a page without a CSP. */
const must = (s, re, by, what) => {
  if (!re.test(s)) throw new Error(`index.html changed: ${what} not found`);
  return s.replace(re, by);
};
let html = read("index.html").toString().replace(/\s*<link rel="(?:modulepreload|preload|stylesheet)"[^>]*>/g, "");
html = must(html, /<meta http-equiv="Content-Security-Policy" content="[^"]*">/, () => `<meta http-equiv="Content-Security-Policy" content="${csp}">`, "the CSP");
html = must(html, /<script type="module" src="app.js"><\/script>/, () => `<style>${style}</style>\n  <script type="module">${app}</script>`, "the app.js script");
if (/<link rel="stylesheet"|src="app.js"/.test(html)) throw new Error("the offline page still loads a file");
writeFileSync(join(dist, "projectile-widget.html"), html);
console.log(`standalone/projectile-widget.js ${Buffer.byteLength(standalone)} bytes; projectile-widget.html ${Buffer.byteLength(html)} bytes`);
