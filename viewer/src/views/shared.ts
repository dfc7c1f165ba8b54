// Pieces the job, comparison and accuracy views share.
import { api, request, type Job, type ImageDifference } from "../api";
import { h } from "../dom";
import { formatPsnr } from "../format";
import { jobLabel } from "../shape";

/** Charts as wide as their column: two side by side from 1280 px, one below that, the window's width on a phone. */
export function chartWidth(root: HTMLElement): number {
  const available = Math.max(300, (root.clientWidth || window.innerWidth) - 48);
  return Math.round(available >= 1100 ? Math.min(620, available / 2 - 24) : Math.min(640, available));
}

/** The preview PNG of a job as an <img> (fetched with the token; an <img src> could not send it). */
export async function previewImage(job: Job, exposure: number, previous?: HTMLImageElement, layer = "color"): Promise<HTMLImageElement> {
  const blob = await api.preview(job.id, exposure, layer);
  if (previous?.src.startsWith("blob:")) URL.revokeObjectURL(previous.src);
  const image = h("img", { src: URL.createObjectURL(blob), class: "pixelated", "data-job-id": job.id,
                           alt: `the ${layer === "color" ? "image" : `${layer} layer`} of ${jobLabel(job)}${exposure ? ` at ${exposure} stops` : ""}`, "data-layer": layer,
                           width: job.spec.width, height: job.spec.height });
  await image.decode().catch(() => undefined);
  return image;
}

export function downloadButton(path: string, filename: string, label: string): HTMLElement {
  return h("button", { type: "button", class: "download", onclick: async () => {
    const blob = await (await request(path)).blob();
    const link = h("a", { href: URL.createObjectURL(blob), download: filename });
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 10000);
  } }, label);
}

export function accuracyOf(vs: ImageDifference): [string, string][] {
  return [["reference job", vs.jobId], ["RMSE", vs.rmse.toPrecision(4)], ["relative MSE", vs.relativeMse.toPrecision(4)],
          ["PSNR", formatPsnr(vs.psnrDb)]];
}
