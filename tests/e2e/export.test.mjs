// Export: CSV of the trajectory and one PNG per chart, named after the launch.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { useEnv, withPage } from "./lib.mjs";
import { CHARTS } from "../../www/js/schema.js";

const env = useEnv();

async function download(page, selector) {
  const [d] = await Promise.all([page.waitForEvent("download"), page.click(selector)]);
  return { name: d.suggestedFilename(), bytes: readFileSync(await d.path()) };
}

test("CSV: one header line, 8 numeric columns, at least 200 rows, named after the launch", () => withPage(env, { context: { acceptDownloads: true }, path: "" }, async ({ page }) => {
  const { name, bytes } = await download(page, "[data-action=export-csv]");
  assert.equal(name, "trajectory-v0-120-theta0-45.csv");
  const lines = bytes.toString("utf8").split(/\r?\n/).filter((l) => l !== "");
  assert.equal(lines[0], "t_s,x_m,y_m,V_m_per_s,theta_deg,analytic_x_m,analytic_y_m,analytic_t_s");
  const rows = lines.slice(1);
  assert.ok(rows.length >= 200, `${rows.length} rows`);
  for (const [i, row] of rows.entries()) {
    const cells = row.split(",");
    assert.equal(cells.length, 8, `row ${i + 1}: ${row}`);
    for (const c of cells) {
      assert.match(c, /^-?\d+(\.\d+)?(e[+-]?\d+)?$/i, `row ${i + 1} cell ${JSON.stringify(c)}`);
      assert.ok(Number.isFinite(Number(c)), `row ${i + 1} cell ${c}`);
    }
  }
  // first row is the launch point
  const first = rows[0].split(",").map(Number);
  assert.equal(first[0], 0);
  assert.equal(first[3], 120);
  assert.equal(first[4], 45);
}));

test("CSV file name follows the state", () => withPage(env, { context: { acceptDownloads: true }, path: "?v0=70&theta0=30&k=0.002" }, async ({ page }) => {
  const { name } = await download(page, "[data-action=export-csv]");
  assert.match(name, /^trajectory-v0-70-theta0-30[\w.-]*\.csv$/);
}));

test("PNG export: one button per chart, a PNG file named after the chart and launch", () => withPage(env, { context: { acceptDownloads: true }, path: "" }, async ({ page }) => {
  const targets = await page.$$eval("[data-action=export-png]", (bs) => bs.map((b) => b.dataset.target));
  assert.deepEqual(targets, [...CHARTS], "one Save PNG per chart of the schema");
  for (const chart of targets) {
    const { name, bytes } = await download(page, `[data-action=export-png][data-target=${chart}]`);
    assert.equal(name, `${chart}-v0-120-theta0-45.png`);
    assert.deepEqual([...bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], `${chart}: PNG signature`);
    // IHDR width/height = the canvas backing store
    const size = await page.$eval(`canvas[data-chart=${chart}]`, (c) => [c.width, c.height]);
    assert.deepEqual([bytes.readUInt32BE(16), bytes.readUInt32BE(20)], size, `${chart}: PNG size`);
    assert.ok(bytes.length > 2000, `${chart}: ${bytes.length} bytes`);
  }
  // buttons have names that include the visible text (WCAG 2.5.3)
  const labels = await page.$$eval("[data-action=export-png]", (bs) => bs.map((b) => [b.textContent.trim(), b.getAttribute("aria-label")]));
  for (const [text, label] of labels) assert.ok(label.startsWith(text), `${label} contains ${text}`);
}));
