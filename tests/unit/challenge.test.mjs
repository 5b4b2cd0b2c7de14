// The challenge's rules (www/js/challenge-score.js) and the lock (www/js/task.js), pure:
// settings checked, the seeded numbers, the distance to a flight, the stars.
import { test } from "node:test";
import assert from "node:assert/strict";
import {
  bandStars, closest, defaultRadius, isoDuration, random, relativeError, ringStars, seededAim, settingsOf, taskOf,
} from "../../www/js/challenge-score.js";
import { lockOf, lockedChange, unlocked } from "../../www/js/task.js";
import { readUrl, queryFor } from "../../www/js/url.js";
import { english } from "../../www/js/text.js";

await english.more(); // the ignored parameters' words (www/i18n-more/), as app.js loads them before it lists any

test("a task's settings: defaults per task, a query or an object, typed errors naming the setting", () => {
  assert.deepEqual(settingsOf({ task: "hit" }), { task: "hit", given: "v0", quantity: "range", target: null, seed: 1, tries: 3, pass: 1, bands: null });
  assert.deepEqual(settingsOf("best-angle"), { task: "best-angle", given: "v0", quantity: "range", target: null, seed: 1, tries: 3, pass: 3, bands: [0.5, 1, 2] });
  assert.deepEqual(settingsOf("task=predict&quantity=apex&bands=1,3,6"), { task: "predict", given: "v0", quantity: "apex", target: null, seed: 1, tries: 1, pass: 1, bands: [1, 3, 6] });
  assert.deepEqual(settingsOf({ task: "hit", target: "80,2" }).target, { x: 80, y: 2, r: 3.2 });
  assert.deepEqual(settingsOf({ task: "hit", target: [80, 2, 1.5] }).target, { x: 80, y: 2, r: 1.5 });
  for (const [raw, param] of [[{ task: "golf" }, "task"], [{}, "task"], [{ task: "hit", given: "k" }, "given"], [{ task: "hit", seed: "1.5" }, "seed"],
    [{ task: "hit", tries: 0 }, "tries"], [{ task: "hit", target: "-3,0" }, "target"], [{ task: "predict", bands: "5,2,10" }, "bands"],
    [{ task: "predict", quantity: "mass" }, "quantity"], [{ task: "hit", pass: 4 }, "pass"]]) {
    assert.throws(() => settingsOf(raw), (e) => e.param === param, JSON.stringify(raw));
  }
  assert.deepEqual(taskOf("hit&seed=7&colour=red"), { task: "hit", seed: "7" });
});

test("the same seed gives the same numbers; another seed others", () => {
  const a = random(42);
  const b = random(42);
  const seq = [a(), a(), a()];
  assert.deepEqual([b(), b(), b()], seq);
  assert.ok(seq.every((x) => x >= 0 && x < 1));
  assert.notDeepEqual(seededAim(1, "v0", { min: 1, max: 300 }), seededAim(2, "v0", { min: 1, max: 300 }));
  assert.deepEqual(seededAim(7, "v0", { min: 1, max: 300 }), seededAim(7, "v0", { min: 1, max: 300 }));
  const aim = seededAim(7, "theta0", { min: 1, max: 300 });
  assert.ok(aim.v0 >= 60 && aim.v0 <= 240 && aim.u >= 0.3 && aim.u <= 0.9, JSON.stringify(aim));
});

test("the distance to a polyline, the rings and the bands", () => {
  const line = [{ x: 0, y: 0 }, { x: 10, y: 0 }, { x: 10, y: 10 }];
  assert.equal(closest(line, 5, 3), 3);
  assert.equal(closest(line, 13, 5), 3);
  assert.equal(closest(line, -4, 3), 5);
  assert.equal(closest([], 0, 0), Infinity);
  assert.deepEqual([0, 1, 1.01, 2, 2.1, 3, 3.01].map((d) => ringStars(d, 3)), [3, 3, 2, 2, 1, 1, 0]);
  assert.equal(ringStars(NaN, 3), 0);
  assert.deepEqual([0, 0.5, 0.51, 1, 2, 2.01].map((e) => bandStars(e, [0.5, 1, 2])), [3, 3, 2, 2, 1, 0]);
  assert.equal(relativeError(105, 100), 5);
  assert.equal(defaultRadius(5), 0.5);
  assert.equal(defaultRadius(199), 8);
  assert.equal(isoDuration(12345), "PT12.35S");
});

test("the lock: names checked, presets and set() kept off the locked values", () => {
  assert.deepEqual(lockOf("v0, g,v0"), ["v0", "g"]);
  assert.deepEqual(lockOf(undefined), []);
  assert.throws(() => lockOf("v0,mass"), (e) => e.param === "lock" && e.value === "mass");
  const state = { v0: 40, theta0: 45, g: 9.81 };
  assert.deepEqual(unlocked({ v0: 55, theta0: 30 }, ["v0"], state), { theta0: 30 });
  assert.deepEqual(unlocked({ v0: 40, theta0: 30 }, ["v0"], state), { v0: 40, theta0: 30 });
  assert.equal(lockedChange({ theta0: 30 }, ["v0"], state), null);
  assert.deepEqual([lockedChange({ v0: 41 }, ["v0"], state).param, lockedChange({ v0: 41 }, ["v0"], state).reason], ["v0", "locked"]);
});

test("the URL keeps a task and its lock, and says which lock name it ignored", () => {
  const u = readUrl("?task=hit&seed=7&tries=2&lock=v0,theta0&origin=https://lms.example", english);
  assert.deepEqual([u.task, u.lock, u.origin, u.ignored], [{ task: "hit", seed: "7", tries: "2" }, ["v0", "theta0"], "https://lms.example", []]);
  const q = new URLSearchParams(queryFor({ v0: 40, theta0: 30, k: 0.000625, g: 9.81, h0: 0 }, { task: u.task, lock: u.lock, origin: u.origin }));
  assert.deepEqual([q.get("task"), q.get("seed"), q.get("tries"), q.get("lock"), q.get("origin")], ["hit", "7", "2", "v0,theta0", "https://lms.example"]);
  assert.match(readUrl("?lock=v0,wind", english).ignored.join(), /lock=wind/);
});
