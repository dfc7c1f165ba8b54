// The queue hands out the highest priority first and is first in, first out within one priority; a removed id is
// never handed out; stop() wakes every waiting worker.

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

TEST(JobQueue, HigherPriorityFirstThenFirstInFirstOut) {
  JobQueue queue;
  queue.push("low-1", -5);
  queue.push("normal-1", 0);
  queue.push("high-1", 10);
  queue.push("normal-2", 0);
  queue.push("high-2", 10);
  queue.push("low-2", -5);
  queue.push("normal-1", 0);  // already queued: not a second run
  EXPECT_EQ(queue.size(), 6u);
  EXPECT_TRUE(queue.remove("high-1"));
  for (const char* expected : {"high-2", "normal-1", "normal-2", "low-1", "low-2"}) EXPECT_EQ(queue.pop(), expected);
  EXPECT_EQ(queue.size(), 0u);
  queue.push("high-1", 10);  // pushed again after its removal: at the back of its priority, which is empty
  queue.push("normal-3", 0);
  EXPECT_EQ(queue.pop(), "high-1");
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
