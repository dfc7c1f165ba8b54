// The jobs view: scene upload (drag and drop, or a file chooser), the submit form built from GET /v1/methods,
// filters, and the live table with progress bars, cancel buttons and the selection for a comparison.
import { ApiError, FINAL_STATES, api, type Job, type Method, type Scene } from "../api";
import { clear, h } from "../dom";
import { fieldForError, formFields, jobBody, type FormField } from "../form";
import { formatMs, formatPercent, stateName } from "../format";
import type { JobFeed } from "../live";
import { jobLabel } from "../shape";

export interface JobsContext { feed: JobFeed; scenes: Scene[]; methods: Method[]; reloadScenes: () => Promise<void> }

const selected: string[] = [];  // kept across redraws and visits, in the order of clicking

function sceneName(scenes: Scene[], id: string): string {
  return scenes.find((s) => s.id === id)?.name ?? id.slice(0, 10);
}

export function progressText(job: Job): string {
  const p = job.progress ?? {};
  const parts = [stateName(job.state)];
  if (job.state === "JOB_STATE_RUNNING" && p.phase) {
    parts.push(p.phase === "trace" || p.phase === "shade" ? `${p.phase}, bounce ${p.bounce ?? 0}` : p.phase);
  }
  parts.push(formatPercent(p.fraction));
  if (job.state === "JOB_STATE_RUNNING" && p.etaSeconds !== undefined) parts.push(`${formatMs(p.etaSeconds * 1000)} left`);
  return parts.join(" · ");
}

function jobTime(job: Job): string {
  if (job.timings?.renderMs) return formatMs(job.timings.renderMs);
  return "–";
}

/** Files from a drop: folders are walked, so that a model folder keeps its relative paths. */
async function droppedFiles(data: DataTransfer): Promise<{ files: File[]; paths: string[] }> {
  const files: File[] = [], paths: string[] = [];
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  const walk = async (entry: any, prefix: string): Promise<void> => {
    if (entry.isFile) {
      const file: File = await new Promise((resolve, reject) => entry.file(resolve, reject));
      files.push(file);
      paths.push(prefix + file.name);
    } else if (entry.isDirectory) {
      const reader = entry.createReader();
      // eslint-disable-next-line @typescript-eslint/no-explicit-any
      const entries: any[] = await new Promise((resolve, reject) => reader.readEntries(resolve, reject));
      for (const e of entries) await walk(e, `${prefix}${entry.name}/`);
    }
  };
  const entries = Array.from(data.items ?? []).map((i) => i.webkitGetAsEntry?.()).filter(Boolean);
  if (entries.length > 0 && entries.length === (data.items?.length ?? 0)) {
    // A dropped folder: its name is not part of the paths inside the model.
    for (const entry of entries) {
      if (entry!.isDirectory && entries.length === 1) {
        const reader = (entry as FileSystemDirectoryEntry).createReader();
        const inner: FileSystemEntry[] = await new Promise((resolve, reject) => reader.readEntries(resolve, reject));
        for (const e of inner) await walk(e, "");
      } else {
        await walk(entry, "");
      }
    }
  } else {
    for (const f of Array.from(data.files)) { files.push(f); paths.push(f.name); }
  }
  return { files, paths };
}

function uploadSection(ctx: JobsContext, onUploaded: (scene: Scene) => void): HTMLElement {
  const status = h("p", { class: "upload-status", role: "status", "aria-live": "polite" });
  const upload = async (files: File[], paths: string[]) => {
    if (files.length === 0) return;
    status.textContent = `uploading ${files.length} file(s)…`;
    status.className = "upload-status";
    try {
      const scene = await api.upload(files, paths);
      status.textContent = `uploaded “${scene.name}”: ${Number(scene.triangles ?? 0).toLocaleString("en")} triangles` +
        (scene.warnings?.length ? ` (warnings: ${scene.warnings.join("; ")})` : "");
      status.dataset.sceneId = scene.id;
      await ctx.reloadScenes();
      onUploaded(scene);
    } catch (e) {
      status.textContent = `upload refused: ${(e as Error).message}`;
      status.className = "upload-status error";
    }
  };
  // Reached through the drop zone (Enter or Space), not by Tab: it is invisible.
  const input = h("input", { type: "file", id: "scene-files", tabindex: -1, multiple: true, accept: ".glb,.gltf,.bin,.zip,.png,.jpg,.jpeg,.ktx2,.webp",
                             onchange: () => {
                               const files = Array.from(input.files ?? []);
                               void upload(files, files.map((f) => f.name));
                               input.value = "";
                             } });
  const zone = h("div", { class: "drop-zone", id: "drop-zone", tabindex: 0, role: "button",
                          "aria-describedby": "drop-help",
                          onkeydown: (e: KeyboardEvent) => { if (e.key === "Enter" || e.key === " ") { e.preventDefault(); input.click(); } },
                          onclick: () => input.click(),
                          ondragover: (e: DragEvent) => { e.preventDefault(); zone.classList.add("over"); },
                          ondragleave: () => zone.classList.remove("over"),
                          ondrop: async (e: DragEvent) => {
                            e.preventDefault();
                            zone.classList.remove("over");
                            if (!e.dataTransfer) return;
                            const { files, paths } = await droppedFiles(e.dataTransfer);
                            await upload(files, paths);
                          } },
    h("strong", {}, "Upload a scene"),
    h("span", { id: "drop-help" }, "Drop a .glb, a .gltf with its buffers and textures (or its folder), or a .zip here; or press Enter to choose files."));
  return h("section", { class: "card upload", "aria-labelledby": "upload-title" },
    h("h2", { id: "upload-title" }, "Scenes"), zone, h("label", { class: "visually-hidden", for: "scene-files" }, "Scene files"),
    input, status);
}

function fieldInput(field: FormField, ctx: JobsContext): HTMLElement {
  const id = `field-${field.name}`;
  const common = { id, name: field.name, "aria-describedby": `${id}-help ${id}-error` };
  let control: HTMLElement;
  if (field.kind === "select") {
    const options: [string, string][] = [];
    if (field.name === "sceneId") for (const s of ctx.scenes) options.push([s.id, `${s.name}${s.builtin ? " (built in)" : ""}`]);
    if (field.name === "method") for (const m of ctx.methods) options.push([m.name, m.name]);
    if (field.name === "referenceJobId") {
      options.push(["", "none"]);
      for (const j of [...ctx.feed.jobs.values()].filter((j) => j.state === "JOB_STATE_SUCCEEDED")) {
        options.push([j.id, `${jobLabel(j)} · ${j.spec.width}×${j.spec.height} · ${j.spec.spp} spp`]);
      }
    }
    control = h("select", common, options.map(([v, t]) => h("option", { value: v, selected: v === field.defaultValue }, t)));
    if (field.name === "referenceJobId") {
      // Jobs succeed while the form is open: the list is made again when the control is about to be used.
      control.addEventListener("focus", () => {
        const select = control as HTMLSelectElement, value = select.value;
        clear(select, h("option", { value: "" }, "none"), ...[...ctx.feed.jobs.values()].filter((j) => j.state === "JOB_STATE_SUCCEEDED")
          .map((j) => h("option", { value: j.id }, `${jobLabel(j)} · ${j.spec.width}×${j.spec.height} · ${j.spec.spp} spp`)));
        select.value = value;
      });
    }
  } else if (field.kind === "checkbox") {
    control = h("input", { ...common, type: "checkbox", checked: field.defaultValue === "true" });
  } else {
    control = h("input", { ...common, type: field.kind === "number" ? "number" : "text", value: field.defaultValue,
                           min: field.min, max: field.max && /^\d+$/.test(field.max) ? field.max : undefined,
                           step: field.name === "environment" ? "any" : undefined, inputmode: field.kind === "number" ? "decimal" : undefined });
  }
  control.title = field.description;
  return h("div", { class: `field field-${field.kind}`, "data-field": field.name },
    h("label", { for: id }, field.label),
    control,
    h("small", { id: `${id}-help`, class: "help" }, field.help),
    h("p", { id: `${id}-error`, class: "field-error", role: "alert", "aria-live": "assertive" }));
}

function submitSection(ctx: JobsContext): HTMLElement {
  const fields = formFields(ctx.methods);
  const summary = h("p", { class: "form-error", role: "alert", id: "form-error" });
  const done = h("p", { class: "form-done", role: "status", id: "form-done" });
  const autoSky = h("input", { type: "checkbox", id: "field-auto-sky", name: "autoSky" });
  const form = h("form", { id: "submit-form", novalidate: true, "aria-labelledby": "submit-title" },
    h("h2", { id: "submit-title" }, "Submit a job"),
    h("div", { class: "fields" }, fields.filter((f) => !f.advanced).map((f) => fieldInput(f, ctx)),
      h("div", { class: "field field-checkbox" }, h("label", { for: "field-auto-sky" }, "White sky where nothing emits"), autoSky,
        h("small", { class: "help" }, "for scenes without lights"))),
    h("details", { class: "advanced" }, h("summary", {}, "More parameters"),
      h("div", { class: "fields" }, fields.filter((f) => f.advanced).map((f) => fieldInput(f, ctx)))),
    summary, done,
    h("button", { type: "submit", id: "submit-job" }, "Submit"));
  form.addEventListener("submit", async (event) => {
    event.preventDefault();
    for (const e of form.querySelectorAll(".field-error")) e.textContent = "";
    for (const e of form.querySelectorAll("[aria-invalid]")) e.removeAttribute("aria-invalid");
    summary.textContent = "";
    done.textContent = "";
    const values: Record<string, string> = {};
    for (const f of fields) {
      const control = form.querySelector<HTMLInputElement | HTMLSelectElement>(`#field-${f.name}`)!;
      values[f.name] = control instanceof HTMLInputElement && control.type === "checkbox" ? String(control.checked) : control.value;
    }
    try {
      const job = await api.submit(jobBody(values, autoSky.checked));
      ctx.feed.put(job);
      done.textContent = `submitted ${jobLabel(job)}`;
    } catch (e) {
      const error = e as ApiError;
      const name = fieldForError(error.field ?? "", fields.map((f) => f.name));
      if (name) {
        form.querySelector(`#field-${name}-error`)!.textContent = error.message;
        form.querySelector(`#field-${name}`)!.setAttribute("aria-invalid", "true");
        form.querySelector(`#field-${name}`)!.closest("details")?.setAttribute("open", "");
        (form.querySelector(`#field-${name}`) as HTMLElement).focus();
      } else {
        summary.textContent = `refused: ${error.message}`;
      }
    }
  });
  return h("section", { class: "card" }, form);
}

function filterControl(id: string, label: string, options: [string, string][], onchange: () => void): HTMLElement {
  return h("div", { class: "filter" }, h("label", { for: id }, label),
    h("select", { id, onchange }, h("option", { value: "" }, "all"), options.map(([v, t]) => h("option", { value: v }, t))));
}

export function jobsView(root: HTMLElement, ctx: JobsContext): () => void {
  const body = h("tbody", {});
  const compare = h("button", { type: "button", id: "compare-selected", disabled: true,
                                onclick: () => { location.hash = `#/compare/${selected.join(",")}`; } }, "Compare selected");
  const message = h("p", { class: "error", role: "alert" });
  const redraw = () => {
    const state = (root.querySelector("#filter-state") as HTMLSelectElement).value;
    const method = (root.querySelector("#filter-method") as HTMLSelectElement).value;
    const scene = (root.querySelector("#filter-scene") as HTMLSelectElement).value;
    message.textContent = ctx.feed.error ? ctx.feed.error.message : "";
    const jobs = [...ctx.feed.jobs.values()]
      .filter((j) => (!state || j.state === state) && (!method || j.spec.method === method) && (!scene || j.spec.sceneId === scene))
      .sort((a, b) => (b.createdAt ?? "").localeCompare(a.createdAt ?? "") || b.id.localeCompare(a.id));
    // Redrawn on every event: the focused control (a checkbox, a cancel button, a link) keeps the focus.
    const active = document.activeElement as HTMLElement | null;
    const activeRow = active?.closest("tr")?.dataset.jobId;
    const activeKind = active ? `${active.tagName}.${active.className}` : "";
    clear(body, ...jobs.map((job) => {
      const fraction = job.progress?.fraction ?? 0;
      const check = h("input", { type: "checkbox", checked: selected.includes(job.id), disabled: job.state !== "JOB_STATE_SUCCEEDED",
                                 "aria-label": `select ${jobLabel(job)} for comparison`,
                                 onchange: () => {
                                   const at = selected.indexOf(job.id);
                                   if (check.checked && at < 0) selected.push(job.id);
                                   if (!check.checked && at >= 0) selected.splice(at, 1);
                                   updateCompare();
                                 } });
      const cancellable = !FINAL_STATES.has(job.state) && job.state !== "JOB_STATE_CANCELLING";
      const requeueable = job.state === "JOB_STATE_FAILED" || job.state === "JOB_STATE_CANCELLED";
      const act = (label: string, className: string, call: () => Promise<void>) =>
        h("button", { type: "button", class: className, "aria-label": `${label.toLowerCase()} ${jobLabel(job)}`,
                      onclick: async (e: Event) => {
                        (e.target as HTMLButtonElement).disabled = true;
                        try { await call(); } catch (err) { message.textContent = (err as Error).message; }
                      } }, label);
      return h("tr", { "data-job-id": job.id, "data-state": job.state, "data-method": job.spec.method ?? "",
                       "data-events": ctx.feed.events.get(job.id) ?? 0 },
        h("td", {}, check),
        h("td", {}, h("a", { href: `#/job/${job.id}` }, jobLabel(job)), job.spec.name ? h("div", { class: "muted" }, job.spec.name) : null),
        h("td", { class: `state state-${stateName(job.state)}` }, stateName(job.state)),
        h("td", { class: "progress-cell" },
          h("progress", { max: 1, value: fraction, "aria-label": `progress of ${jobLabel(job)}`,
                          "aria-valuetext": progressText(job), "data-fraction": fraction }),
          h("span", { class: "progress-text" }, progressText(job))),
        h("td", {}, job.spec.method ?? ""),
        h("td", {}, sceneName(ctx.scenes, job.spec.sceneId)),
        h("td", {}, `${job.spec.width}×${job.spec.height}`),
        h("td", {}, `${job.spec.spp}`),
        h("td", {}, jobTime(job)),
        h("td", { class: "actions" },
          cancellable ? act("Cancel", "cancel", async () => ctx.feed.put(await api.cancel(job.id))) : null,
          requeueable ? act("Requeue", "requeue", async () => ctx.feed.put(await api.requeue(job.id))) : null,
          FINAL_STATES.has(job.state) ? act("Delete", "delete", async () => {
            await api.remove(job.id);
            const at = selected.indexOf(job.id);
            if (at >= 0) selected.splice(at, 1);
            updateCompare();
            ctx.feed.drop(job.id);
          }) : null));
    }));
    if (jobs.length === 0) {
      body.append(h("tr", {}, h("td", { colspan: 10, class: "muted" },
        ctx.feed.jobs.size ? "No job matches the filters." : "No jobs yet: submit one with the form below.")));
    }
    if (activeRow) {
      const row = body.querySelector(`tr[data-job-id="${activeRow}"]`);
      const again = [...(row?.querySelectorAll<HTMLElement>("input, a, button") ?? [])]
        .find((e) => `${e.tagName}.${e.className}` === activeKind);
      again?.focus();
    }
  };
  const updateCompare = () => {
    compare.disabled = selected.length < 2;
    compare.textContent = `Compare selected (${selected.length})`;
  };
  const states = ["QUEUED", "RUNNING", "CANCELLING", "SUCCEEDED", "FAILED", "CANCELLED"].map((s) => [`JOB_STATE_${s}`, s.toLowerCase()] as [string, string]);
  const filters = h("div", { class: "filters", role: "group", "aria-label": "filters" },
    filterControl("filter-state", "State", states, redraw),
    filterControl("filter-method", "Method", ctx.methods.map((m) => [m.name, m.name]), redraw),
    filterControl("filter-scene", "Scene", ctx.scenes.map((s) => [s.id, s.name]), redraw));
  const submit = submitSection(ctx);
  const upload = uploadSection(ctx, (scene) => {
    // The new scene in the form's scene list, chosen.
    const select = submit.querySelector<HTMLSelectElement>("#field-sceneId")!;
    clear(select, ...ctx.scenes.map((s) => h("option", { value: s.id, selected: s.id === scene.id }, s.name)));
  });
  clear(root,
    h("section", { class: "card jobs", "aria-labelledby": "jobs-title" },
      h("div", { class: "toolbar" }, h("h2", { id: "jobs-title" }, "Jobs"), filters, compare),
      message,
      h("div", { class: "table-scroll" },
        h("table", { id: "jobs-table" },
          h("caption", { class: "visually-hidden" }, "Jobs, newest first, updated live"),
          h("thead", {}, h("tr", {}, ["", "Job", "State", "Progress", "Method", "Scene", "Size (px)", "spp", "Render time", ""]
            .map((c) => h("th", { scope: "col" }, c)))),
          body))),
    h("div", { class: "columns" }, upload, submit));
  updateCompare();
  redraw();
  return ctx.feed.subscribe(redraw);
}
