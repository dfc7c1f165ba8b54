// The render service's HTTP API as the viewer uses it: the types of proto/dacrt/v1/render.proto's JSON mapping
// (lowerCamelCase, 64-bit integers as strings) and of stats.json, and fetch() with the bearer token. Every refusal
// becomes an ApiError carrying the server's error body (code, message, field); an unreachable server one with
// status 0.

export type JobState =
  | "JOB_STATE_QUEUED" | "JOB_STATE_RUNNING" | "JOB_STATE_SUCCEEDED" | "JOB_STATE_FAILED"
  | "JOB_STATE_CANCELLED" | "JOB_STATE_CANCELLING";

export const FINAL_STATES: ReadonlySet<string> = new Set(["JOB_STATE_SUCCEEDED", "JOB_STATE_FAILED", "JOB_STATE_CANCELLED"]);

export interface Vec3 { x?: number; y?: number; z?: number }
export interface RenderJob {
  sceneId: string; width?: number; height?: number; spp?: number; bounces?: number; method?: string;
  seed?: string; threads?: number; aovs?: boolean; name?: string; priority?: number; referenceJobId?: string;
  environment?: { radiance?: Vec3; auto?: boolean };
  camera?: unknown; labels?: Record<string, string>; clientToken?: string;
}
export interface Effect { name: string; enabled: boolean; reason: string }
export interface ImageDifference { jobId: string; rmse: number; relativeMse: number; psnrDb: number | string }
export interface Job {
  id: string;
  spec: RenderJob;
  state: JobState;
  progress?: { fraction?: number; phase?: string; bounce?: number; etaSeconds?: number };
  history?: { state: JobState; reason: string; at: string }[];
  error?: string;
  timings?: { queuedMs?: number; loadMs?: number; renderMs?: number; buildMs?: number; traceMs?: number;
              shadeMs?: number; writeMs?: number };
  statistics?: { rays?: string; raysPerSecond?: number; effects?: Effect[]; vsReference?: ImageDifference };
  createdAt?: string;
  warnings?: string[];
}
export interface Scene { id: string; name: string; builtin?: boolean; triangles?: string; effects?: Effect[];
                         warnings?: string[]; file?: string }
export interface MethodParameter { name: string; type: string; defaultValue: string; minimum: string;
                                   maximum: string; description: string }
export interface Method { name: string; description: string; paper: string; parameters: MethodParameter[] }

/** One bounce of stats.json (engine/render/render_statistics_json.cpp). */
export interface BounceStats {
  bounce: number; primary_rays: number; secondary_rays: number; shadow_rays: number; refraction_rays: number;
  continuation_rays: number; rays: number; trace_ms: number; shade_ms: number; ray_box_tests: number;
  ray_triangle_tests: number;
}
export interface StatsReport {
  job: { width: number; height: number; spp: number; bounces: number; method: string; seed: number; threads: number };
  scene: { name: string; triangles: number; effects: Effect[] };
  bounces: BounceStats[];
  totals: { rays: number; ray_box_tests: number; ray_triangle_tests: number; total_ms: number; trace_ms?: number;
            shade_ms?: number; build_ms?: number; rays_per_second?: number };
  reference?: { rmse: number | null; relative_mse: number | null; psnr_db: number | null };
  warnings: string[];
}

export class ApiError extends Error {
  constructor(readonly status: number, readonly code: string, message: string, readonly field: string = "") {
    super(message);
  }
}

const TOKEN_KEY = "dacrt-token";
export function token(): string { return sessionStorage.getItem(TOKEN_KEY) ?? ""; }
export function setToken(value: string): void {
  if (value) sessionStorage.setItem(TOKEN_KEY, value); else sessionStorage.removeItem(TOKEN_KEY);
}
export function authHeaders(): Record<string, string> {
  const t = token();
  return t ? { Authorization: `Bearer ${t}` } : {};
}

/** The ApiError of a refused answer: the server's error body when it has one. */
export async function errorOf(response: Response): Promise<ApiError> {
  let code = "", message = `HTTP ${response.status} ${response.statusText}`, field = "";
  try {
    const body = await response.json();
    if (body && body.error) ({ code = "", message = message, field = "" } = body.error);
  } catch { /* not the error body: keep the status line */ }
  if (response.status === 401 && !message.includes("token")) message += " (the server needs a token)";
  return new ApiError(response.status, code, message, field);
}

export async function request(path: string, init: RequestInit = {}): Promise<Response> {
  let response: Response;
  try {
    response = await fetch(path, { ...init, headers: { ...authHeaders(), ...(init.headers ?? {}) } });
  } catch (e) {
    throw new ApiError(0, "unreachable", `the server cannot be reached (${(e as Error).message})`);
  }
  if (!response.ok) throw await errorOf(response);
  return response;
}

export async function getJson<T>(path: string): Promise<T> { return (await request(path)).json() as Promise<T>; }

export const api = {
  jobs: (pageSize = 200) => getJson<{ jobs: Job[] }>(`/v1/jobs?pageSize=${pageSize}`).then((r) => r.jobs ?? []),
  job: (id: string) => getJson<Job>(`/v1/jobs/${id}`),
  stats: (id: string) => getJson<StatsReport>(`/v1/jobs/${id}/stats.json`),
  scenes: () => getJson<{ scenes: Scene[] }>("/v1/scenes").then((r) => r.scenes ?? []),
  methods: () => getJson<{ methods: Method[] }>("/v1/methods").then((r) => r.methods ?? []),
  submit: async (job: RenderJob): Promise<Job> =>
    (await request("/v1/jobs", { method: "POST", headers: { "Content-Type": "application/json" },
                                 body: JSON.stringify(job) })).json(),
  cancel: async (id: string): Promise<Job> => (await request(`/v1/jobs/${id}:cancel`, { method: "POST" })).json(),
  requeue: async (id: string): Promise<Job> => (await request(`/v1/jobs/${id}:requeue`, { method: "POST" })).json(),
  remove: async (id: string): Promise<void> => { await request(`/v1/jobs/${id}`, { method: "DELETE" }); },
  /** The preview PNG as an object URL (an <img src> could not send the token). */
  preview: async (id: string, exposure = 0, layer = "color"): Promise<Blob> => {
    const query = new URLSearchParams();
    if (exposure) query.set("exposure", String(exposure));
    if (layer !== "color") query.set("layer", layer);
    return (await request(`/v1/jobs/${id}/preview.png${query.size ? `?${query}` : ""}`)).blob();
  },
  upload: async (files: File[], paths: string[]): Promise<Scene> => {
    if (files.length === 1 && /\.(glb|zip)$/i.test(files[0].name)) {
      const type = /\.glb$/i.test(files[0].name) ? "model/gltf-binary" : "application/zip";
      return (await request(`/v1/scenes?name=${encodeURIComponent(files[0].name)}`,
                            { method: "POST", headers: { "Content-Type": type }, body: files[0] })).json();
    }
    const form = new FormData();
    files.forEach((f, i) => form.append(`file${i}`, f, paths[i] ?? f.name));
    return (await request("/v1/scenes", { method: "POST", body: form })).json();
  },
};
