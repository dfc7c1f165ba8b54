#include "server/core/job_queue.h"

namespace dacrt::server {

void JobQueue::push(std::string id, int priority) {
  {
    std::lock_guard lock(mutex_);
    if (place_of_.contains(id)) return;  // queued already: one run per job
    Place place{-priority, next_arrival_++, id};
    places_.insert(place);
    place_of_.emplace(std::move(id), std::move(place));
  }
  available_.notify_one();
}

std::optional<std::string> JobQueue::pop() {
  std::unique_lock lock(mutex_);
  available_.wait(lock, [&] { return stopped_ || !places_.empty(); });
  if (stopped_) return std::nullopt;
  std::string id = std::get<2>(*places_.begin());
  places_.erase(places_.begin());
  place_of_.erase(id);
  return id;
}

bool JobQueue::remove(const std::string& id) {
  std::lock_guard lock(mutex_);
  const auto found = place_of_.find(id);
  if (found == place_of_.end()) return false;
  places_.erase(found->second);
  place_of_.erase(found);
  return true;
}

size_t JobQueue::size() const {
  std::lock_guard lock(mutex_);
  return places_.size();
}

void JobQueue::stop() {
  {
    std::lock_guard lock(mutex_);
    stopped_ = true;
  }
  available_.notify_all();
}

}  // namespace dacrt::server
