// stats.json and Jobs into the rows the charts draw (pure; test/shape.test.ts). Every row keeps the exact number
// of the report it came from, which the charts put on their SVG marks (charts.ts) for the browser tests.
import type { BounceStats, Job, StatsReport } from "./api";

/** What a job is called in a chart or table: "ours #1a2b3c". */
export function jobLabel(job: { id: string; spec: { method?: string } }): string {
  return `${job.spec.method ?? "ours"} #${job.id.slice(0, 6)}`;
}

/** Short names for the jobs of a comparison: the method where each job has its own ("afra", "ours"), else the
 *  method and the id's first digits. */
export function groupLabels(jobs: { id: string; spec: { method?: string } }[]): Map<string, string> {
  const methods = jobs.map((j) => j.spec.method ?? "ours");
  const unique = new Set(methods).size === methods.length;
  return new Map(jobs.map((j, i) => [j.id, unique ? methods[i] : `${methods[i]} #${j.id.slice(0, 4)}`]));
}

export interface TimeRow { group: string; bounce: number; part: "trace" | "shade"; ms: number }
export function timePerBounce(stats: StatsReport, group = ""): TimeRow[] {
  return stats.bounces.flatMap((b) => [
    { group, bounce: b.bounce, part: "trace" as const, ms: b.trace_ms },
    { group, bounce: b.bounce, part: "shade" as const, ms: b.shade_ms },
  ]);
}

export const RAY_KINDS = ["camera", "secondary", "shadow", "refraction", "continuation"] as const;
export type RayKind = (typeof RAY_KINDS)[number];
const KIND_FIELD: Record<RayKind, keyof BounceStats> = {
  camera: "primary_rays", secondary: "secondary_rays", shadow: "shadow_rays", refraction: "refraction_rays",
  continuation: "continuation_rays",
};
export interface RayRow { group: string; bounce: number; kind: RayKind; rays: number }
/** Rays per bounce by kind; kinds with no ray in any bounce are left out (the effects analysis turned them off). */
export function raysPerBounce(stats: StatsReport, group = ""): RayRow[] {
  const used = RAY_KINDS.filter((k) => stats.bounces.some((b) => Number(b[KIND_FIELD[k]]) > 0));
  return stats.bounces.flatMap((b) => used.map((kind) => ({ group, bounce: b.bounce, kind, rays: Number(b[KIND_FIELD[kind]]) })));
}

export interface TestRow { group: string; bounce: number; test: "ray/box" | "ray/triangle"; tests: number }
export function testsPerBounce(stats: StatsReport, group = ""): TestRow[] {
  return stats.bounces.flatMap((b) => [
    { group, bounce: b.bounce, test: "ray/box" as const, tests: b.ray_box_tests },
    { group, bounce: b.bounce, test: "ray/triangle" as const, tests: b.ray_triangle_tests },
  ]);
}

export interface RateRow { group: string; bounce: number; raysPerSecond: number }
/** Rays traced per second of trace time, per bounce (bounces without trace time are left out). */
export function raysPerSecond(stats: StatsReport, group = ""): RateRow[] {
  return stats.bounces.filter((b) => b.trace_ms > 0)
    .map((b) => ({ group, bounce: b.bounce, raysPerSecond: b.rays / (b.trace_ms / 1000) }));
}

export interface RatioRow { metric: string; unit: string; baseline: number; other: number; ratio: number; kind: "speed-up" | "ratio" }
/** `other` against `baseline`: speed-ups (baseline time / other time; above 1: other is faster) and counter
 *  ratios (other / baseline; below 1: other does less work). */
export function comparisonRatios(baseline: StatsReport, other: StatsReport): RatioRow[] {
  const sum = (s: StatsReport, f: (b: BounceStats) => number) => s.bounces.reduce((t, b) => t + f(b), 0);
  const times: [string, (s: StatsReport) => number][] = [
    ["total time", (s) => s.totals.total_ms],
    ["trace time", (s) => sum(s, (b) => b.trace_ms)],
    ["shade time", (s) => sum(s, (b) => b.shade_ms)],
  ];
  const counters: [string, string, (s: StatsReport) => number][] = [
    ["rays", "rays", (s) => s.totals.rays],
    ["ray/box tests", "tests", (s) => s.totals.ray_box_tests],
    ["ray/triangle tests", "tests", (s) => s.totals.ray_triangle_tests],
  ];
  return [
    ...times.map(([metric, f]) => ({ metric, unit: "ms", baseline: f(baseline), other: f(other),
                                     ratio: f(baseline) / f(other), kind: "speed-up" as const })),
    ...counters.map(([metric, unit, f]) => ({ metric, unit, baseline: f(baseline), other: f(other),
                                              ratio: f(other) / f(baseline), kind: "ratio" as const })),
  ];
}

export interface AccuracyPoint { method: string; jobId: string; seconds: number; rmse: number; relativeMse: number;
                                 psnrDb: number; spp: number }
/** The succeeded jobs that name a reference: error against it by render time, sorted by method then time. */
export function accuracyPoints(jobs: Job[]): AccuracyPoint[] {
  return jobs
    .filter((j) => j.state === "JOB_STATE_SUCCEEDED" && j.statistics?.vsReference && j.timings?.renderMs !== undefined)
    .map((j) => {
      const r = j.statistics!.vsReference!;
      return { method: j.spec.method ?? "ours", jobId: j.id, seconds: j.timings!.renderMs! / 1000, rmse: r.rmse,
               relativeMse: r.relativeMse, psnrDb: Number(r.psnrDb), spp: j.spec.spp ?? 0 };
    })
    .sort((a, b) => a.method.localeCompare(b.method) || a.seconds - b.seconds);
}

export interface Difference { maxDifference: number; differingPixels: number; pixels: number; image: Uint8ClampedArray<ArrayBuffer> }
/** The per-channel absolute difference of two RGBA images of one size (e.g. canvas ImageData), scaled by `gain`
 *  for viewing; alpha opaque. */
export function imageDifference(a: Uint8ClampedArray, b: Uint8ClampedArray, gain = 8): Difference {
  if (a.length !== b.length) throw new Error(`the images differ in size (${a.length / 4} and ${b.length / 4} pixels)`);
  const image = new Uint8ClampedArray(new ArrayBuffer(a.length));
  let maxDifference = 0, differingPixels = 0;
  for (let i = 0; i < a.length; i += 4) {
    let pixelMax = 0;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(a[i + c] - b[i + c]);
      pixelMax = Math.max(pixelMax, d);
      image[i + c] = d * gain;
    }
    image[i + 3] = 255;
    if (pixelMax > 0) differingPixels++;
    maxDifference = Math.max(maxDifference, pixelMax);
  }
  return { maxDifference, differingPixels, pixels: a.length / 4, image };
}
