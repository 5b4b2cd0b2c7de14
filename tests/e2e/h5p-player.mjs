// A real H5P player, h5p-standalone, on the package's extracted folder (dist/h5p/): the
// page that runs it, copied under dist/ (the server serves only dist/), and play(), which
// opens it on one copy of the package. Used by h5p.test.mjs and h5p-grade.test.mjs, each
// in a folder of its own. No CSP: the player writes its iframe with inline scripts.
import assert from "node:assert/strict";
import { cpSync, mkdirSync, rmSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { fileURLToPath } from "node:url";

export const ROOT = fileURLToPath(new URL("../../", import.meta.url));
export const DIST = join(ROOT, "dist");
export const LIBRARY = "H5P.ProjectileWidget-1.0";
const PLAYER = fileURLToPath(new URL("node_modules/h5p-standalone/dist/", import.meta.url));

/** The player and its page in dist/NAME/; returns a function that copies the package to dist/NAME/FOLDER with `content`. */
export function playerIn(name) {
  const dir = join(DIST, name);
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  cpSync(PLAYER, join(dir, "player"), { recursive: true });
  writeFileSync(join(dir, "index.html"), `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>H5P player test</title><link rel="icon" href="data:,">
<script src="player/main.bundle.js"></script></head>
<body><div id="h5p"></div>
<script>
  const folder = new URLSearchParams(location.search).get("folder");
  window.played = new H5PStandalone.H5P(document.getElementById("h5p"), {
    h5pJsonPath: "./" + folder,
    frameJs: "./player/frame.bundle.js",
    frameCss: "./player/styles/h5p.css",
  }).then(() => true, (e) => String(e));
</script></body></html>
`);
  /** A copy of dist/h5p/ in dist/NAME/FOLDER, with `content` (an object) as its content.json if given. */
  return (folder, content) => {
    cpSync(join(DIST, "h5p"), join(dir, folder), { recursive: true });
    if (content) writeFileSync(join(dir, folder, "content/content.json"), JSON.stringify(content));
  };
}

/** Open the player of dist/NAME/ on FOLDER; the frame once the widget is drawn, and the requests made. */
export async function play(env, s, name, folder) {
  const requests = [];
  s.page.on("request", (r) => requests.push(new URL(r.url()).pathname));
  await s.page.goto(new URL(`${name}/index.html?folder=${folder}`, env.baseUrl).href);
  assert.equal(await s.page.waitForFunction(() => window.played).then((h) => h.jsonValue()), true);
  const frame = await (await s.page.waitForSelector("iframe.h5p-iframe")).contentFrame();
  await frame.waitForSelector('.h5p-projectile-widget .pw[data-state="ready"]', { timeout: 20000 });
  return { frame, requests };
}
