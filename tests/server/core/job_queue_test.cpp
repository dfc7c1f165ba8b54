// The queue is first in, first out; a removed id is never handed out; stop() wakes every waiting worker.

#include <gtest/gtest.h>

#include <thread>

#include "server/core/job_queue.h"

namespace dacrt::server {
namespace {

TEST(JobQueue, FirstInFirstOutAndRemove) {
  JobQueue queue;
  for (const char* id : {"a", "b", "c", "d"}) queue.push(id);
  EXPECT_EQ(queue.size(), 4u);
  EXPECT_TRUE(queue.remove("b"));
  EXPECT_FALSE(queue.remove("b"));
  EXPECT_FALSE(queue.remove("zzz"));
  EXPECT_EQ(queue.pop(), "a");
  EXPECT_EQ(queue.pop(), "c");
  EXPECT_EQ(queue.pop(), "d");
  EXPECT_EQ(queue.size(), 0u);
}

TEST(JobQueue, StopWakesWaitingWorkers) {
  JobQueue queue;
  std::vector<std::thread> workers;
  std::atomic<int> woken{0};
  for (int i = 0; i < 3; ++i) {
    workers.emplace_back([&] {
      if (!queue.pop()) ++woken;
    });
  }
  queue.stop();
  for (std::thread& t : workers) t.join();
  EXPECT_EQ(woken, 3);
  queue.push("late");
  EXPECT_FALSE(queue.pop().has_value());  // stopped for good
}

}  // namespace
}  // namespace dacrt::server
