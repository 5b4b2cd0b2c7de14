// The keyboard-shortcuts dialog (js/keys-dialog.js): opened by `?` and by its button, modal
// after the APG dialog pattern (focus inside, Tab kept there, Escape closes, focus back to
// the opener), axe-clean in both themes, in the page's language; and every key it lists
// works, pressed from the keyboard (each row of the dialog has its check here: a row
// without one fails the test).
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { useEnv, withPage } from "./lib.mjs";

const env = useEnv();
const AXE = readFileSync(createRequire(import.meta.url).resolve("axe-core/axe.min.js"), "utf8");

async function violations(page) {
  await page.evaluate(AXE);
  return page.evaluate(async () => {
    const r = await window.axe.run(document, { runOnly: { type: "tag", values: ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"] } });
    return r.violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.slice(0, 3).map((n) => n.target.join(" ")).join(", ")}`);
  });
}

const trajectoryHash = (page) => page.$eval('canvas[data-chart="trajectory"]', (c) => {
  const { data } = c.getContext("2d").getImageData(0, 0, c.width, c.height);
  let h = 2166136261;
  for (let i = 0; i < data.length; i += 3) h = Math.imul(h ^ data[i], 16777619);
  return h >>> 0;
});
const changes = async (page, press) => {
  const before = await trajectoryHash(page);
  await press();
  await page.waitForFunction(async (b) => {
    const c = document.querySelector('canvas[data-chart="trajectory"]');
    const { data } = c.getContext("2d").getImageData(0, 0, c.width, c.height);
    let h = 2166136261;
    for (let i = 0; i < data.length; i += 3) h = Math.imul(h ^ data[i], 16777619);
    return h >>> 0 !== b;
  }, before, { timeout: 5000 });
};
const focused = (page) => page.evaluate(() => {
  const a = document.activeElement;
  return a ? a.dataset.action || a.name || a.dataset.audioSetting || (a.hasAttribute("data-audio-point") ? "trace" : a.tagName) : null;
});
const openDialog = async (page) => {
  await page.focus("input[type=range][name=theta0]");
  await page.keyboard.press("?");
  await page.waitForSelector("dialog[data-keys-dialog][open]", { timeout: 10000 });
};
const point = (page) => page.getAttribute("[data-audio-point]", "aria-valuetext");
const toTrace = async (page) => {
  await page.focus("input[type=range][name=v0]");
  await page.keyboard.press("Alt+Shift+A");
  await page.waitForSelector("[data-audio-point]:focus", { timeout: 10000 });
};
const slider = (name) => `input[type=range][name=${name}]`;

/** What each row of the dialog's keys does, checked by pressing them. */
const CHECKS = {
  help: async (page) => {
    await openDialog(page);
    assert.equal(await focused(page), "keys-close", "focus moves into the dialog");
    await page.keyboard.press("Escape");
    // `?` typed in a number field is a character, not the shortcut
    await page.focus("input[type=text][name=v0]");
    await page.keyboard.press("?");
    assert.equal(await page.$("dialog[data-keys-dialog][open]"), null);
    await page.keyboard.press("Backspace");
  },
  audio: async (page) => {
    await toTrace(page);
    assert.ok(await page.isVisible("[data-audio]"));
  },
  tab: async (page) => {
    await page.focus("input[type=text][name=v0]");
    await page.keyboard.press("Tab");
    assert.equal(await page.evaluate(() => document.activeElement.type), "range");
    await page.keyboard.press("Shift+Tab");
    assert.equal(await page.evaluate(() => document.activeElement.type), "text");
  },
  press: async (page) => {
    await page.focus('[data-action="slow"]');
    await page.keyboard.press("Space");
    await page.waitForSelector('[data-action="slow"][aria-pressed="true"]', { timeout: 5000 });
    await page.keyboard.press("Enter");
    await page.waitForSelector('[data-action="slow"][aria-pressed="false"]');
  },
  step: async (page) => {
    await page.focus(slider("theta0"));
    const v = Number(await page.inputValue(slider("theta0")));
    await page.keyboard.press("ArrowRight");
    await page.keyboard.press("ArrowUp");
    const up = Number(await page.inputValue(slider("theta0")));
    assert.ok(up > v, `${up} > ${v}`);
    await page.keyboard.press("ArrowLeft");
    await page.keyboard.press("ArrowDown");
    assert.equal(Number(await page.inputValue(slider("theta0"))), v);
  },
  page: async (page) => {
    await page.focus(slider("theta0"));
    const v = Number(await page.inputValue(slider("theta0")));
    await page.keyboard.press("PageUp");
    const up = Number(await page.inputValue(slider("theta0")));
    await page.keyboard.press("ArrowUp");
    const one = Number(await page.inputValue(slider("theta0"))) - up;
    assert.ok(up - v > one, `Page Up: ${up - v}, an arrow: ${one}`);
    await page.keyboard.press("ArrowDown");
    await page.keyboard.press("PageDown");
    assert.equal(Number(await page.inputValue(slider("theta0"))), v);
  },
  ends: async (page) => {
    await page.focus(slider("theta0"));
    const { min, max } = await page.$eval(slider("theta0"), (s) => ({ min: Number(s.min), max: Number(s.max) }));
    await page.keyboard.press("Home");
    assert.equal(Number(await page.inputValue(slider("theta0"))), min);
    await page.keyboard.press("End");
    assert.equal(Number(await page.inputValue(slider("theta0"))), max);
  },
  probe: async (page) => {
    await page.focus(slider("probe"));
    await page.keyboard.press("ArrowLeft");
    await page.waitForFunction(() => document.querySelector("[data-probe-panel]").classList.contains("active"));
    await page.keyboard.press("Escape");
    await page.waitForFunction(() => !document.querySelector("[data-probe-panel]").classList.contains("active"));
  },
  zoomin: async (page) => {
    await page.focus('[data-action="zoom-in"]');
    await changes(page, () => page.keyboard.press("+"));
    await page.waitForSelector('[data-action="zoom-reset"]:not([disabled])', { timeout: 5000 });
    await changes(page, () => page.keyboard.press("="));
  },
  zoomout: async (page) => {
    await page.focus('[data-action="zoom-in"]');
    await changes(page, () => page.keyboard.press("-"));
  },
  pan: async (page) => {
    await page.focus('[data-action="zoom-in"]');
    for (const key of ["ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown"]) await changes(page, () => page.keyboard.press(key));
  },
  zoomreset: async (page) => {
    await page.focus('[data-action="zoom-in"]');
    await page.keyboard.press("0");
    await page.waitForSelector('[data-action="zoom-reset"][disabled]', { timeout: 5000 });
  },
  present: async (page) => {
    await page.focus('[data-action="fullscreen"]');
    await page.keyboard.press("Enter");
    await page.waitForFunction(() => document.fullscreenElement !== null, null, { timeout: 5000 });
    await page.keyboard.press("Escape");
    await page.waitForFunction(() => document.fullscreenElement === null, null, { timeout: 5000 });
  },
  "trace.step": async (page) => {
    await toTrace(page);
    await page.keyboard.press("Home");
    await page.keyboard.press("ArrowRight");
    assert.match(await point(page), /^Point 2 of/);
    await page.keyboard.press("ArrowLeft");
    assert.match(await point(page), /^Point 1 of/);
  },
  "trace.page": async (page) => {
    await toTrace(page);
    await page.keyboard.press("Home");
    await page.keyboard.press("PageUp");
    assert.match(await point(page), /^Point 11 of/);
    await page.keyboard.press("PageDown");
    assert.match(await point(page), /^Point 1 of/);
  },
  "trace.ends": async (page) => {
    await toTrace(page);
    await page.keyboard.press("End");
    assert.match(await point(page), /^Point 101 of 101/);
    await page.keyboard.press("Home");
    assert.match(await point(page), /^Point 1 of 101/);
  },
  "trace.play": async (page) => {
    await toTrace(page);
    await page.keyboard.press("h");
    await page.waitForSelector('[data-action="audio-play"][aria-pressed="true"]', { timeout: 5000 });
    await page.keyboard.press("h");
    await page.waitForSelector('[data-action="audio-play"][aria-pressed="false"]', { timeout: 5000 });
  },
  "trace.volume": async (page) => {
    await toTrace(page);
    const v = Number(await page.inputValue('[data-audio-setting="volume"]'));
    await page.keyboard.press("v");
    assert.equal(Number(await page.inputValue('[data-audio-setting="volume"]')), v + 10);
    await page.keyboard.press("Shift+V");
    await page.keyboard.press("Shift+V");
    assert.equal(Number(await page.inputValue('[data-audio-setting="volume"]')), v - 10);
    assert.match(await page.textContent("[data-audio-live]"), new RegExp(`^Volume ${v - 10} %`));
  },
  "trace.speed": async (page) => {
    await toTrace(page);
    const speeds = await page.$$eval('[data-audio-setting="speed"] option', (os) => os.map((o) => o.textContent));
    for (const [key, i] of [["Alt+1", 0], ["Alt+0", 9], ["Alt+5", 4]]) {
      await page.keyboard.press(key);
      assert.equal(await page.inputValue('[data-audio-setting="speed"]'), String(i), key);
      assert.equal(await page.textContent("[data-audio-live]"), `Speed ${speeds[i]}.`);
    }
    assert.equal(speeds[4], "×1");
  },
  "trace.mark": async (page) => {
    await toTrace(page);
    await page.keyboard.press("Home");
    await page.keyboard.press("n");
    assert.match(await page.textContent("[data-audio-live]"), /^Apex: /);
    await page.keyboard.press("n");
    assert.match(await page.textContent("[data-audio-live]"), /^Impact: /);
    await page.keyboard.press("Shift+N");
    assert.match(await page.textContent("[data-audio-live]"), /^Apex: /);
  },
  "dialog.tab": async (page) => {
    await openDialog(page);
    for (const key of ["Tab", "Tab", "Shift+Tab", "Shift+Tab", "Shift+Tab"]) {
      await page.keyboard.press(key);
      assert.ok(await page.evaluate(() => document.activeElement.closest("dialog[open]") !== null), `${key}: focus stays in the dialog`);
    }
    await page.keyboard.press("Escape");
  },
  "dialog.close": async (page) => {
    await openDialog(page);
    await page.keyboard.press("Escape");
    await page.waitForSelector("dialog[data-keys-dialog]:not([open])", { state: "attached" });
    assert.equal(await focused(page), "theta0", "focus returns to the control that opened it");
    // and its Close button, from the keyboard
    await openDialog(page);
    await page.keyboard.press("Enter");
    await page.waitForSelector("dialog[data-keys-dialog]:not([open])", { state: "attached" });
    assert.equal(await focused(page), "theta0");
  },
};

test("every key the dialog lists works from the keyboard alone", () => withPage(env, { path: "" }, async ({ page }) => {
  await openDialog(page);
  const rows = await page.$$eval("[data-keys-row]", (trs) => trs.map((tr) => tr.dataset.keysRow));
  await page.keyboard.press("Escape");
  assert.deepEqual(rows.filter((r) => !CHECKS[r]), [], "a row of the dialog with no check here");
  assert.deepEqual(Object.keys(CHECKS).filter((r) => !rows.includes(r)), [], "a check for a key the dialog does not list");
  for (const row of rows) {
    try {
      await CHECKS[row](page);
    } catch (e) {
      e.message = `${row}: ${e.message}`;
      throw e;
    }
  }
}));

for (const scheme of ["light", "dark"]) {
  test(`axe-core, WCAG 2.1 AA: no violations with the shortcuts dialog open (its button), ${scheme} theme`, () => withPage(env, { context: { colorScheme: scheme }, path: "" }, async ({ page }) => {
    await page.focus('[data-action="shortcuts"]');
    await page.keyboard.press("Enter");
    await page.waitForSelector("dialog[data-keys-dialog][open]", { timeout: 10000 });
    const d = await page.$eval("dialog[data-keys-dialog]", (el) => ({
      label: document.getElementById(el.getAttribute("aria-labelledby"))?.textContent,
      modal: el.matches(":modal"),
    }));
    assert.deepEqual(d, { label: "Keyboard shortcuts", modal: true });
    assert.deepEqual(await violations(page), []);
    // the rest of the page is inert while it is open
    assert.equal(await page.evaluate(() => {
      const v0 = document.querySelector("input[type=range][name=v0]");
      v0.focus();
      return document.activeElement === v0;
    }), false, "a control outside the dialog cannot take the focus");
    await page.keyboard.press("Escape");
    assert.equal(await focused(page), "shortcuts");
  }));
}

test("axe-core, WCAG 2.1 AA: no violations with the audio panel open, dark theme", () => withPage(env, { context: { colorScheme: "dark" }, path: "" }, async ({ page }) => {
  await toTrace(page);
  assert.deepEqual(await violations(page), []);
}));

test("the dialog and the audio panel speak the page's language", () => withPage(env, { path: "?locale=de" }, async ({ page }) => {
  await openDialog(page);
  assert.equal(await page.textContent("dialog[data-keys-dialog] h2"), "Tastenkürzel");
  assert.equal(await page.textContent('[data-keys-row="trace.volume"] td'), "V / Umschalt + V");
  await page.keyboard.press("Escape");
  await toTrace(page);
  assert.match(await point(page), /^Punkt 1 von 101: t = 0(,0+)? s/);
  await page.keyboard.press("Alt+2");
  assert.equal(await page.textContent("[data-audio-live]"), "Tempo ×0,33.");
}));
