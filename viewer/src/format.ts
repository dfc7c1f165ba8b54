// Numbers with their units, as the viewer prints them everywhere (pure; test/format.test.ts).

/** Milliseconds: "850 ms", "1.23 s", "2 min 5 s". */
export function formatMs(ms: number | undefined): string {
  if (ms === undefined || !Number.isFinite(ms)) return "–";
  if (ms < 1) return `${ms.toFixed(2)} ms`;
  if (ms < 1000) return `${Number(ms.toPrecision(3))} ms`;
  const s = ms / 1000;
  if (s < 120) return `${s.toPrecision(3)} s`;
  return `${Math.floor(s / 60)} min ${Math.round(s % 60)} s`;
}

/** A count with an SI prefix: "950", "12.3 k", "4.57 M", "1.2 G". */
export function formatCount(n: number | string | undefined, unit = ""): string {
  const v = typeof n === "string" ? Number(n) : n;
  if (v === undefined || !Number.isFinite(v)) return "–";
  const suffix = unit ? ` ${unit}` : "";
  const a = Math.abs(v);
  for (const [limit, prefix] of [[1e12, "T"], [1e9, "G"], [1e6, "M"], [1e3, "k"]] as const) {
    if (a >= limit) return `${(v / limit).toPrecision(3)} ${prefix}${unit}`;
  }
  return `${Number.isInteger(v) ? v : v.toPrecision(3)}${suffix}`;
}

export function formatRatio(r: number): string {
  return Number.isFinite(r) ? `${r.toFixed(r >= 10 ? 1 : 2)}×` : "–";
}

export function formatPercent(fraction: number | undefined): string {
  return `${Math.round(100 * Math.min(1, Math.max(0, fraction ?? 0)))} %`;
}

/** PSNR in dB; the server writes "Infinity" (identical images) as a string in JSON. */
export function formatPsnr(db: number | string | undefined | null): string {
  if (db === undefined || db === null) return "–";
  const v = typeof db === "string" ? Number(db) : db;
  return v === Infinity ? "∞ dB (identical)" : Number.isFinite(v) ? `${v.toFixed(2)} dB` : "–";
}

/** JOB_STATE_RUNNING -> "running". */
export function stateName(state: string): string {
  return state.replace(/^JOB_STATE_/, "").toLowerCase();
}
