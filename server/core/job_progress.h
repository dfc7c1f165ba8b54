#pragma once
// Publishes a run's progress into the job (memory only: progress is many small changes, and a restarted job
// starts its progress again). The fraction never goes back within a run: render()'s own only grows, and the
// load and write phases are mapped before and after it. A frame job's fraction is over its whole sequence, and its
// progress also says how many frames are done and which one renders now.

#include <optional>
#include <string>

#include "server/core/job_store.h"

namespace dacrt::server {

class ProgressPublisher {
 public:
  ProgressPublisher(JobStore& jobs, const std::string& id) : jobs_(jobs), id_(id) {}

  /// A frame job's count: `done` of `total` frames finished; `current` the frame rendering now (nullopt: none).
  void set_frames(int done, int total, std::optional<int> current) {
    frames_done_ = done;
    frames_total_ = total;
    frame_ = current;
  }

  /// eta_seconds < 0: none known.
  void publish(double fraction, const std::string& phase, int bounce, double eta_seconds = -1.0);

 private:
  JobStore& jobs_;
  const std::string& id_;
  double fraction_ = 0.0;
  int frames_done_ = 0, frames_total_ = 0;
  std::optional<int> frame_;
};

}  // namespace dacrt::server
