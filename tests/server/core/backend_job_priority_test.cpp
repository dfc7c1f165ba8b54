// Priorities through the queue: while the only worker is held (StalledScene), jobs of several priorities queue
// up; once it is free they run highest priority first and first come first within one priority, and a restart
// queues them again in the same order. The order is read from the jobs' own RUNNING times (one worker runs one
// job after the other), never from a clock of the test.

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/server/core/backend_fixture.h"
#include "tests/server/support/stalled_scene.h"

namespace dacrt::server::testing {
namespace {

/// When the job's (last) run started.
std::string started_at(const v1::Job& job) {
  std::string at;
  for (const v1::StateChange& change : job.history()) {
    if (change.state() == v1::JOB_STATE_RUNNING) at = change.at();
  }
  return at;
}

/// The ids in the order their runs started.
std::vector<std::string> run_order(const Backend& backend, const std::vector<std::string>& ids) {
  std::vector<v1::Job> jobs;
  for (const std::string& id : ids) {
    jobs.push_back(wait_until_final(backend, id));
    EXPECT_EQ(jobs.back().state(), v1::JOB_STATE_SUCCEEDED) << jobs.back().error();
  }
  std::sort(jobs.begin(), jobs.end(), [](const v1::Job& a, const v1::Job& b) { return started_at(a) < started_at(b); });
  std::vector<std::string> order;
  for (const v1::Job& job : jobs) order.push_back(job.id());
  return order;
}

std::string submit_with_priority(Backend& backend, int priority) {
  v1::RenderJob spec = tiny_job();
  spec.set_priority(priority);
  const v1::Job job = backend.submit_job(spec).job;
  EXPECT_EQ(job.spec().priority(), priority);
  return job.id();
}

TEST(BackendJobPriority, HigherPriorityRunsFirstAndFifoWithinOne) {
  TemporaryFolder data;
  ServiceConfig config = uncached_test_config(data.path());
  Backend backend(config);
  StalledScene scene(backend, data.path());
  const std::string blocker = backend.submit_job(tiny_job(scene.id())).job.id();
  ASSERT_EQ(wait_until_dequeued(backend, blocker).state(), v1::JOB_STATE_RUNNING);
  const std::string normal_1 = submit_with_priority(backend, 0);
  const std::string high_1 = submit_with_priority(backend, 50);
  const std::string low = submit_with_priority(backend, -100);
  const std::string normal_2 = submit_with_priority(backend, 0);
  const std::string high_2 = submit_with_priority(backend, 50);
  const std::string top = submit_with_priority(backend, 100);
  scene.release();
  EXPECT_EQ(run_order(backend, {normal_1, high_1, low, normal_2, high_2, top}),
            (std::vector{top, high_1, high_2, normal_1, normal_2, low}));
}

TEST(BackendJobPriority, RestartKeepsTheQueueOrder) {
  TemporaryFolder data;
  std::string running, normal_1, high, normal_2, requeued;
  {
    Backend backend(test_config(data.path()));
    running = backend.submit_job(long_job()).job.id();  // holds the worker until the Backend goes
    requeued = submit_with_priority(backend, 0);
    backend.cancel_job(requeued);
    normal_1 = submit_with_priority(backend, 0);
    high = submit_with_priority(backend, 7);
    normal_2 = submit_with_priority(backend, 0);
    backend.requeue_job(requeued);  // queued last: behind normal_2 within priority 0
  }  // the long job stops and stays running on disk; the others stay queued
  Backend backend(test_config(data.path()));
  backend.cancel_job(running);  // queued again first within priority 0 (or already started): out of the way
  EXPECT_EQ(run_order(backend, {normal_1, high, normal_2, requeued}),
            (std::vector{high, normal_1, normal_2, requeued}));
}

}  // namespace
}  // namespace dacrt::server::testing
