// --max-queued-jobs: a submission beyond the queue's bound is 429 with Retry-After and the error body, and is
// accepted again once the queue has room.
#include <gtest/gtest.h>

#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

TEST(HttpQueueLimit, FullQueueIs429WithRetryAfter) {
  TemporaryFolder folder;
  ServerProcess server(folder.path() + "/data", {"--workers", "1", "--max-queued-jobs", "1"});
  HttpTestClient http(server.http_port());
  const Json running = submit_job(http, long_job());  // never ends by itself
  ASSERT_TRUE(running.is_object());
  // Wait until the worker has it, so that the queue itself is empty again.
  ASSERT_EQ(wait_until_started(http, running["id"])["state"], "JOB_STATE_RUNNING");
  const Json queued = submit_job(http, tiny_job());
  ASSERT_TRUE(queued.is_object());

  const HttpReply refused = http.post_json("/v1/jobs", tiny_job());
  EXPECT_TRUE(is_error(refused, 429, "resource_exhausted", ""));
  EXPECT_GE(std::stoi(refused.header("Retry-After").empty() ? "0" : refused.header("Retry-After")), 1) << refused;
  EXPECT_EQ(http.get("/v1/jobs").json()["jobs"].size(), 2u);  // the refused one was not recorded

  const HttpReply cancelled = http.cancel(running["id"].get<std::string>());
  EXPECT_EQ(cancelled.status, 200) << cancelled;
  EXPECT_EQ(cancelled.json()["state"], "JOB_STATE_CANCELLING");
  EXPECT_EQ(wait_until_final(http, queued["id"])["state"], "JOB_STATE_SUCCEEDED");
  EXPECT_EQ(http.post_json("/v1/jobs", tiny_job()).status, 202);  // room again
}

}  // namespace
}  // namespace dacrt::server::http_testing
