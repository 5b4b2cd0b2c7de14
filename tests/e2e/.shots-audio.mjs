import { chromium } from "playwright-core";
const base = "http://127.0.0.1:8102/";
const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ["--no-sandbox", "--disable-gpu", "--disable-background-networking"] });
const sizes = { phone: [360, 740], tablet: [768, 1024], projector: [1024, 768], desktop: [1440, 900] };
const only = process.argv[2];
for (const [name, [w, h]] of Object.entries(sizes)) {
  if (only && only !== name) continue;
  for (const scheme of ["light", "dark"]) {
    const ctx = await browser.newContext({ viewport: { width: w, height: h }, colorScheme: scheme, reducedMotion: name === "tablet" ? "reduce" : "no-preference" });
    const page = await ctx.newPage();
    page.on("pageerror", (e) => console.log("pageerror", e));
    await page.goto(base);
    await page.waitForSelector('html[data-app="ready"]');
    await page.click('[data-action="audio"]');
    await page.waitForSelector("[data-audio]:not([hidden])");
    await page.waitForTimeout(300);
    const flight = await page.$(".flight");
    await flight.scrollIntoViewIfNeeded();
    await page.evaluate(() => document.querySelector("figure.chart").scrollIntoView());
    await page.screenshot({ path: `/tmp/audio-shots/${name}-${scheme}-panel.png`, fullPage: false });
    await (await page.$("[data-audio]")).screenshot({ path: `/tmp/audio-shots/${name}-${scheme}-panel-only.png` });
    await page.keyboard.press("Escape");
    await page.focus("[data-audio-point]");
    await page.keyboard.press("?");
    await page.waitForSelector("dialog[open]");
    await page.waitForTimeout(200);
    await page.screenshot({ path: `/tmp/audio-shots/${name}-${scheme}-dialog.png` });
    await ctx.close();
  }
}
// the 900x600 iframe
{
  const ctx = await browser.newContext({ viewport: { width: 1000, height: 700 } });
  const page = await ctx.newPage();
  await page.goto(base);
  await page.setContent(`<iframe src="${base}?embed=1" width="900" height="600" style="border:1px solid #000"></iframe>`);
  const f = page.frames()[1];
  await f.waitForSelector('html[data-app="ready"]');
  await f.click('[data-action="audio"]');
  await f.waitForSelector("[data-audio]:not([hidden])");
  await f.evaluate(() => document.querySelector("[data-audio]").scrollIntoView());
  await page.screenshot({ path: `/tmp/audio-shots/iframe-panel.png` });
  await f.click('[data-action="shortcuts"]');
  await f.waitForSelector("dialog[open]");
  await page.screenshot({ path: `/tmp/audio-shots/iframe-dialog.png` });
  await ctx.close();
}
await browser.close();
