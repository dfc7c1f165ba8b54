import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import type { Job, StatsReport } from "../src/api";
import { accuracyPoints, comparisonRatios, groupLabels, imageDifference, jobLabel, raysPerBounce, raysPerSecond, testsPerBounce, timePerBounce } from "../src/shape";

// Real reports of dacrt-server: the Cornell box, 64x48, 4 spp, 3 bounces, with ours and with afra.
const ours: StatsReport = JSON.parse(readFileSync(new URL("../test/fixtures/cornell-ours.json", import.meta.url), "utf8"));
const afra: StatsReport = JSON.parse(readFileSync(new URL("../test/fixtures/cornell-afra.json", import.meta.url), "utf8"));

test("time per bounce: a trace and a shade row per bounce, with the report's exact numbers", () => {
  const rows = timePerBounce(ours, "ours");
  assert.equal(rows.length, 2 * ours.bounces.length);
  ours.bounces.forEach((b, i) => {
    assert.deepEqual(rows[2 * i], { group: "ours", bounce: b.bounce, part: "trace", ms: b.trace_ms });
    assert.deepEqual(rows[2 * i + 1], { group: "ours", bounce: b.bounce, part: "shade", ms: b.shade_ms });
  });
});

test("rays per bounce by kind: kinds no bounce traced are left out, the rest add up to each bounce's rays", () => {
  const rows = raysPerBounce(ours);
  const kinds = new Set(rows.map((r) => r.kind));
  assert.deepEqual([...kinds], ["camera", "secondary", "shadow"]);  // the Cornell box: no glass, no alpha
  for (const b of ours.bounces) {
    const sum = rows.filter((r) => r.bounce === b.bounce).reduce((t, r) => t + r.rays, 0);
    assert.equal(sum, b.rays);
  }
  assert.equal(rows.find((r) => r.bounce === 0 && r.kind === "camera")!.rays, ours.bounces[0].primary_rays);
});

test("tests per bounce and rays per second of trace time", () => {
  const tests = testsPerBounce(ours);
  assert.equal(tests.length, 2 * ours.bounces.length);
  assert.equal(tests[0].tests, ours.bounces[0].ray_box_tests);
  assert.equal(tests[1].tests, ours.bounces[0].ray_triangle_tests);
  const rates = raysPerSecond(ours);
  assert.equal(rates.length, ours.bounces.filter((b) => b.trace_ms > 0).length);
  assert.equal(rates[0].raysPerSecond, ours.bounces[0].rays / (ours.bounces[0].trace_ms / 1000));
});

test("ratios: speed-ups are baseline over other, counter ratios other over baseline", () => {
  const rows = comparisonRatios(afra, ours);
  const total = rows.find((r) => r.metric === "total time")!;
  assert.equal(total.ratio, afra.totals.total_ms / ours.totals.total_ms);
  assert.equal(total.kind, "speed-up");
  const box = rows.find((r) => r.metric === "ray/box tests")!;
  assert.equal(box.ratio, ours.totals.ray_box_tests / afra.totals.ray_box_tests);
  // afra and ours trace the same rays (the same image): the ray ratio is exactly 1.
  assert.equal(rows.find((r) => r.metric === "rays")!.ratio, 1);
  assert.deepEqual(comparisonRatios(ours, ours).map((r) => r.ratio), [1, 1, 1, 1, 1, 1]);
});

const job = (id: string, method: string, renderMs: number, rmse: number, state = "JOB_STATE_SUCCEEDED"): Job => ({
  id, state: state as Job["state"], spec: { sceneId: "cornell", method, spp: 4 }, timings: { renderMs },
  statistics: { vsReference: { jobId: "r", rmse, relativeMse: rmse / 2, psnrDb: "Infinity" } },
});

test("accuracy points: only succeeded jobs with a reference, by method then time", () => {
  const points = accuracyPoints([
    job("a2", "ours", 900, 0.1), job("a1", "ours", 300, 0.3), job("b1", "afra", 500, 0.2),
    job("c1", "ours", 100, 0.5, "JOB_STATE_RUNNING"), { id: "d", state: "JOB_STATE_SUCCEEDED", spec: { sceneId: "cornell" } },
  ]);
  assert.deepEqual(points.map((p) => [p.method, p.jobId, p.seconds, p.rmse]),
    [["afra", "b1", 0.5, 0.2], ["ours", "a1", 0.3, 0.3], ["ours", "a2", 0.9, 0.1]]);
  assert.equal(points[0].psnrDb, Infinity);
  assert.equal(jobLabel({ id: "0123456789", spec: { method: "afra" } }), "afra #012345");
});

test("image difference: zero for equal images, the largest channel difference and the pixels that differ", () => {
  const a = new Uint8ClampedArray([10, 20, 30, 255, 0, 0, 0, 255]);
  const same = imageDifference(a, a.slice());
  assert.deepEqual([same.maxDifference, same.differingPixels, same.pixels], [0, 0, 2]);
  assert.deepEqual([...same.image], [0, 0, 0, 255, 0, 0, 0, 255]);
  const b = new Uint8ClampedArray([10, 25, 30, 0, 0, 0, 0, 255]);  // alpha is not compared
  const d = imageDifference(a, b, 8);
  assert.deepEqual([d.maxDifference, d.differingPixels], [5, 1]);
  assert.deepEqual([...d.image.slice(0, 4)], [0, 40, 0, 255]);
  assert.throws(() => imageDifference(a, new Uint8ClampedArray(4)), /differ in size/);
});

test("group labels: the method alone where each job has its own, else with the id's digits", () => {
  const a = { id: "aaaa1111", spec: { method: "afra" } }, o = { id: "bbbb2222", spec: { method: "ours" } };
  assert.deepEqual([...groupLabels([a, o]).values()], ["afra", "ours"]);
  assert.deepEqual([...groupLabels([a, o, { id: "cccc3333", spec: { method: "ours" } }]).values()], ["afra #aaaa", "ours #bbbb", "ours #cccc"]);
});
