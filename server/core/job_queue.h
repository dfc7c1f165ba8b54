#pragma once
// The jobs waiting for a worker: the highest priority first, and first in first out within one priority, as
// render-farm queues (Deadline, Flamenco, OpenCue) order them. The queue holds ids only; the records are the
// JobStore's. Its bound (max_queued_jobs) is checked by the caller that adds jobs, so a restart can requeue every
// job it finds even when they are more.

#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <tuple>

namespace dacrt::server {

class JobQueue {
 public:
  /// Adds `id` behind every queued job of the same or a higher priority (and ahead of lower ones).
  void push(std::string id, int priority = 0);
  /// The first id of the highest priority; blocks while the queue is empty; nullopt once stop() was called.
  std::optional<std::string> pop();
  /// Takes `id` out of the queue; false when it is not (no longer) waiting.
  bool remove(const std::string& id);
  size_t size() const;
  /// Wakes every pop() for good; ids still queued stay queued on disk for the next start.
  void stop();

 private:
  /// The order: priority descending (negated, so the set's first is the next), then the push order.
  using Place = std::tuple<int, uint64_t, std::string>;

  mutable std::mutex mutex_;
  std::condition_variable available_;
  std::set<Place> places_;
  std::map<std::string, Place> place_of_;  ///< id -> its place, for remove()
  uint64_t next_arrival_ = 0;
  bool stopped_ = false;
};

}  // namespace dacrt::server
