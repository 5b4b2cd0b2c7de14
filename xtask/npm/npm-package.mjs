// node xtask/npm/npm-package.mjs DIST: DIST/npm/, an npm-ready ES module made of the
// self-contained build (DIST/standalone/projectile-widget.js: mount, solve and the
// <projectile-widget> element, with the wasm, the CSS and every catalog inside). `npm pack`
// in DIST/npm/ makes the tarball; nothing there needs a bundler or a network.
import { copyFileSync, mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";

const dist = process.argv[2];
if (!dist) {
  console.error("usage: node npm-package.mjs DIST");
  process.exit(2);
}
const root = fileURLToPath(new URL("../../", import.meta.url));
const cargo = readFileSync(join(root, "Cargo.toml"), "utf8");
const field = (name) => cargo.match(new RegExp(`^${name} = "([^"]*)"`, "m"))[1];

const out = join(dist, "npm");
rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });
copyFileSync(join(dist, "standalone/projectile-widget.js"), join(out, "projectile-widget.js"));
const pkg = {
  name: "projectile-widget",
  version: field("version"),
  description: field("description"),
  license: field("license"),
  type: "module",
  exports: { ".": "./projectile-widget.js" },
  main: "./projectile-widget.js",
  files: ["projectile-widget.js", "README.md"],
  // Importing the module defines <projectile-widget>.
  sideEffects: true,
  keywords: ["physics", "projectile", "air drag", "webassembly", "custom element", "education"],
};
writeFileSync(join(out, "package.json"), `${JSON.stringify(pkg, null, 2)}\n`);
writeFileSync(join(out, "README.md"), `# projectile-widget

Projectile trajectories under quadratic air drag (Chudinov, Eltyshev, Barykin): the paper's
analytic formulas beside RK4 and an exact quadrature, drawn on canvases. One ES module with
the WebAssembly, the CSS and five languages inside: it makes no request of its own.

\`\`\`js
import { mount, solve } from "projectile-widget";   // also defines <projectile-widget>
const w = mount(document.querySelector("#here"), { v0: 55, theta0: 30, locale: "de" });
const s = await solve({ v0: 120, theta0: 45, k: 0.000625 });   // s.asymptote.exact = 294.74
\`\`\`

\`\`\`html
<projectile-widget v0="55" theta0="30" charts="trajectory,sweep"></projectile-widget>
\`\`\`

The page's Content-Security-Policy needs \`script-src 'self' 'wasm-unsafe-eval'\`.
License: ${pkg.license}.
`);
console.log(`npm/ ${pkg.name}@${pkg.version}`);
