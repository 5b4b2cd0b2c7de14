// Layout: the trajectory chart in the first screen everywhere the widget is used. A matrix of
// viewports (one page, resized) and of iframes (with and without embed=1, and the page's own
// embed snippet in a 760 and a 1000 px column): for each, the trajectory's top is in the first
// screen with at least 40 % of its canvas visible, it is the widest chart whenever the charts
// stand in two columns or more, V0 and θ0 are beside it or directly under it, and nothing
// sticks out sideways.
import { test } from "node:test";
import assert from "node:assert/strict";
import { writeFileSync } from "node:fs";
import { gotoReady, openPage, useEnv } from "./lib.mjs";

const env = useEnv();

const VIEWPORTS = [[320, 568], [360, 740], [768, 1024], [1024, 768], [1100, 800], [1150, 800], [1219, 800],
  [1280, 800], [1440, 900], [1920, 1080], [2560, 1440]];
const FRAMES = [[600, 400], [700, 500], [900, 600]];

/** The layout as the document in `frame` (a Page or a Frame) sees it, in its own viewport. */
function measure(frame) {
  return frame.evaluate(() => {
    const box = (el) => {
      const r = el.getBoundingClientRect();
      return { left: r.left, top: r.top, right: r.right, bottom: r.bottom, width: r.width, height: r.height };
    };
    const vw = document.documentElement.clientWidth;
    const vh = document.documentElement.clientHeight;
    const canvas = box(document.querySelector('canvas[data-chart="trajectory"]'));
    const seen = Math.max(0, Math.min(canvas.bottom, vh) - Math.max(canvas.top, 0)) *
      Math.max(0, Math.min(canvas.right, vw) - Math.max(canvas.left, 0));
    const charts = Array.from(document.querySelectorAll("canvas[data-chart]"), (c) => ({ chart: c.dataset.chart, ...box(c) }));
    return {
      vw, vh, canvas,
      visible: seen / (canvas.width * canvas.height),
      charts,
      columns: new Set(charts.map((c) => Math.round(c.left))).size,
      // what stands between the chart and the sliders: controls of the chart, or of V0 itself
      between: Array.from(document.querySelectorAll("input, button, select, canvas"), (el) => {
        const b = el.getBoundingClientRect();
        return { el, b };
      }).filter(({ el, b }) => b.height > 0 && b.top >= canvas.bottom && b.top < document.querySelector('input[type=range][name="theta0"]').getBoundingClientRect().top &&
        !el.closest('[data-figure="trajectory"], [data-param="v0"], [data-param="theta0"]')).map(({ el }) => el.outerHTML.slice(0, 80)),
      v0: box(document.querySelector('input[type=range][name="v0"]')),
      theta0: box(document.querySelector('input[type=range][name="theta0"]')),
      scrollWidth: document.documentElement.scrollWidth,
    };
  });
}

/** The assertions of one size; `where` names it in the messages. */
function check(m, where) {
  const at = `${where}: ${JSON.stringify({ canvas: m.canvas, visible: m.visible, vh: m.vh })}`;
  assert.ok(m.canvas.top >= 0 && m.canvas.top < m.vh, `the trajectory starts in the first screen, ${at}`);
  assert.ok(m.visible >= 0.4, `at least 40 % of the trajectory's plot in the first screen, ${at}`);
  assert.ok(m.canvas.width >= 240, `the trajectory is at least 240 px wide, ${at}`);
  assert.ok(m.scrollWidth <= m.vw, `no horizontal overflow at ${where}: ${m.scrollWidth} > ${m.vw}`);
  const others = m.charts.filter((c) => c.chart !== "trajectory");
  for (const c of others) {
    if (m.columns >= 2) {
      assert.ok(m.canvas.width > c.width * 1.25, `${where}, ${m.columns} columns: the trajectory (${m.canvas.width} px) is the widest chart, ${c.chart} is ${c.width} px`);
    } else {
      assert.ok(m.canvas.width >= c.width - 0.5, `${where}, one column: the trajectory (${m.canvas.width} px) is as wide as ${c.chart} (${c.width} px)`);
    }
  }
  // V0 and θ0: beside the chart (to its right, level with it), or directly under it.
  for (const [name, s] of [["V0", m.v0], ["θ0", m.theta0]]) {
    const beside = s.left >= m.canvas.right && s.top < m.canvas.bottom;
    const under = s.top >= m.canvas.bottom && m.between.length === 0;
    assert.ok(beside || under, `${where}: the ${name} slider ${JSON.stringify(s)} is neither beside nor directly under the chart ${JSON.stringify(m.canvas)}; between them: ${m.between}`);
  }
}

/** Let a resize settle: layout, the ResizeObserver and the redraw it asks for. */
const settle = (frame) => frame.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));

test("viewports from 320×568 to 2560×1440: the trajectory in the first screen, the widest chart, V0 and θ0 beside or under it", async () => {
  const s = await openPage(env, { viewport: { width: 1280, height: 800 } });
  try {
    await gotoReady(env, s.page, "");
    for (const [width, height] of VIEWPORTS) {
      await s.page.setViewportSize({ width, height });
      await s.page.evaluate(() => window.scrollTo(0, 0));
      await settle(s.page);
      check(await measure(s.page), `${width}×${height}`);
    }
    s.assertClean();
  } finally {
    await s.close();
  }
});

/**
 * A host page of one iframe of `src` (relative to BASE_URL) in a column `width` wide, served
 * beside the widget (a page of another address space may not frame a local server).
 */
async function hostFrame(page, src, width, height) {
  writeFileSync(new URL("../../dist/layout-host.html", import.meta.url), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>host</title><link rel="icon" href="data:,"></head>
<body style="margin:0"><div style="width:${width}px"><iframe title="widget" src="${new URL(src, env.baseUrl).href}" width="100%" height="${height}" style="border:0;display:block"></iframe></div></body></html>`);
  await page.goto(new URL("layout-host.html", env.baseUrl).href);
  const frame = await (await page.waitForSelector("iframe")).contentFrame();
  await frame.waitForSelector('html[data-app="ready"]', { timeout: 20000 });
  return frame;
}

/** Resize the host's column and iframe. */
async function resizeFrame(page, frame, width, height) {
  await page.evaluate(([w, h]) => {
    const f = document.querySelector("iframe");
    f.parentElement.style.width = `${w}px`;
    f.height = String(h);
  }, [width, height]);
  await settle(frame);
}

for (const embed of [true, false]) {
  test(`iframes of ${FRAMES.map((f) => f.join("×")).join(", ")} ${embed ? "with" : "without"} embed=1: the trajectory in the frame's first screen`, async () => {
    const s = await openPage(env, { viewport: { width: 1280, height: 900 } });
    try {
      const frame = await hostFrame(s.page, embed ? "?embed=1" : "", ...FRAMES[0]);
      for (const [width, height] of FRAMES) {
        await resizeFrame(s.page, frame, width, height);
        check(await measure(frame), `a ${width}×${height} iframe${embed ? ", embed=1" : ""}`);
      }
      s.assertClean();
    } finally {
      await s.close();
    }
  });
}

// 839 px is the widest column with the controls under the chart; German has the longest labels.
test("the page's embed snippet in a 760, 839 and 1000 px column, in English and German: the whole chart and the V0 and θ0 sliders in the frame", async () => {
  const s = await openPage(env, { viewport: { width: 1280, height: 900 } });
  try {
    for (const locale of ["en", "de"]) {
      await gotoReady(env, s.page, `?v0=80&theta0=30&locale=${locale}`);
      await s.page.click("[data-action=copy-embed]");
      // The code is written once its words are in (i18n-more/, loaded on first use).
      await s.page.waitForFunction(() => / height="\d+"/.test(document.querySelector("textarea[name=embed-code]").value));
      const code = await s.page.inputValue("textarea[name=embed-code]");
      const height = Number(code.match(/ height="(\d+)"/)[1]);
      const src = new URL(code.match(/src="([^"]+)"/)[1].replace(/&amp;/g, "&"));
      assert.equal(src.searchParams.get("embed"), "1");
      const frame = await hostFrame(s.page, src.search, 760, height);
      for (const width of [760, 839, 1000]) {
        await resizeFrame(s.page, frame, width, height);
        const m = await measure(frame);
        const where = `the snippet (height ${height}, ${locale}) in a ${width} px column`;
        check(m, where);
        assert.ok(m.visible > 0.99, `${where}: the whole chart is seen (${m.visible})`);
        for (const [name, b] of [["V0", m.v0], ["θ0", m.theta0]]) {
          assert.ok(b.top >= 0 && b.bottom <= m.vh, `${where}: the ${name} slider ${JSON.stringify(b)} is in the frame (${m.vh} px)`);
        }
        assert.equal(await frame.inputValue("input[type=text][name=v0]"), "80");
      }
    }
    s.assertClean();
  } finally {
    await s.close();
  }
});
