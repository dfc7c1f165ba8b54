#pragma once
// The bounded pool: config.workers threads, each taking the oldest queued job and running it to its end, so at
// most that many renders run at once (each with its own threads_per_job render threads).

#include <atomic>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "server/core/job_queue.h"

namespace dacrt::server {

class WorkerPool {
 public:
  /// `run(id, worker_number)` handles one job; it must not throw (the job runner records every failure in the
  /// job). Worker numbers count from 1, as the job history shows them.
  using RunJob = std::function<void(const std::string& id, int worker_number)>;
  WorkerPool(int workers, JobQueue& queue, RunJob run);
  /// Stops the queue and joins the threads; a running job first finishes or notices the shutdown.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void stop();
  int size() const { return int(threads_.size()); }
  int alive() const { return alive_.load(); }  ///< threads still taking jobs
  int busy() const { return busy_.load(); }    ///< threads running a job now

 private:
  void work(int worker_number);

  JobQueue& queue_;
  RunJob run_;
  std::atomic<int> alive_{0};
  std::atomic<int> busy_{0};
  std::vector<std::thread> threads_;
};

}  // namespace dacrt::server
