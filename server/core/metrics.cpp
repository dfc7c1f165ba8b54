#include "server/core/metrics.h"

#include <cstdio>

#include "server/core/job_defaults.h"

namespace dacrt::server {
namespace {

/// Label values are ours (state and method names, transports), but escaped as the format requires anyway.
std::string label_value(const std::string& value) {
  std::string out;
  for (const char c : value) {
    if (c == '\\' || c == '"') out.push_back('\\');
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out.push_back(c);
  }
  return out;
}

std::string number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

class Exposition {
 public:
  void family(const char* name, const char* type, const char* help) {
    text_ += std::string("# HELP ") + name + " " + help + "\n# TYPE " + name + " " + type + "\n";
  }
  void sample(const std::string& name, const std::string& labels, double value) {
    text_ += name + (labels.empty() ? "" : "{" + labels + "}") + " " + number(value) + "\n";
  }
  std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

std::string label(const char* key, const std::string& value) {
  return std::string(key) + "=\"" + label_value(value) + "\"";
}

}  // namespace

void Metrics::count_frame() {
  std::lock_guard lock(mutex_);
  ++frames_rendered_;
}

void Metrics::count_submitted() {
  std::lock_guard lock(mutex_);
  ++submitted_;
}

void Metrics::count_idempotent_replay() {
  std::lock_guard lock(mutex_);
  ++idempotent_replays_;
}

void Metrics::count_scene_upload(bool created) {
  std::lock_guard lock(mutex_);
  ++(created ? scenes_uploaded_ : scene_uploads_deduplicated_);
}

void Metrics::count_request(const std::string& transport, int code) {
  std::lock_guard lock(mutex_);
  ++requests_[{transport, code}];
}

void Metrics::count_finished(const std::string& state, double run_seconds) {
  std::lock_guard lock(mutex_);
  ++finished_[state];
  // Weight 0.2: the last handful of jobs dominate, as the queue's next jobs are likely similar.
  recent_job_seconds_ = recent_job_seconds_ == 0 ? run_seconds : 0.8 * recent_job_seconds_ + 0.2 * run_seconds;
}

void Metrics::add_render(const std::string& method, uint64_t rays, double render_seconds) {
  std::lock_guard lock(mutex_);
  rays_[method] += rays;
  render_seconds_[method] += render_seconds;
  ++renders_[method];
}

double Metrics::recent_job_seconds() const {
  std::lock_guard lock(mutex_);
  return recent_job_seconds_;
}

std::string Metrics::text(const MetricGauges& g) const {
  Exposition out;
  out.family("dacrt_healthy", "gauge", "1 when the data folder is writable and every worker is alive.");
  out.sample("dacrt_healthy", "", g.healthy ? 1 : 0);
  out.family("dacrt_jobs", "gauge", "Jobs known to the server, by state.");
  for (const auto& [state, count] : g.jobs_by_state) out.sample("dacrt_jobs", label("state", state), double(count));
  out.family("dacrt_queue_length", "gauge", "Jobs waiting for a worker.");
  out.sample("dacrt_queue_length", "", double(g.queue_length));
  out.family("dacrt_queue_capacity", "gauge", "Jobs that may wait before submissions are refused (429).");
  out.sample("dacrt_queue_capacity", "", double(g.queue_capacity));
  out.family("dacrt_workers", "gauge", "Jobs rendered at once at most.");
  out.sample("dacrt_workers", "", g.workers);
  out.family("dacrt_workers_busy", "gauge", "Workers rendering a job now.");
  out.sample("dacrt_workers_busy", "", g.workers_busy);
  out.family("dacrt_scenes", "gauge", "Scenes stored, the built-in one included.");
  out.sample("dacrt_scenes", "", double(g.scenes));

  std::lock_guard lock(mutex_);
  out.family("dacrt_frames_rendered_total", "counter", "Frames of frame jobs rendered and written by this process.");
  out.sample("dacrt_frames_rendered_total", "", double(frames_rendered_));
  out.family("dacrt_jobs_submitted_total", "counter", "Jobs accepted (idempotent replays not counted).");
  out.sample("dacrt_jobs_submitted_total", "", double(submitted_));
  out.family("dacrt_jobs_idempotent_replays_total", "counter",
             "Submissions answered with an existing job through their client token.");
  out.sample("dacrt_jobs_idempotent_replays_total", "", double(idempotent_replays_));
  out.family("dacrt_jobs_finished_total", "counter", "Jobs that reached a final state, by state.");
  for (const char* state : {"succeeded", "failed", "cancelled"}) {
    const auto found = finished_.find(state);
    out.sample("dacrt_jobs_finished_total", label("state", state), found == finished_.end() ? 0 : double(found->second));
  }
  out.family("dacrt_scene_uploads_total", "counter", "Scene uploads, by whether they stored a new scene.");
  out.sample("dacrt_scene_uploads_total", label("created", "true"), double(scenes_uploaded_));
  out.sample("dacrt_scene_uploads_total", label("created", "false"), double(scene_uploads_deduplicated_));
  // Every method has its series from the start (at 0), so rate() works from the first scrape.
  const auto by_method = [&](const char* name, const char* help, const auto& values) {
    out.family(name, "counter", help);
    for (const char* method : kJobMethods) {
      const auto found = values.find(method);
      out.sample(name, label("method", method), found == values.end() ? 0.0 : double(found->second));
    }
  };
  by_method("dacrt_renders_total", "Succeeded renders, by method.", renders_);
  by_method("dacrt_rays_traced_total", "Rays traced by succeeded renders, by method.", rays_);
  by_method("dacrt_render_seconds_total", "Seconds spent in render() by succeeded renders, by method.",
            render_seconds_);
  out.family("dacrt_requests_total", "counter", "Requests answered, by transport and status code.");
  for (const auto& [key, count] : requests_) {
    out.sample("dacrt_requests_total", label("transport", key.first) + "," + label("code", std::to_string(key.second)),
               double(count));
  }
  return out.take();
}

}  // namespace dacrt::server
