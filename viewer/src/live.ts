// The jobs as the server last told them: a list fetched every few seconds, and each unfinished job's
// server-sent events (GET /v1/jobs/{id}/events, read with fetch so that the bearer token goes along) applied as
// they come. Views subscribe and redraw.
import { fetchEventSource } from "@microsoft/fetch-event-source";
import { ApiError, FINAL_STATES, api, authHeaders, errorOf, type Job } from "./api";

class StreamDone extends Error {}

/** Browsers keep 6 connections per server: at most this many event streams, the rest of the jobs polled. */
const MAX_STREAMS = 4;

export class JobFeed {
  readonly jobs = new Map<string, Job>();
  /** Events received per job: how the tests (and the curious) see that progress arrived live. */
  readonly events = new Map<string, number>();
  error: ApiError | null = null;
  private readonly streams = new Map<string, AbortController>();
  private readonly listeners = new Set<() => void>();
  private timer: number | undefined;

  subscribe(listener: () => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  private notify(): void { for (const l of this.listeners) l(); }

  start(): void {
    if (this.timer === undefined) this.timer = window.setInterval(() => void this.refresh(), 4000);
    void this.refresh();
  }

  stop(): void {
    window.clearInterval(this.timer);
    this.timer = undefined;
    for (const c of this.streams.values()) c.abort();
    this.streams.clear();
  }

  async refresh(): Promise<void> {
    try {
      const jobs = await api.jobs();
      const seen = new Set(jobs.map((j) => j.id));
      for (const id of this.jobs.keys()) if (!seen.has(id)) this.jobs.delete(id);
      // A streamed job's events are newer than any list; a list's final state always wins.
      for (const job of jobs) if (!this.streams.has(job.id) || FINAL_STATES.has(job.state)) this.jobs.set(job.id, job);
      this.error = null;
      this.watchUnfinished();
    } catch (e) {
      this.error = e instanceof ApiError ? e : new ApiError(0, "unknown", String(e));
    }
    this.notify();
  }

  /** A job the page just submitted or looked at. */
  put(job: Job): void {
    this.jobs.set(job.id, job);
    this.watchUnfinished();
    this.notify();
  }

  /** A job the page just deleted. */
  drop(id: string): void {
    this.jobs.delete(id);
    this.notify();
  }

  private watchUnfinished(): void {
    const unfinished = [...this.jobs.values()].filter((j) => !FINAL_STATES.has(j.state) && !this.streams.has(j.id))
      .sort((a, b) => (a.createdAt ?? "").localeCompare(b.createdAt ?? ""));
    for (const job of unfinished) {
      if (this.streams.size >= MAX_STREAMS) break;
      this.watch(job.id);
    }
  }

  private watch(id: string): void {
    const controller = new AbortController();
    this.streams.set(id, controller);
    const done = () => {
      controller.abort();
      this.streams.delete(id);
      this.watchUnfinished();
    };
    fetchEventSource(`/v1/jobs/${id}/events`, {
      headers: authHeaders(),
      signal: controller.signal,
      openWhenHidden: true,
      onopen: async (response) => {
        if (!response.ok) throw await errorOf(response);
      },
      onmessage: (event) => {
        if (event.event !== "job") return;
        const job = JSON.parse(event.data) as Job;
        this.events.set(id, (this.events.get(id) ?? 0) + 1);
        this.jobs.set(id, job);
        this.notify();
        if (FINAL_STATES.has(job.state)) done();
      },
      onclose: () => {
        // The server ends the stream after a final state; otherwise (a restart) the library reconnects.
        if (FINAL_STATES.has(this.jobs.get(id)?.state ?? "")) throw new StreamDone();
      },
      onerror: (error) => {
        if (error instanceof StreamDone || error instanceof ApiError) throw error;
        return 2000;  // the server's own retry: interval
      },
    }).catch((error) => {
      if (error instanceof ApiError) this.error = error;
      this.streams.delete(id);
      this.notify();
    });
  }
}
