// The viewer's shell: the header (navigation, the token field, the server's status), the hash router
// (#/jobs, #/job/ID, #/compare/ID,ID, #/accuracy) and the data every view shares (scenes, methods, the job feed).
import "./style.css";
import { ApiError, api, setToken, token, type Method, type Scene } from "./api";
import { clear, h } from "./dom";
import { JobFeed } from "./live";
import { accuracyView } from "./views/accuracy";
import { compareView } from "./views/compare";
import { jobView } from "./views/job";
import { jobsView } from "./views/jobs";

const feed = new JobFeed();
let scenes: Scene[] = [];
let methods: Method[] = [];
let leave: () => void = () => undefined;

const banner = h("p", { id: "banner", class: "banner", role: "alert", hidden: true });
const main = h("main", { id: "main", tabindex: -1 });

function showError(error: unknown): void {
  const e = error instanceof ApiError ? error : new ApiError(0, "unknown", String(error));
  banner.hidden = false;
  banner.textContent = e.status === 401 ? `The server refuses: ${e.message}. Enter its token above.`
    : e.status === 0 ? `The server cannot be reached: ${e.message}. Is dacrt-server running?`
    : `The server refused: ${e.message}`;
}

async function loadShared(): Promise<boolean> {
  try {
    [scenes, methods] = await Promise.all([api.scenes(), api.methods()]);
    banner.hidden = true;
    return true;
  } catch (e) {
    showError(e);
    return false;
  }
}

async function route(): Promise<void> {
  leave();
  leave = () => undefined;
  const [, view = "jobs", arg = ""] = location.hash.split("/");
  for (const link of document.querySelectorAll<HTMLAnchorElement>("nav a")) {
    link.toggleAttribute("aria-current", link.getAttribute("href") === `#/${view}`);
  }
  if (!(await loadShared())) { clear(main); return; }
  const ctx = { feed, scenes, methods, reloadScenes: async () => { scenes = await api.scenes(); ctx.scenes = scenes; } };
  if (view === "job" && arg) leave = jobView(main, arg, feed);
  else if (view === "compare") leave = compareView(main, arg.split(",").filter(Boolean));
  else if (view === "accuracy") leave = accuracyView(main, feed, methods);
  else leave = jobsView(main, ctx);
  document.title = `dacrt viewer · ${view}`;
}

function header(): HTMLElement {
  const input = h("input", { type: "password", id: "token", autocomplete: "current-password", value: token(),
                             placeholder: "none", "aria-describedby": "token-help" });
  const form = h("form", { class: "login", onsubmit: (e: Event) => {
    e.preventDefault();
    setToken(input.value.trim());
    feed.stop();
    feed.jobs.clear();
    feed.start();
    void route();
  } },
    h("label", { for: "token" }, "Token"), input,
    h("button", { type: "submit", id: "token-save" }, "Use token"),
    h("small", { id: "token-help", class: "visually-hidden" }, "The server's --token, kept in this tab's session storage and sent as the bearer token"));
  return h("header", {},
    h("a", { class: "skip", href: "#main", onclick: (e: Event) => { e.preventDefault(); main.focus(); } }, "Skip to content"),
    h("h1", {}, "dacrt"),
    h("nav", { "aria-label": "views" },
      h("a", { href: "#/jobs" }, "Jobs"), h("a", { href: "#/accuracy" }, "Accuracy vs time")),
    form);
}

document.body.append(header(), banner, main);
window.addEventListener("hashchange", () => void route());
feed.subscribe(() => { if (feed.error) showError(feed.error); });
feed.start();
void route();
