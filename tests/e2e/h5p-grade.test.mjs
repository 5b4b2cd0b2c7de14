// The H5P content type as a graded task (docs/challenges.md): its editor's semantics
// against a JSON schema of H5P's semantics, every field labelled in every language, and a
// "hit the target" content played by h5p-standalone, aimed through the widget's own
// controls, its answers captured as the xAPI statements the LMS receives.
//
// H5P publishes no JSON schema of semantics.json (h5p.org/semantics documents the field
// types in prose; H5P core validates content against semantics, not semantics itself):
// fixtures/h5p-semantics.schema.json is the one generated from the h5p-types package's
// typings of that documentation (github.com/boyum/h5p-types, packages/h5p-json-schemas,
// ISC licence, commit ddc2fc69), validated here with ajv.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync, readdirSync } from "node:fs";
import { join } from "node:path";
import Ajv from "ajv";
import { DIST, LIBRARY, play, playerIn } from "./h5p-player.mjs";
import { gotoReady, useEnv, withPage } from "./lib.mjs";

const env = useEnv();
const SCHEMA = JSON.parse(readFileSync(new URL("fixtures/h5p-semantics.schema.json", import.meta.url), "utf8"));
const FOLDER = join(DIST, "h5p", LIBRARY);
const english = JSON.parse(readFileSync(join(FOLDER, "semantics.json"), "utf8"));
const translations = Object.fromEntries(readdirSync(join(FOLDER, "language")).map((f) => [f.replace(/\.json$/, ""), JSON.parse(readFileSync(join(FOLDER, "language", f), "utf8")).semantics]));

/** Every field of `fields`, nested ones too, with its path. */
function* walk(fields, path = []) {
  for (const f of fields) {
    yield [[...path, f.name].join("."), f];
    if (f.fields) yield* walk(f.fields, [...path, f.name]);
  }
}

test("semantics.json and each language's copy pass the semantics schema; every field and option has a label; showWhen names a sibling and its values", () => {
  const validate = new Ajv({ allErrors: true, strict: false }).compile(SCHEMA);
  assert.deepEqual(Object.keys(translations).sort(), ["de", "es", "fr", "ru"]);
  for (const [code, semantics] of [["en", english], ...Object.entries(translations)]) {
    assert.ok(validate(semantics), `${code}: ${JSON.stringify(validate.errors?.slice(0, 3))}`);
    for (const [path, f] of walk(semantics)) {
      assert.ok(typeof f.label === "string" && f.label.trim().length > 1, `${code}: ${path} has no label`);
      for (const o of f.options || []) assert.ok(typeof o.label === "string" && o.label.trim(), `${code}: ${path} option ${o.value}`);
    }
  }
  // Labelled in the language itself: the task fields differ from English wherever the catalogs do.
  for (const [code, semantics] of Object.entries(translations)) {
    const ours = new Map([...walk(semantics)].map(([p, f]) => [p, f.label]));
    const differs = [...walk(english)].filter(([p, f]) => p.startsWith("task.") && ours.get(p) !== f.label);
    assert.ok(differs.length >= 8, `${code}: only ${differs.length} task labels translated`);
  }
  const siblings = (fields) => {
    for (const f of fields) {
      if (f.showWhen) {
        for (const rule of f.showWhen.rules) {
          const other = fields.find((g) => g.name === rule.field);
          assert.ok(other, `${f.name}: showWhen names ${rule.field}, not a sibling`);
          const values = other.options ? other.options.map((o) => o.value) : [true, false];
          for (const v of [rule.equals].flat()) assert.ok(values.includes(v), `${f.name}: ${rule.field} is never ${v}`);
        }
      }
      if (f.fields) siblings(f.fields);
    }
  };
  siblings(english);
  const lib = JSON.parse(readFileSync(join(FOLDER, "library.json"), "utf8"));
  assert.deepEqual(lib.editorDependencies, [{ machineName: "H5PEditor.ShowWhen", majorVersion: 1, minorVersion: 0 }]);
});

const copy = playerIn("h5p-grade");

test("h5p-standalone plays a hit-the-target content: each launch through the controls sends xAPI answered with the task's score; a miss scores less than a hit", () => withPage(env, {}, async (s) => {
  // The target: a point of the exact flight at θ0 = 35° (the widget's own solve(), read
  // from the package's module), on the descent where the slope is -15°.
  const launch = { v0: 40, theta0: 45, k: 0.000625, g: 9.81, h0: 0 };
  await gotoReady(env, s.page, ""); // a page of the origin, to import the module on
  const module = new URL(`h5p/${LIBRARY}/projectile-widget.js`, env.baseUrl).href;
  const target = await s.page.evaluate(async ([url, l]) => (await (await import(url)).solve({ ...l, theta0: 35, at: [-15] })).at[0].exact, [module, launch]);
  copy("hit", {
    launch: { ...launch, vacuum: false, compare: false },
    task: { task: "hit", given: "v0", random: false, target: { x: target.x, y: target.y, r: 2 }, tries: 3 },
    lock: {},
    locale: "en",
  });
  const { frame } = await play(env, s, "h5p-grade", "hit");
  await frame.waitForSelector('[data-task="hit"]');
  await frame.evaluate(() => {
    window.statements = [];
    window.scores = [];
    H5P.externalDispatcher.on("xAPI", (ev) => window.statements.push(ev.data.statement));
    document.querySelector(".pw").addEventListener("projectile-score", (ev) => window.scores.push(ev.detail));
  });
  // V0 is given: its field is read-only, said to be fixed.
  assert.equal(await frame.getAttribute("input[type=text][name=v0]", "readonly"), "");
  assert.equal(await frame.isDisabled("input[type=range][name=v0]"), true);
  const aim = async (theta) => {
    const n = (await frame.evaluate(() => window.statements.length)) + 1;
    await frame.fill("input[type=text][name=theta0]", String(theta));
    await frame.click('[data-action="task-launch"]');
    await frame.waitForFunction((k) => window.statements.length >= k, n);
  };
  await aim(60); // far above the target
  await aim(35);
  const [statements, scores] = await frame.evaluate(() => [window.statements, window.scores]);
  const answered = statements.filter((st) => st.verb.id === "http://adlnet.gov/expapi/verbs/answered");
  assert.equal(answered.length, 2, JSON.stringify(statements.map((st) => st.verb.id)));
  for (const [i, st] of answered.entries()) {
    const d = scores[i];
    assert.deepEqual(st.result.score, { min: 0, raw: d.score, max: d.maxScore, scaled: d.score / d.maxScore });
    assert.equal(st.result.success, d.success);
    assert.equal(st.result.response, d.response);
    assert.match(st.result.duration, /^PT\d+(\.\d+)?S$/);
    assert.match(st.result.response, /(^|&)v0=40(&|$)/);
  }
  assert.match(answered[0].result.response, /theta0=60(&|$)/);
  assert.match(answered[1].result.response, /theta0=35(&|$)/);
  assert.equal(scores[0].stars, 0, "60° misses");
  assert.equal(scores[1].stars, 3, "35° passes through the centre");
  assert.ok(answered[0].result.score.raw < answered[1].result.score.raw, "a miss scores less than a hit");
  assert.deepEqual([answered[1].result.score.raw, answered[1].result.score.max, answered[1].result.score.scaled, answered[1].result.success], [3, 3, 1, true]);
  // H5P's question contract, as a Question Set asks it.
  const contract = await frame.evaluate(() => {
    const i = H5P.instances[0];
    const before = [i.getScore(), i.getMaxScore(), i.getAnswerGiven(), i.getXAPIData().statement.result.score.raw];
    i.showSolutions();
    const solution = document.querySelector('[data-readout="task.solution"]').textContent;
    i.resetTask();
    return [...before, solution, i.getScore(), i.getAnswerGiven(), document.querySelector('[data-readout="task.tries"]').textContent];
  });
  assert.deepEqual(contract.slice(0, 4), [3, 3, true, 3]);
  assert.match(contract[4], /^A launch at θ0 = 35(\.0\d?)?° hits the centre\.$/);
  assert.deepEqual(contract.slice(5), [0, false, "Tries left: 3"]);
}));
