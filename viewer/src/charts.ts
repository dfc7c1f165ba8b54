// The charts: rows of shape.ts drawn as SVG by Observable Plot. Every mark that stands for a number carries it
// as data-* attributes (and a <title> with its unit), so that a test, or a person with a screen reader's element
// list, reads the exact value of stats.json that the bar or dot shows.
import * as Plot from "@observablehq/plot";
import { formatCount, formatMs } from "./format";
import type { AccuracyPoint, RateRow, RayRow, TestRow, TimeRow } from "./shape";

type Attrs<T> = (d: T) => Record<string, string | number>;

/** A Plot render transform that puts attrs(datum) on the mark's i-th element (marks draw one element per datum
 *  of their index, in order). */
function tagged<T>(data: T[], attrs: Attrs<T>) {
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  return (index: number[], scales: any, values: any, dimensions: any, context: any, next: any) => {
    const g = next(index, scales, values, dimensions, context) as SVGGElement;
    const elements = Array.from(g.children);
    index.forEach((i, k) => {
      const element = elements[k];
      if (!element) return;
      for (const [name, value] of Object.entries(attrs(data[i]))) element.setAttribute(`data-${name}`, String(value));
    });
    return g;
  };
}

export interface ChartOptions { width: number; grouped: boolean }

function finish(chart: SVGSVGElement | HTMLElement, name: string, label: string): HTMLElement {
  const figure = document.createElement("figure");
  figure.className = "chart";
  figure.dataset.chart = name;
  const caption = document.createElement("figcaption");
  caption.textContent = label;
  figure.append(caption, chart);
  chart.setAttribute("role", "img");
  chart.setAttribute("aria-label", label);
  return figure;
}

/** Narrow grouped charts (a phone) turn their job names to fit under the bars. */
function narrow(options: ChartOptions): boolean { return options.grouped && options.width < 520; }

function common(options: ChartOptions) {
  return { width: options.width, height: 240, marginLeft: 64, marginRight: options.grouped ? 90 : 20,
           marginBottom: narrow(options) ? 52 : 36, style: { fontSize: "12px" }, color: { legend: true } };
}

interface BounceBars<T> {
  name: string;         // data-chart
  caption: string;
  y: keyof T & string;  // the value each bar stands for
  yLabel: string;
  tickFormat?: string;  // "s": SI prefixes (counts)
  fill: string;         // a channel name, or a colour
  domain?: string[];
  range?: string[];
  legend?: boolean;
  marginTop?: number;
  title: (d: T) => string;
  attrs: Attrs<T>;
}

/** Bars per bounce (stacked where `fill` is a channel); grouped: one bar per job within each bounce. */
function bounceBars<T>(rows: T[], options: ChartOptions, c: BounceBars<T>): HTMLElement {
  const x = options.grouped ? { fx: "bounce", x: "group" } : { x: "bounce" };
  const chart = Plot.plot({
    ...common(options),
    ...(c.marginTop ? { marginTop: c.marginTop } : {}),
    x: { label: options.grouped ? null : "bounce", tickRotate: narrow(options) ? -45 : 0 },
    fx: { label: "bounce" },
    y: { label: c.yLabel, grid: true, tickFormat: c.tickFormat },
    color: { legend: c.legend ?? true, domain: c.domain, range: c.range },
    marks: [
      Plot.barY(rows, { ...x, y: c.y, fill: c.fill, title: c.title, render: tagged(rows, c.attrs) }),
      Plot.ruleY([0]),
    ],
  });
  return finish(chart, c.name, c.caption);
}

/** Stacked bars of trace and shade time per bounce. */
export function timeChart(rows: TimeRow[], options: ChartOptions): HTMLElement {
  return bounceBars(rows, options, {
    name: "time-per-bounce", caption: "Time per bounce: trace and shade (ms)", y: "ms", yLabel: "time (ms)",
    fill: "part", domain: ["trace", "shade"], range: ["#4269d0", "#efb118"],
    title: (d) => `${d.group} bounce ${d.bounce}: ${d.part} ${formatMs(d.ms)}`,
    attrs: (d) => ({ group: d.group, bounce: d.bounce, part: d.part, ms: d.ms }),
  });
}

export function raysChart(rows: RayRow[], options: ChartOptions): HTMLElement {
  return bounceBars(rows, options, {
    name: "rays-per-bounce", caption: "Rays per bounce by kind", y: "rays", yLabel: "rays", tickFormat: "s",
    fill: "kind", domain: ["camera", "secondary", "shadow", "refraction", "continuation"],
    title: (d) => `${d.group} bounce ${d.bounce}: ${formatCount(d.rays)} ${d.kind} rays`,
    attrs: (d) => ({ group: d.group, bounce: d.bounce, kind: d.kind, rays: d.rays }),
  });
}

export function testsChart(rows: TestRow[], options: ChartOptions): HTMLElement {
  // Side by side within each bounce: box tests outnumber triangle tests several times over. Grouped by job: a row
  // of facets per test, a bar per job in each bounce.
  const channels = options.grouped ? { fx: "bounce", fy: "test", x: "group" } : { fx: "bounce", x: "test" };
  const chart = Plot.plot({
    ...common(options),
    height: options.grouped ? 340 : 220,
    fx: { label: "bounce" },
    fy: { label: null },
    x: { label: null, axis: options.grouped ? "bottom" : null, tickRotate: narrow(options) ? -45 : 0 },
    y: { label: "tests", grid: true, tickFormat: "s" },
    color: { legend: true, domain: ["ray/box", "ray/triangle"], range: ["#3ca951", "#ff725c"] },
    marks: [
      Plot.barY(rows, { ...channels, y: "tests", fill: "test",
                        title: (d: TestRow) => `${d.group} bounce ${d.bounce}: ${formatCount(d.tests)} ${d.test} tests`,
                        render: tagged(rows, (d) => ({ group: d.group, bounce: d.bounce, test: d.test, tests: d.tests })) }),
      Plot.ruleY([0]),
    ],
  });
  return finish(chart, "tests-per-bounce", "Ray/box and ray/triangle tests per bounce");
}

export function rateChart(rows: RateRow[], options: ChartOptions): HTMLElement {
  return bounceBars(rows, options, {
    name: "rays-per-second", caption: "Rays per second of trace time, per bounce", y: "raysPerSecond",
    yLabel: "rays per second of trace time", tickFormat: "s", fill: options.grouped ? "group" : "#6cc5b0", legend: options.grouped,
    marginTop: 30,
    title: (d) => `${d.group} bounce ${d.bounce}: ${formatCount(d.raysPerSecond, "rays/s")}`,
    attrs: (d) => ({ group: d.group, bounce: d.bounce, "rays-per-second": d.raysPerSecond }),
  });
}

/** Error against the reference by render time, one line per method (log y). */
export function accuracyChart(points: AccuracyPoint[], metric: "rmse" | "relativeMse", options: ChartOptions): HTMLElement {
  const finite = points.filter((p) => Number.isFinite(p[metric]) && p[metric] > 0);
  const chart = Plot.plot({
    ...common(options),
    height: 300,
    x: { label: "render time (s)", grid: true },
    y: { label: metric === "rmse" ? "RMSE against the reference" : "relative MSE against the reference", type: "log", grid: true, tickFormat: "~g" },
    color: { legend: true },
    marks: [
      Plot.line(finite, { x: "seconds", y: metric, stroke: "method" }),
      Plot.dot(finite, { x: "seconds", y: metric, fill: "method", r: 4,
                         title: (d: AccuracyPoint) => `${d.method}, ${d.spp} spp: ${d[metric].toPrecision(3)} in ${d.seconds.toFixed(3)} s`,
                         render: tagged(finite, (d) => ({ method: d.method, job: d.jobId, seconds: d.seconds, value: d[metric] })) }),
    ],
  });
  return finish(chart, `accuracy-${metric}`, `${metric === "rmse" ? "RMSE" : "Relative MSE"} against the reference vs render time`);
}
