// Headless screenshots for a visual check (not a test):
//   BASE_URL=http://127.0.0.1:8123/ node tests/e2e/screenshots.mjs [out-dir]
// Writes main-1280.png (also the docs/screenshot.png candidate), main-360.png,
// embed-360.png, dark-1280.png, probe.png, alert.png and the models panel with a path
// drawn and its map (models-1280.png, models-360.png, models-dark-1024.png); long pages are also cut
// into -0, -1, … tiles of 1100 px for viewing.
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { gotoReady, openPage, setup } from "./lib.mjs";

const out = process.argv[2] || "/tmp/projectile-shots";
mkdirSync(out, { recursive: true });
const env = await setup();

async function shot(name, { width = 1280, height = 900, scheme = "light", path = "", act, tiles = false, clip } = {}) {
  const s = await openPage(env, { viewport: { width, height }, colorScheme: scheme, deviceScaleFactor: 1 });
  try {
    await gotoReady(env, s.page, path);
    if (act) await act(s.page);
    await s.page.waitForTimeout(700); // live summary, URL sync
    const file = join(out, `${name}.png`);
    if (clip) await s.page.screenshot({ path: file, clip: await clip(s.page) });
    else await s.page.screenshot({ path: file, fullPage: true });
    if (tiles) {
      const h = await s.page.evaluate(() => document.documentElement.scrollHeight);
      for (let y = 0, i = 0; y < h; y += 1100, i++) {
        await s.page.screenshot({ path: join(out, `${name}-${i}.png`), fullPage: true, clip: { x: 0, y, width, height: Math.min(1100, h - y) } });
      }
    }
    const { page: pe, console: ce } = s.problems;
    console.log(`${file}${pe.length || ce.length ? `  PROBLEMS: ${[...pe, ...ce].join("; ")}` : ""}`);
  } finally {
    await s.close();
  }
}

const figure = (sel) => async (page) => {
  const b = await page.locator(sel).boundingBox();
  return { x: Math.max(0, b.x - 8), y: Math.max(0, b.y - 8), width: b.width + 16, height: b.height + 16 };
};

await shot("main-1280");
await shot("main-360", { width: 360, tiles: true });
await shot("embed-360", { width: 360, path: "?embed=1", tiles: true });
await shot("dark-1280", { scheme: "dark" });
await shot("probe", {
  act: async (page) => {
    const b = await page.locator("canvas[data-chart=trajectory]").boundingBox();
    await page.mouse.move(b.x + b.width * 0.7, b.y + b.height * 0.4);
  },
  clip: figure("[data-figure=trajectory]"),
});
await shot("alert", {
  path: "?theta0=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E&k=1e9&g=NaN&view=%22%3E%3Cscript%3Ealert(1)%3C%2Fscript%3E",
  act: async (page) => {
    await page.fill("input[type=text][name=v0]", "-5");
  },
  clip: async (page) => ({ x: 0, y: 0, width: 1280, height: 900 }),
});
/** The models panel open, Chudinov 2014's path drawn, the map computed (js/models-panel.js). */
const models = async (page) => {
  await page.click('[data-action="models"]');
  await page.waitForSelector("[data-models]:not([hidden])");
  await page.check('[data-models-overlay] input[value="chudinov2014"]');
  await page.click("[data-models-map] > summary");
  await page.waitForSelector("[data-models][data-map-ready]", { timeout: 60000 });
};
await shot("models-1280", { act: models, tiles: true });
await shot("models-360", { width: 360, act: models, tiles: true });
await shot("models-dark-1024", { width: 1024, height: 768, scheme: "dark", act: models, tiles: true });
await env.close();
