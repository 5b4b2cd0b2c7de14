// node xtask/npm/pack.mjs DIST: the page and widget.js as bundles, from the files
// `cargo xtask dist` has copied into DIST (run after bundle.mjs, before minify.mjs).
//
// The sources stay small modules (www/js/); a browser loading them pays a request and a
// module record for each of 27, and gzip compresses each on its own (29 KB against 21 KB
// for the same code in one file). Here esbuild bundles, with code splitting:
//   DIST/js/shared-HASH.js  widget.js and its modules, the English catalog among them;
//   DIST/js/page.js         the page's own code (app.js), which DIST/index.html loads,
//                           with two preloads in place of 28;
//   DIST/js/widget.js       widget.js's exports, from the shared chunk; DIST/widget.js
//                           re-exports it, so course pages keep importing widget.js.
// They live in DIST/js/, where the modules did, so every path they resolve at run time
// (new URL("../widget.css", import.meta.url), the glue in ../pkg/, another language in
// ../i18n/) means what it meant. The glue, the other catalogs and every catalog of the words
// shown on first use (../i18n-more/) stay separate files:
// the glue is loaded once the DOM is built, a catalog only in its language. The single
// modules stay in DIST/js/ for scripts that import one of them, and for the code loaded on
// first use (js/demand.js): a dynamic import("./x.js") stays one, of DIST/js/x.js (with
// its own imports: stateless helpers such as format.js), not a chunk of the bundle. As
// chunks, every helper both the page and a later module use would become a chunk of its
// own that the page loads at once (two more files, +651 B gzipped, when it was tried).
import { readFileSync, writeFileSync } from "node:fs";
import { join, relative, resolve } from "node:path";
import { build } from "esbuild";

const dist = process.argv[2];
if (!dist) {
  console.error("usage: node pack.mjs DIST");
  process.exit(2);
}
const jsDir = resolve(dist, "js");
/** `to` relative to the folder `from`, with forward slashes (a URL path). */
const rel = (from, to) => relative(from, resolve(to)).split("\\").join("/");

/** The glue, and another language's catalog, stay files of their own, loaded from DIST/js/. */
const keepApart = {
  name: "keep-apart",
  setup(build) {
    build.onResolve({ filter: /^\.\/[\w-]+\.js$/ }, (args) =>
      (args.kind === "dynamic-import" && args.importer.startsWith(jsDir) ? { path: args.path, external: true } : undefined));
    build.onResolve({ filter: /(^|\/)pkg\/[^/]+\.js$/ }, (args) => {
      let path = rel(jsDir, resolve(args.resolveDir, args.path));
      if (!path.startsWith(".")) path = `./${path}`;
      return { path, external: true };
    });
    // esbuild would bundle every catalog that `import(`../i18n/${code}.js`)` can reach (the
    // self-contained builds want that); here it becomes an import of a URL esbuild leaves alone.
    build.onLoad({ filter: /[\/]js[\/]text\.js$/ }, (args) => {
      let source = readFileSync(args.path, "utf8");
      // The same for the first-use words (../i18n-more/), English's too: no catalog in the bundle.
      for (const dir of ["i18n", "i18n-more"]) {
        const from = `import(\`../${dir}/\${code}.js\`)`;
        if (!source.includes(from)) throw new Error(`js/text.js changed: ${from} not found`);
        source = source.replace(from, `import(new URL(\`../${dir}/\${code}.js\`, import.meta.url).href)`);
      }
      return { contents: source, loader: "js" };
    });
  },
};

// One build with two entries and code splitting: what both share (the widget and its modules)
// is one chunk, so a page script that also imports widget.js gets the very module instances
// the page runs (one wasm, one restart count), not a second copy.
const result = await build({
  entryPoints: { page: join(dist, "app.js"), widget: join(dist, "widget.js") },
  bundle: true,
  splitting: true,
  format: "esm",
  minify: true,
  charset: "utf8",
  legalComments: "none",
  plugins: [keepApart],
  outdir: jsDir,
  entryNames: "[name]",
  chunkNames: "shared-[hash]",
  metafile: true,
  logLevel: "warning",
});
const outputs = Object.entries(result.metafile.outputs).map(([file, o]) => ({ file: rel(resolve(dist), file), ...o }));
const page = outputs.find((o) => o.file === "js/page.js");
const chunks = page.imports.filter((i) => !i.external && i.kind === "import-statement").map((i) => rel(resolve(dist), i.path));
for (const o of outputs) {
  const apart = [...new Set(o.imports.filter((i) => i.external).map((i) => i.path))];
  console.log(`packed ${o.file}: ${Object.keys(o.inputs).length} modules${apart.length ? `; apart: ${apart.join(", ")}` : ""}`);
}
writeFileSync(join(dist, "widget.js"), 'export * from "./js/widget.js";\n');

// index.html: the page's bundle in place of app.js and the 28 module preloads.
const html = readFileSync(join(dist, "index.html"), "utf8");
const preloads = /^[ \t]*<link rel="modulepreload" href="(?:widget|js\/[\w-]+|i18n\/en)\.js">\n/gm;
const found = html.match(preloads)?.length ?? 0;
if (found < 2 || !html.includes('<script type="module" src="app.js"></script>')) {
  throw new Error("index.html changed: its module preloads or its app.js script were not found");
}
let first = true;
const packed = html
  .replace(preloads, (line) => {
    if (!first) return "";
    first = false;
    return ["js/page.js", ...chunks].map((href) => line.replace(/href="[^"]+"/, `href="${href}"`)).join("");
  })
  .replace('<script type="module" src="app.js"></script>', '<script type="module" src="js/page.js"></script>')
  // Comments and indentation are for the source's reader (179 B of the default page, gzipped);
  // the page has no <pre>, and its one <textarea> is empty.
  .replace(/<!--.*?-->\s*/gs, "")
  .replace(/\n\s+/g, "\n");
writeFileSync(join(dist, "index.html"), packed);
console.log(`index.html: ${found} module preloads -> ${1 + chunks.length} (js/page.js, ${chunks.join(", ")})`);
