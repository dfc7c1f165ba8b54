// Accuracy vs time: every succeeded job that names a reference, its error against it by render time, one line per
// method; and a form that submits such a series (spp doubling) for the methods chosen.
import { FINAL_STATES, api, type Job, type Method } from "../api";
import { accuracyChart } from "../charts";
import { clear, h } from "../dom";
import { formatMs, formatPsnr } from "../format";
import type { JobFeed } from "../live";
import { accuracyPoints, jobLabel } from "../shape";
import { chartWidth } from "./shared";

function seriesForm(feed: JobFeed, methods: Method[]): HTMLElement {
  const references = [...feed.jobs.values()].filter((j) => j.state === "JOB_STATE_SUCCEEDED");
  const reference = h("select", { id: "series-reference" },
    references.map((j) => h("option", { value: j.id }, `${jobLabel(j)} · ${j.spec.width}×${j.spec.height} · ${j.spec.spp} spp`)));
  const spps = h("input", { id: "series-spp", type: "text", value: "1,2,4,8", inputmode: "numeric" });
  const boxes = methods.map((m) => h("label", { class: "inline" }, h("input", { type: "checkbox", value: m.name, checked: m.name !== "embree" }), ` ${m.name}`));
  const status = h("p", { role: "status" });
  const form = h("form", { novalidate: true, "aria-labelledby": "series-title" },
    h("h2", { id: "series-title" }, "Submit a series against a reference"),
    h("p", { class: "muted" }, "The reference's scene, size, bounces and environment; each method at each spp (another seed), with referenceJobId set."),
    h("div", { class: "fields" },
      h("div", { class: "field" }, h("label", { for: "series-reference" }, "Reference job"), reference),
      h("div", { class: "field" }, h("label", { for: "series-spp" }, "Samples per pixel (comma-separated)"), spps),
      h("fieldset", { class: "field" }, h("legend", {}, "Methods"), boxes)),
    status, h("button", { type: "submit" }, "Submit the series"));
  form.addEventListener("submit", async (e) => {
    e.preventDefault();
    const ref = references.find((j) => j.id === reference.value);
    if (!ref) { status.textContent = "choose a succeeded job as the reference"; return; }
    const chosen = boxes.map((b) => b.querySelector("input")!).filter((i) => i.checked).map((i) => i.value);
    const counts = spps.value.split(",").map((s) => s.trim()).filter(Boolean);
    let submitted = 0;
    try {
      for (const method of chosen) {
        for (const spp of counts) {
          const { sceneId, width, height, bounces, environment } = ref.spec;
          feed.put(await api.submit({ sceneId, width, height, bounces, environment, method, spp: Number(spp) || (spp as unknown as number),
                                      seed: "2", referenceJobId: ref.id }));
          submitted++;
        }
      }
      status.textContent = `submitted ${submitted} jobs`;
    } catch (err) {
      status.textContent = `refused after ${submitted} jobs: ${(err as Error).message}`;
    }
  });
  return form;
}

export function accuracyView(root: HTMLElement, feed: JobFeed, methods: Method[]): () => void {
  const charts = h("div", { class: "chart-grid" });
  const list = h("div", {});
  let last = "";
  const draw = () => {
    const jobs: Job[] = [...feed.jobs.values()];
    const points = accuracyPoints(jobs);
    const key = points.map((p) => p.jobId).join();
    if (key === last) return;
    last = key;
    const width = chartWidth(root);
    if (points.length === 0) {
      clear(charts, h("p", {}, "No succeeded job names a reference yet: submit a job with “Reference job” set (or a series below)."));
    } else {
      clear(charts, accuracyChart(points, "rmse", { width, grouped: false }), accuracyChart(points, "relativeMse", { width, grouped: false }));
    }
    const byId = new Map(jobs.map((j) => [j.id, j]));
    clear(list, h("table", { id: "accuracy-table" }, h("caption", {}, "Jobs with a reference"),
      h("thead", {}, h("tr", {}, ["job", "spp", "render time", "RMSE", "relative MSE", "PSNR", "reference"].map((c) => h("th", { scope: "col" }, c)))),
      h("tbody", {}, points.map((p) => {
        const j = byId.get(p.jobId)!;
        return h("tr", {}, h("td", {}, h("a", { href: `#/job/${j.id}` }, jobLabel(j))), h("td", {}, `${p.spp}`),
          h("td", {}, formatMs(p.seconds * 1000)), h("td", {}, p.rmse.toPrecision(4)), h("td", {}, p.relativeMse.toPrecision(4)),
          h("td", {}, formatPsnr(j.statistics!.vsReference!.psnrDb)), h("td", {}, j.statistics!.vsReference!.jobId.slice(0, 6)));
      }))));
  };
  const pending = () => [...feed.jobs.values()].filter((j) => j.spec.referenceJobId && !FINAL_STATES.has(j.state)).length;
  const note = h("p", { class: "muted", role: "status" });
  clear(root,
    h("section", { class: "card" }, h("h2", {}, "Accuracy vs time"),
      h("p", { class: "muted" }, "Error against each job's reference image by render time, one line per method: what accuracy costs in time."),
      note, charts, list),
    h("section", { class: "card" }, seriesForm(feed, methods)));
  draw();
  return feed.subscribe(() => {
    const n = pending();
    note.textContent = n ? `${n} job(s) with a reference still running` : "";
    draw();
  });
}
