// Two or more jobs: their images side by side with the difference of each against the baseline, the ratios
// (speed-up, counters) against it, and the charts with one bar per job in each bounce.
import { api, type Job, type StatsReport } from "../api";
import { rateChart, raysChart, testsChart, timeChart } from "../charts";
import { clear, h, table } from "../dom";
import { formatCount, formatMs, formatRatio } from "../format";
import { comparisonRatios, groupLabels, imageDifference, jobLabel, raysPerBounce, raysPerSecond, testsPerBounce, timePerBounce } from "../shape";
import { chartWidth, previewImage } from "./shared";

function pixels(image: HTMLImageElement): ImageData {
  const canvas = h("canvas", { width: image.naturalWidth, height: image.naturalHeight });
  const context = canvas.getContext("2d")!;
  context.drawImage(image, 0, 0);
  return context.getImageData(0, 0, canvas.width, canvas.height);
}

function differenceFigure(base: Job, baseImage: HTMLImageElement, other: Job, otherImage: HTMLImageElement): HTMLElement {
  const a = pixels(baseImage), b = pixels(otherImage);
  const gain = 8;
  const caption = h("figcaption", {});
  const canvas = h("canvas", { width: a.width, height: a.height, class: "pixelated difference", role: "img" });
  try {
    const d = imageDifference(a.data, b.data, gain);
    canvas.getContext("2d")!.putImageData(new ImageData(d.image, a.width, a.height), 0, 0);
    canvas.dataset.maxDifference = String(d.maxDifference);
    canvas.dataset.differingPixels = String(d.differingPixels);
    const text = `|${jobLabel(other)} − ${jobLabel(base)}| × ${gain} on the 8-bit previews: ` +
      (d.differingPixels === 0 ? "identical, every pixel 0" :
        `${d.differingPixels.toLocaleString("en")} of ${d.pixels.toLocaleString("en")} pixels differ, at most ${d.maxDifference}/255`);
    caption.textContent = text;
    canvas.setAttribute("aria-label", text);
  } catch (e) {
    caption.textContent = `no difference view: ${(e as Error).message}`;
  }
  return h("figure", { class: "preview", "data-difference": `${base.id}:${other.id}` }, canvas, caption);
}

export function compareView(root: HTMLElement, ids: string[]): () => void {
  let alive = true;
  const load = async () => {
    const jobs = await Promise.all(ids.map((id) => api.job(id)));
    const unfinished = jobs.filter((j) => j.state !== "JOB_STATE_SUCCEEDED");
    if (jobs.length < 2 || unfinished.length) {
      clear(root, h("p", { class: "error", role: "alert" }, jobs.length < 2 ? "a comparison needs two or more jobs" :
        `only succeeded jobs can be compared: ${unfinished.map(jobLabel).join(", ")} ${unfinished.length > 1 ? "have" : "has"} not`));
      return;
    }
    const stats = new Map<string, StatsReport>(await Promise.all(jobs.map(async (j) => [j.id, await api.stats(j.id)] as const)));
    const images = new Map(await Promise.all(jobs.map(async (j) => [j.id, await previewImage(j, 0)] as const)));
    const baselineSelect = h("select", { id: "baseline" }, jobs.map((j) => h("option", { value: j.id }, jobLabel(j))));
    baselineSelect.value = (jobs.find((j) => j.spec.method === "afra") ?? jobs[0]).id;
    const body = h("div", {});
    const draw = () => {
      if (!alive) return;
      const base = jobs.find((j) => j.id === baselineSelect.value)!;
      const others = jobs.filter((j) => j !== base);
      const width = chartWidth(root);
      const labels = groupLabels(jobs);
      const group = (j: Job) => labels.get(j.id)!;
      const ratios = others.flatMap((o) => comparisonRatios(stats.get(base.id)!, stats.get(o.id)!).map((r) => ({ ...r, job: o })));
      clear(body,
        h("section", { class: "card" },
          h("h2", {}, "Images"),
          h("div", { class: "image-row" },
            jobs.map((j) => h("figure", { class: "preview" }, images.get(j.id)!.cloneNode() as HTMLImageElement,
              h("figcaption", {}, `${jobLabel(j)}: ${formatMs(j.timings?.renderMs)}`))),
            others.map((o) => differenceFigure(base, images.get(base.id)!, o, images.get(o.id)!)))),
        h("section", { class: "card" },
          h("h2", {}, "Against the baseline"),
          h("table", { id: "ratios" },
            h("caption", {}, `Speed-up is ${jobLabel(base)}'s time over the other's (above 1×: faster); a counter ratio is the other's count over ${jobLabel(base)}'s (below 1×: less work)`),
            h("thead", {}, h("tr", {}, ["job", "measure", jobLabel(base), "other", ""].map((c) => h("th", { scope: "col" }, c)))),
            h("tbody", {}, ratios.map((r) => h("tr", { "data-job-id": r.job.id, "data-metric": r.metric, "data-ratio": r.ratio },
              h("td", {}, jobLabel(r.job)), h("td", {}, r.metric),
              h("td", {}, r.unit === "ms" ? formatMs(r.baseline) : formatCount(r.baseline, r.unit)),
              h("td", {}, r.unit === "ms" ? formatMs(r.other) : formatCount(r.other, r.unit)),
              h("td", {}, `${r.kind} ${formatRatio(r.ratio)}`)))))),
        h("section", { class: "card charts", "aria-label": "statistics charts, one bar per job" },
          h("h2", {}, "Statistics per bounce, by job"),
          h("div", { class: "chart-grid" },
            timeChart(jobs.flatMap((j) => timePerBounce(stats.get(j.id)!, group(j))), { width, grouped: true }),
            raysChart(jobs.flatMap((j) => raysPerBounce(stats.get(j.id)!, group(j))), { width, grouped: true }),
            testsChart(jobs.flatMap((j) => testsPerBounce(stats.get(j.id)!, group(j))), { width, grouped: true }),
            rateChart(jobs.flatMap((j) => raysPerSecond(stats.get(j.id)!, group(j))), { width, grouped: true }))));
    };
    baselineSelect.addEventListener("change", draw);
    clear(root,
      h("section", { class: "card" }, h("div", { class: "toolbar" }, h("h2", {}, `Comparing ${jobs.length} jobs`),
        h("div", { class: "filter" }, h("label", { for: "baseline" }, "Baseline"), baselineSelect), h("a", { href: "#/jobs" }, "← all jobs")),
        table("The jobs", ["job", "scene", "size", "spp", "bounces", "render time"], jobs.map((j) =>
          [h("a", { href: `#/job/${j.id}` }, jobLabel(j)), j.spec.sceneId.slice(0, 12), `${j.spec.width}×${j.spec.height} px`,
           `${j.spec.spp}`, `${j.spec.bounces}`, formatMs(j.timings?.renderMs)]))),
      body);
    draw();
  };
  load().catch((e) => clear(root, h("p", { class: "error", role: "alert" }, (e as Error).message)));
  return () => { alive = false; };
}
