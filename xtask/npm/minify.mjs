// node xtask/npm/minify.mjs DIR: minify every .js and .css file under DIR in place with
// esbuild, file by file (no bundling, so every module keeps its path and its imports),
// keeping non-ASCII text as UTF-8. Run by `cargo xtask dist`.
import { readdirSync, readFileSync, writeFileSync } from "node:fs";
import { extname, join } from "node:path";
import { transformSync } from "esbuild";

const dir = process.argv[2];
if (!dir) {
  console.error("usage: node minify.mjs DIR");
  process.exit(2);
}
const files = readdirSync(dir, { recursive: true }).map((f) => join(dir, String(f)))
  .filter((f) => [".js", ".mjs", ".css"].includes(extname(f)));
let before = 0;
let after = 0;
for (const file of files) {
  const source = readFileSync(file, "utf8");
  const loader = extname(file) === ".css" ? "css" : "js";
  const { code } = transformSync(source, { loader, minify: true, charset: "utf8", format: loader === "js" ? "esm" : undefined, legalComments: "none" });
  writeFileSync(file, code);
  before += Buffer.byteLength(source);
  after += Buffer.byteLength(code);
}
console.log(`minified ${files.length} files: ${before} -> ${after} bytes`);
