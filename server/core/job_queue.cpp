#include "server/core/job_queue.h"

#include <algorithm>

namespace dacrt::server {

void JobQueue::push(std::string id) {
  {
    std::lock_guard lock(mutex_);
    ids_.push_back(std::move(id));
  }
  available_.notify_one();
}

std::optional<std::string> JobQueue::pop() {
  std::unique_lock lock(mutex_);
  available_.wait(lock, [&] { return stopped_ || !ids_.empty(); });
  if (stopped_) return std::nullopt;
  std::string id = std::move(ids_.front());
  ids_.pop_front();
  return id;
}

bool JobQueue::remove(const std::string& id) {
  std::lock_guard lock(mutex_);
  const auto found = std::find(ids_.begin(), ids_.end(), id);
  if (found == ids_.end()) return false;
  ids_.erase(found);
  return true;
}

size_t JobQueue::size() const {
  std::lock_guard lock(mutex_);
  return ids_.size();
}

void JobQueue::stop() {
  {
    std::lock_guard lock(mutex_);
    stopped_ = true;
  }
  available_.notify_all();
}

}  // namespace dacrt::server
