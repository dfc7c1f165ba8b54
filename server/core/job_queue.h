#pragma once
// The jobs waiting for a worker, first in first out. The queue holds ids only; the records are the JobStore's.
// Its bound (max_queued_jobs) is checked by the caller that adds jobs, so a restart can requeue every job it
// finds even when they are more.

#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

namespace dacrt::server {

class JobQueue {
 public:
  void push(std::string id);
  /// The oldest id; blocks while the queue is empty; nullopt once stop() was called.
  std::optional<std::string> pop();
  /// Takes `id` out of the queue; false when it is not (no longer) waiting.
  bool remove(const std::string& id);
  size_t size() const;
  /// Wakes every pop() for good; ids still queued stay queued on disk for the next start.
  void stop();

 private:
  mutable std::mutex mutex_;
  std::condition_variable available_;
  std::deque<std::string> ids_;
  bool stopped_ = false;
};

}  // namespace dacrt::server
