#include "server/core/job_retention.h"

#include <algorithm>

#include "server/core/rfc3339_time.h"

namespace dacrt::server {

std::string finished_at(const v1::Job& job) {
  // A record without history (never written by this server) sorts as the oldest.
  return job.history().empty() ? std::string() : job.history(job.history_size() - 1).at();
}

std::vector<std::string> jobs_past_retention(std::vector<FinishedJob> finished, const RetentionPolicy& policy,
                                             std::chrono::system_clock::time_point now) {
  // Oldest finished first; the id orders jobs that finished in the same microsecond, so every call agrees.
  std::sort(finished.begin(), finished.end(), [](const FinishedJob& a, const FinishedJob& b) {
    return a.finished_at != b.finished_at ? a.finished_at < b.finished_at : a.id < b.id;
  });
  size_t over_count = 0;
  if (policy.keep_finished_jobs > 0 && finished.size() > size_t(policy.keep_finished_jobs)) {
    over_count = finished.size() - size_t(policy.keep_finished_jobs);
  }
  const std::string cutoff =
      policy.keep_days > 0 ? format_rfc3339(now - std::chrono::hours(24) * policy.keep_days) : std::string();
  std::vector<std::string> remove;
  for (size_t i = 0; i < finished.size(); ++i) {
    const bool too_many = i < over_count;
    const bool too_old = !cutoff.empty() && finished[i].finished_at < cutoff;
    if (too_many || too_old) remove.push_back(finished[i].id);
  }
  return remove;
}

}  // namespace dacrt::server
