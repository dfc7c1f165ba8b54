#pragma once
// The service's counters and their Prometheus text exposition (format 0.0.4, as GET /metrics serves it):
// counters since this process started (Prometheus handles resets), gauges read from the stores at scrape time.

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>

namespace dacrt::server {

/// What a scrape reads from the rest of the service at that moment.
struct MetricGauges {
  std::map<std::string, size_t> jobs_by_state;  ///< every state name (job_state_name), zeros included
  size_t scenes = 0;                            ///< built-in included
  size_t queue_length = 0;
  size_t queue_capacity = 0;
  int workers = 0;
  int workers_busy = 0;
  bool healthy = false;
};

class Metrics {
 public:
  void count_submitted();
  void count_idempotent_replay();
  void count_scene_upload(bool created);
  void count_request(const std::string& transport, int code);
  /// A job ended in `state` ("succeeded", "failed", "cancelled") after `run_seconds` in a worker.
  void count_finished(const std::string& state, double run_seconds);
  /// A succeeded render: its rays and the render() call's seconds, by method.
  void add_render(const std::string& method, uint64_t rays, double render_seconds);
  /// A frame of a frame job rendered and written (each frame once: a resumed job does not render its finished
  /// frames again).
  void count_frame();
  /// Mean run time of recent jobs (an exponential moving average), for Retry-After; 0 before the first job.
  double recent_job_seconds() const;

  std::string text(const MetricGauges& gauges) const;

 private:
  mutable std::mutex mutex_;
  uint64_t submitted_ = 0;
  uint64_t frames_rendered_ = 0;
  uint64_t idempotent_replays_ = 0;
  uint64_t scenes_uploaded_ = 0;
  uint64_t scene_uploads_deduplicated_ = 0;
  std::map<std::string, uint64_t> finished_;                     ///< by state
  std::map<std::string, uint64_t> rays_;                         ///< by method
  std::map<std::string, double> render_seconds_;                 ///< by method
  std::map<std::string, uint64_t> renders_;                      ///< by method
  std::map<std::pair<std::string, int>, uint64_t> requests_;     ///< by (transport, code)
  double recent_job_seconds_ = 0;
};

}  // namespace dacrt::server
