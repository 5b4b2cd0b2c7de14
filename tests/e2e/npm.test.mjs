// The npm-ready module: `npm pack` in dist/npm/ succeeds, the tarball installs into a
// scratch folder, and a page that imports the installed package (by its bare name, as a
// bundler or an import map resolves it) draws a launch and solves one.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdirSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { useEnv, withPage } from "./lib.mjs";

const env = useEnv();
const DIST = fileURLToPath(new URL("../../dist/", import.meta.url));

test("npm pack succeeds and a page importing the installed package works", () => {
  const scratch = join(DIST, "npm-test");
  rmSync(scratch, { recursive: true, force: true });
  mkdirSync(scratch, { recursive: true });
  const npm = (args, cwd) => execFileSync("npm", [...args, "--no-audit", "--no-fund", "--loglevel=error"], { cwd, encoding: "utf8" });
  const packed = JSON.parse(npm(["pack", "--json", "--pack-destination", scratch], join(DIST, "npm")));
  assert.equal(packed[0].name, "projectile-widget");
  assert.deepEqual(packed[0].files.map((f) => f.path).sort(), ["README.md", "package.json", "projectile-widget.js"]);
  const tarball = readdirSync(scratch).find((f) => f.endsWith(".tgz"));
  writeFileSync(join(scratch, "package.json"), JSON.stringify({ name: "scratch", private: true }));
  npm(["install", `./${tarball}`], scratch);
  writeFileSync(join(scratch, "index.html"), `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>npm package test</title><link rel="icon" href="data:,">
<script type="importmap">{ "imports": { "projectile-widget": "./node_modules/projectile-widget/projectile-widget.js" } }</script>
<script type="module" src="page.js"></script></head>
<body><div id="here"></div><projectile-widget id="el" v0="70" theta0="30" charts="trajectory"></projectile-widget></body></html>`);
  writeFileSync(join(scratch, "page.js"), `import { mount, solve } from "projectile-widget";
const w = mount(document.getElementById("here"), { v0: 55, theta0: 30, charts: ["trajectory"] });
window.result = Promise.all([w.ready, solve({ v0: 120, theta0: 45, k: 0.000625 })]);
`);
  return withPage(env, {}, async ({ page }) => {
    await page.goto(new URL("npm-test/index.html", env.baseUrl).href);
    await page.waitForFunction(() => window.result !== undefined);
    const [ready, s] = await page.evaluate(async () => {
      const [ok, sol] = await window.result;
      return [ok, sol.asymptote.exact];
    });
    assert.equal(ready, true);
    assert.ok(Math.abs(s - 294.7416) < 1e-3, `${s}`);
    assert.equal(await page.textContent('#here [data-readout="asymptote.analytic"]'), "225.5");
    await page.waitForFunction(() => document.getElementById("el").dataset.state === "ready");
  });
});
