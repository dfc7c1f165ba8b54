// One job: its image (the PNG preview, with an exposure control), parameters, timings, the effects the scene
// analysis turned on and off with their reasons, the error against its reference, and the statistics' charts.
import { FINAL_STATES, api, type Job, type StatsReport } from "../api";
import { accuracyOf, chartWidth, downloadButton, previewImage } from "./shared";
import { rateChart, raysChart, testsChart, timeChart } from "../charts";
import { clear, h, table } from "../dom";
import { formatCount, formatMs, stateName } from "../format";
import type { JobFeed } from "../live";
import { jobLabel, raysPerBounce, raysPerSecond, testsPerBounce, timePerBounce } from "../shape";
import { progressText } from "./jobs";

function parameters(job: Job): HTMLElement {
  const s = job.spec;
  const environment = s.environment?.auto ? "auto (white sky where nothing emits)"
    : s.environment?.radiance ? `radiance (${s.environment.radiance.x ?? 0}, ${s.environment.radiance.y ?? 0}, ${s.environment.radiance.z ?? 0})` : "black";
  const rows: [string, string][] = [
    ["method", s.method ?? ""], ["scene", s.sceneId], ["size", `${s.width}×${s.height} px`], ["samples per pixel", `${s.spp}`],
    ["bounces", `${s.bounces}`], ["seed", `${s.seed}`], ["threads", `${s.threads} (0: the server's share)`],
    ["environment", environment], ["AOVs", s.aovs ? "yes" : "no"], ["priority", `${s.priority ?? 0}`],
  ];
  if (s.name) rows.push(["name", s.name]);
  if (s.referenceJobId) rows.push(["reference job", s.referenceJobId]);
  return table("Parameters", ["parameter", "value"], rows.map(([k, v]) => [k, v]), "kv");
}

function timings(job: Job, stats: StatsReport): HTMLElement {
  const t = job.timings ?? {};
  return table("Timings and totals", ["measure", "value"], [
    ["queued", formatMs(t.queuedMs)], ["scene load", formatMs(t.loadMs)], ["render", formatMs(t.renderMs)],
    ["build", formatMs(t.buildMs)], ["trace", formatMs(t.traceMs)], ["shade", formatMs(t.shadeMs)], ["write", formatMs(t.writeMs)],
    ["rays", formatCount(stats.totals.rays, "rays")], ["rays per second", formatCount(job.statistics?.raysPerSecond, "rays/s")],
    ["ray/box tests", formatCount(stats.totals.ray_box_tests)], ["ray/triangle tests", formatCount(stats.totals.ray_triangle_tests)],
  ], "kv");
}

function effects(stats: StatsReport): HTMLElement {
  return table("Effects the scene analysis chose", ["effect", "", "why"],
    stats.scene.effects.map((e) => [e.name, h("span", { class: e.enabled ? "on" : "off" }, e.enabled ? "on" : "off"), e.reason]),
    "effects");
}

export function jobView(root: HTMLElement, id: string, feed: JobFeed): () => void {
  let shownFinal = false;
  const render = async (job: Job) => {
    const header = h("div", { class: "toolbar" },
      h("h2", {}, `${jobLabel(job)} `, h("span", { class: `state state-${stateName(job.state)}` }, stateName(job.state))),
      h("a", { href: "#/jobs" }, "← all jobs"));
    if (job.state !== "JOB_STATE_SUCCEEDED") {
      clear(root, h("section", { class: "card" }, header,
        h("progress", { max: 1, value: job.progress?.fraction ?? 0, "aria-label": "progress", "aria-valuetext": progressText(job) }),
        h("p", {}, progressText(job)),
        job.error ? h("p", { class: "error", role: "alert" }, `error: ${job.error}`) : null,
        parameters(job),
        table("History", ["state", "reason", "at"], (job.history ?? []).map((c) => [stateName(c.state), c.reason, c.at]))));
      return;
    }
    shownFinal = true;
    const stats = await api.stats(job.id);
    const width = chartWidth(root);
    const group = jobLabel(job);
    const exposure = h("input", { type: "range", id: "exposure", min: -6, max: 6, step: 0.5, value: 0 });
    const exposureText = h("output", { for: "exposure", id: "exposure-value" }, "+0 stops");
    // The AOV layers of a job rendered with aovs: true (preview.png?layer=).
    const layer = h("select", { id: "layer" }, ["color", "albedo", "normal", "depth"].map((l) => h("option", { value: l }, l)));
    let image = await previewImage(job, 0);
    const redraw = async () => {
      const stops = Number(exposure.value);
      exposureText.textContent = `${stops >= 0 ? "+" : ""}${stops} stops`;
      const next = await previewImage(job, stops, image, layer.value);
      image.replaceWith(next);
      image = next;
    };
    exposure.addEventListener("change", () => void redraw());
    layer.addEventListener("change", () => void redraw());
    const vs = job.statistics?.vsReference;
    clear(root,
      h("section", { class: "card" }, header,
        h("div", { class: "job-top" },
          h("figure", { class: "preview" }, image,
            h("figcaption", {}, `${job.spec.width}×${job.spec.height} px, ${job.spec.spp} spp, 8-bit sRGB preview`),
            h("div", { class: "exposure" }, h("label", { for: "exposure" }, "Exposure"), exposure, exposureText),
            job.spec.aovs ? h("div", { class: "exposure" }, h("label", { for: "layer" }, "Layer"), layer) : null,
            downloadButton(`/v1/jobs/${job.id}/image.exr`, `${job.id}.exr`, "Download the EXR"),
            downloadButton(`/v1/jobs/${job.id}/stats.json`, `${job.id}.json`, "Download stats.json")),
          h("div", { class: "job-tables" }, parameters(job), timings(job, stats),
            vs ? table("Error against the reference", ["measure", "value"], accuracyOf(vs), "kv") : null)),
        (job.warnings ?? []).length ? h("ul", { class: "warnings" }, job.warnings!.map((w) => h("li", {}, w))) : null,
        effects(stats)),
      h("section", { class: "card charts", "aria-label": "statistics charts" },
        h("h2", {}, "Statistics per bounce"),
        h("p", { class: "muted" }, `bounces 0 (camera rays) to ${stats.bounces.length - 1}; ${formatCount(stats.totals.rays, "rays")} in ${formatMs(stats.totals.total_ms)}`),
        h("div", { class: "chart-grid" },
          timeChart(timePerBounce(stats, group), { width, grouped: false }),
          raysChart(raysPerBounce(stats, group), { width, grouped: false }),
          testsChart(testsPerBounce(stats, group), { width, grouped: false }),
          rateChart(raysPerSecond(stats, group), { width, grouped: false }))));
  };
  const show = (job: Job | undefined) => {
    if (!job || shownFinal) return;
    render(job).catch((e) => clear(root, h("p", { class: "error", role: "alert" }, (e as Error).message)));
  };
  api.job(id).then((job) => {
    if (!FINAL_STATES.has(job.state)) feed.put(job);
    show(job);
  }).catch((e) => clear(root, h("p", { class: "error", role: "alert" }, `job ${id}: ${(e as Error).message}`)));
  return feed.subscribe(() => {
    const job = feed.jobs.get(id);
    if (job && !shownFinal) show(job);
  });
}
