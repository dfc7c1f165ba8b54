#pragma once
// Which finished jobs the retention options (--keep-finished-jobs N, --keep-days D) remove: the oldest finished
// first, by the time they finished; queued, running and cancelling jobs are never candidates. A pure choice over
// a list, so that tests give it any clock; the Backend applies it at start and after each job finishes.

#include <chrono>
#include <string>
#include <vector>

#include "dacrt/v1/render.pb.h"

namespace dacrt::server {

struct RetentionPolicy {
  int keep_finished_jobs = 0;  ///< keep at most this many finished jobs, the newest; 0: no limit
  int keep_days = 0;           ///< remove finished jobs that finished more than this many days ago; 0: no limit
  bool keeps_all() const { return keep_finished_jobs == 0 && keep_days == 0; }
};

/// When a finished job finished: the time of its last state change (RFC 3339, which sorts as text).
std::string finished_at(const v1::Job& job);

/// A finished job as retention sees it.
struct FinishedJob {
  std::string id;
  std::string finished_at;
};

/// The ids of the jobs to remove from `finished` (every one in a final state), oldest finished first.
std::vector<std::string> jobs_past_retention(std::vector<FinishedJob> finished, const RetentionPolicy& policy,
                                             std::chrono::system_clock::time_point now);

}  // namespace dacrt::server
