// Each chart drawn by Observable Plot in jsdom: one SVG mark per row, carrying the row's exact number.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { JSDOM } from "jsdom";
import type { StatsReport } from "../src/api";

const dom = new JSDOM("<!doctype html><body></body>");
Object.assign(globalThis, { document: dom.window.document, window: dom.window });

const { accuracyChart, rateChart, raysChart, testsChart, timeChart } = await import("../src/charts");
const { raysPerBounce, raysPerSecond, testsPerBounce, timePerBounce } = await import("../src/shape");
const ours: StatsReport = JSON.parse(readFileSync(new URL("../test/fixtures/cornell-ours.json", import.meta.url), "utf8"));
const afra: StatsReport = JSON.parse(readFileSync(new URL("../test/fixtures/cornell-afra.json", import.meta.url), "utf8"));
const single = { width: 600, grouped: false };

const marks = (chart: Element, selector: string) => [...chart.querySelectorAll(selector)];

test("time per bounce: one trace and one shade bar per bounce with the report's milliseconds", () => {
  const chart = timeChart(timePerBounce(ours, "ours"), single);
  assert.equal(chart.getAttribute("data-chart"), "time-per-bounce");
  const trace = marks(chart, "rect[data-part=trace]");
  assert.equal(trace.length, ours.bounces.length);
  trace.forEach((rect, i) => {
    assert.equal(Number(rect.getAttribute("data-bounce")), ours.bounces[i].bounce);
    assert.equal(Number(rect.getAttribute("data-ms")), ours.bounces[i].trace_ms);
    assert.match(rect.querySelector("title")!.textContent!, / ms$/);
  });
  assert.deepEqual(marks(chart, "rect[data-part=shade]").map((r) => Number(r.getAttribute("data-ms"))), ours.bounces.map((b) => b.shade_ms));
  // Taller bars for more time: the trace bar heights keep the order of trace_ms.
  const heights = trace.map((r) => Number(r.getAttribute("height")));
  const order = (xs: number[]) => xs.map((_, i) => i).sort((i, j) => xs[i] - xs[j]);
  assert.deepEqual(order(heights), order(ours.bounces.map((b) => b.trace_ms)));
});

test("rays, tests and rate charts carry their counts", () => {
  const rays = raysChart(raysPerBounce(ours), single);
  assert.deepEqual(marks(rays, "rect[data-kind=shadow]").map((r) => Number(r.getAttribute("data-rays"))), ours.bounces.map((b) => b.shadow_rays));
  const tests = testsChart(testsPerBounce(ours), single);
  assert.deepEqual(marks(tests, "rect[data-test='ray/triangle']").map((r) => Number(r.getAttribute("data-tests"))),
    ours.bounces.map((b) => b.ray_triangle_tests));
  const rate = rateChart(raysPerSecond(ours), single);
  assert.equal(marks(rate, "rect[data-rays-per-second]").length, ours.bounces.length);
});

test("grouped by job: one bar per job within each bounce", () => {
  const rows = [...timePerBounce(afra, "afra #1"), ...timePerBounce(ours, "ours #2")];
  const chart = timeChart(rows, { width: 800, grouped: true });
  const trace = marks(chart, "rect[data-part=trace]");
  assert.equal(trace.length, 2 * ours.bounces.length);
  for (const [group, stats] of [["afra #1", afra], ["ours #2", ours]] as const) {
    assert.deepEqual(trace.filter((r) => r.getAttribute("data-group") === group).map((r) => Number(r.getAttribute("data-ms"))),
      stats.bounces.map((b) => b.trace_ms));
  }
});

test("accuracy: one dot per job on a log axis; a zero error (identical images) cannot be drawn and is left out", () => {
  const points = [
    { method: "ours", jobId: "a", seconds: 0.2, rmse: 0.3, relativeMse: 0.1, psnrDb: 10, spp: 1 },
    { method: "ours", jobId: "b", seconds: 0.4, rmse: 0.2, relativeMse: 0.05, psnrDb: 14, spp: 2 },
    { method: "afra", jobId: "c", seconds: 0.3, rmse: 0, relativeMse: 0, psnrDb: Infinity, spp: 4 },
  ];
  const chart = accuracyChart(points, "rmse", single);
  assert.deepEqual(marks(chart, "circle[data-job]").map((c) => [c.getAttribute("data-job"), Number(c.getAttribute("data-value"))]),
    [["a", 0.3], ["b", 0.2]]);
});
