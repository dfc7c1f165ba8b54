// The submit form's model, from GET /v1/methods (pure; test/form.test.ts): which RenderJob fields it shows, with
// the server's defaults and bounds, how the typed values become the request body, and at which input a refusal
// that names a field ("environment.radiance.x") is shown.
import type { Method, RenderJob } from "./api";

export interface FormField {
  name: string;          // the RenderJob field (JSON name); "environment" stands for its radiance
  label: string;
  advanced: boolean;     // shown under "More parameters"
  help: string;          // the short line under the input: the bounds, or the description's first clause
  kind: "number" | "text" | "checkbox" | "select";
  defaultValue: string;
  min?: string;
  max?: string;
  description: string;
}

/** The fields the form offers, in the server's order; camera, labels and clientToken are left to the API. */
const SHOWN = ["sceneId", "method", "width", "height", "spp", "bounces", "environment", "seed", "threads", "aovs",
               "name", "priority", "referenceJobId"];
const ADVANCED = ["seed", "threads", "aovs", "name", "priority", "referenceJobId"];
const LABELS: Record<string, string> = {
  sceneId: "Scene", method: "Method", width: "Width (px)", height: "Height (px)", spp: "Samples per pixel",
  bounces: "Bounces", environment: "Sky radiance (grey, 0 = black)", seed: "Seed", threads: "Threads (0 = server's share)",
  aovs: "AOV layers in the EXR", name: "Name", priority: "Priority", referenceJobId: "Reference job (error against it)",
};

export function formFields(methods: Method[]): FormField[] {
  const parameters = methods[0]?.parameters ?? [];
  return SHOWN.flatMap((name) => {
    const p = parameters.find((q) => q.name === name);
    if (!p) return [];
    let kind: FormField["kind"] = "text";
    if (["int32", "uint64"].includes(p.type)) kind = "number";
    if (p.type === "bool") kind = "checkbox";
    if (["sceneId", "method", "referenceJobId"].includes(name)) kind = "select";
    let defaultValue = p.defaultValue;
    let min = p.minimum || undefined, max = p.maximum || undefined;
    if (name === "environment") {
      kind = "number";
      defaultValue = String(JSON.parse(p.defaultValue || "{}")?.radiance?.x ?? 0);
    }
    if (kind !== "number") { min = undefined; max = undefined; }
    const help = min !== undefined && max !== undefined ? `${min}–${max}${name === "spp" ? ", and width × height × spp within the server's limit" : ""}`
      : p.description.split(/[;(]/)[0].trim();
    return [{ name, label: LABELS[name] ?? name, kind, defaultValue, min, max, description: p.description, help,
              advanced: ADVANCED.includes(name) }];
  });
}

/** The request body from the form's values (name -> text, "true"/"false" for checkboxes). Empty inputs are left
 *  out (the server's default); numbers that do not parse are sent as typed, so that the server names them. */
export function jobBody(values: Record<string, string>, autoSky: boolean): RenderJob {
  const body: Record<string, unknown> = {};
  for (const [name, text] of Object.entries(values)) {
    const value = text.trim();
    if (value === "") continue;
    if (name === "environment") continue;
    if (name === "aovs") { body.aovs = value === "true"; continue; }
    if (["width", "height", "spp", "bounces", "threads", "priority"].includes(name)) {
      body[name] = /^-?\d+(\.\d+)?(e\d+)?$/i.test(value) ? Number(value) : value;
    } else {
      body[name] = value;  // seed (uint64) goes as a string, as proto3 JSON has it
    }
  }
  const grey = (values.environment ?? "").trim();
  if (autoSky) {
    body.environment = { auto: true };
  } else if (grey !== "" && Number(grey) !== 0) {
    const v = /^-?[\d.e+]+$/i.test(grey) ? Number(grey) : grey;
    body.environment = { radiance: { x: v, y: v, z: v } };
  }
  return body as unknown as RenderJob;
}

/** The form field a refusal's field belongs to: "width" -> width, "environment.radiance.x" -> environment; "" when
 *  the form has none (the message is then shown above the form). */
export function fieldForError(errorField: string, fieldNames: string[]): string {
  if (!errorField) return "";
  const top = errorField.split(/[.[]/)[0];
  return fieldNames.includes(top) ? top : "";
}
