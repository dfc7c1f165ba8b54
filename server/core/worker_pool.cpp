#include "server/core/worker_pool.h"

namespace dacrt::server {

WorkerPool::WorkerPool(int workers, JobQueue& queue, RunJob run) : queue_(queue), run_(std::move(run)) {
  alive_ = workers;
  threads_.reserve(size_t(workers));
  for (int i = 0; i < workers; ++i) threads_.emplace_back([this, i] { work(i + 1); });
}

WorkerPool::~WorkerPool() { stop(); }

void WorkerPool::stop() {
  queue_.stop();
  for (std::thread& thread : threads_) {
    if (thread.joinable()) thread.join();
  }
}

void WorkerPool::work(int worker_number) {
  while (std::optional<std::string> id = queue_.pop()) {
    ++busy_;
    try {
      run_(*id, worker_number);
    } catch (...) {
      // run_ records failures in the job itself; anything escaping it is a bug, and the worker keeps serving.
    }
    --busy_;
  }
  --alive_;
}

}  // namespace dacrt::server
