#pragma once
// One job from start to end, on a worker thread: the state change to running, the scene load, render() with
// its progress published and its cancel flag wired, the output files, and the final state with its timings
// and statistics, each state change durable before the next step.
//
// A job stopped by a shutdown (not by its client) is left as it is: running on disk, so the next start runs it
// again. A job its client cancelled (CANCELLING) always ends CANCELLED, its outputs removed, however far the
// render had got.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "image/image_io.h"
#include "server/core/job_store.h"
#include "server/core/metrics.h"
#include "server/core/scene_store.h"

namespace dacrt::server {

class JobRunner {
 public:
  /// threads_per_job: render threads of a job that asks for 0 (>= 1); max_paths_per_wave: 0 for the renderer's.
  JobRunner(SceneStore& scenes, JobStore& jobs, Metrics& metrics, int threads_per_job, uint64_t max_paths_per_wave);

  /// Runs the queued job `id`; every failure ends up in the job (FAILED with the message), nothing throws.
  void run(const std::string& id, int worker_number);

 private:
  struct Started {
    v1::RenderJob spec;
    std::shared_ptr<JobControl> control;
    uint32_t attempt = 0;
    std::set<int> finished_frames;  ///< a frame job's frames finished by earlier runs
  };
  /// Queued to running (durably); nullopt when it is not to run (cancelled while it waited, or the record could
  /// not be written).
  std::optional<Started> start(const std::string& id, int worker_number, std::chrono::steady_clock::time_point now);
  /// The EXR of a reference job (RenderJob.reference_job_id), or std::runtime_error naming referenceJobId.
  ImageRGBA read_reference_image(const std::string& reference_id) const;

  SceneStore& scenes_;
  JobStore& jobs_;
  Metrics& metrics_;
  int threads_per_job_;
  uint64_t max_paths_per_wave_;
};

}  // namespace dacrt::server
