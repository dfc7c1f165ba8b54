// kill -9 during a render, then a restart on the same data folder: the interrupted job is queued again and runs
// again, a job that was waiting completes, and a job that had finished before the kill still serves byte-identical
// files. And SIGTERM while a job is being cancelled: it ends cancelled and is not run again. The interrupted jobs
// are long_job(), which never ends by itself, so each is certainly mid-render when the server goes.
#include <thread>

#include <gtest/gtest.h>

#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

struct JobFiles {
  std::string exr, png, stats;
};

JobFiles download(HttpTestClient& http, const std::string& id) {
  JobFiles files;
  const std::string base = "/v1/jobs/" + id;
  for (auto [suffix, target] : {std::pair{"/image.exr", &files.exr}, std::pair{"/preview.png", &files.png},
                                std::pair{"/stats.json", &files.stats}}) {
    const HttpReply reply = http.get(base + suffix);
    EXPECT_EQ(reply.status, 200) << suffix << ": " << reply;
    *target = reply.body;
  }
  return files;
}

bool has_reason(const Json& job, const std::string& part) {
  for (const Json& change : job["history"]) {
    if (change["reason"].get<std::string>().find(part) != std::string::npos) return true;
  }
  return false;
}

TEST(HttpRestart, KillDuringARenderThenRestartRunsTheJobAgainAndKeepsEarlierFiles) {
  TemporaryFolder folder;
  const std::string data = folder.path() + "/data";
  const std::vector<std::string> args{"--workers", "1", "--threads-per-job", "1"};
  std::string finished_id, interrupted_id, waiting_id;
  JobFiles before;
  {
    ServerProcess server(data, args);
    HttpTestClient http(server.http_port());
    const Json finished = submit_job(http, tiny_job());
    ASSERT_TRUE(finished.is_object());
    finished_id = finished["id"];
    ASSERT_EQ(wait_until_final(http, finished_id)["state"], "JOB_STATE_SUCCEEDED");
    before = download(http, finished_id);
    ASSERT_FALSE(before.exr.empty() || before.png.empty() || before.stats.empty());

    const Json interrupted = submit_job(http, long_job());
    const Json waiting = submit_job(http, tiny_job());  // behind it on the only worker
    ASSERT_TRUE(interrupted.is_object() && waiting.is_object());
    interrupted_id = interrupted["id"];
    waiting_id = waiting["id"];
    const Json job = wait_until(http, interrupted_id, [](const Json& j) {
      return j.value("state", "") != "JOB_STATE_QUEUED" && j["progress"].value("fraction", 0.0) > 0;
    });
    ASSERT_EQ(job["state"], "JOB_STATE_RUNNING") << job.dump();
    server.kill_hard();  // mid-render: the job never ends by itself
  }

  ServerProcess restarted(data, args);
  HttpTestClient http(restarted.http_port());
  const Json requeued = http.get("/v1/jobs/" + interrupted_id).json();
  ASSERT_TRUE(requeued.is_object());
  EXPECT_FALSE(is_final_state(requeued["state"])) << requeued.dump();
  EXPECT_TRUE(has_reason(requeued, "requeued after a server restart")) << requeued["history"].dump();
  // It runs again (a second attempt), first in the queue as before.
  const Json again = wait_until(http, interrupted_id, [](const Json& j) {
    return is_final_state(j.value("state", "")) || (j["state"] == "JOB_STATE_RUNNING" && j["attempts"] == 2);
  });
  ASSERT_EQ(again["state"], "JOB_STATE_RUNNING") << again.dump();
  EXPECT_EQ(again["attempts"], 2);
  EXPECT_TRUE(is_error(http.get("/v1/jobs/" + interrupted_id + "/image.exr"), 409, "not_ready"));
  // (It would take too long to finish; the job that waited behind it shows a requeued job running to its files.)
  EXPECT_EQ(http.cancel(interrupted_id).status, 200);
  const Json done = wait_until_final(http, waiting_id);
  ASSERT_EQ(done["state"], "JOB_STATE_SUCCEEDED") << done.dump();
  EXPECT_EQ(done["attempts"], 1);
  EXPECT_TRUE(has_reason(done, "requeued after a server restart")) << done["history"].dump();
  EXPECT_EQ(http.get("/v1/jobs/" + waiting_id + "/image.exr").status, 200);
  EXPECT_EQ(wait_until_final(http, interrupted_id)["state"], "JOB_STATE_CANCELLED");

  const JobFiles after = download(http, finished_id);
  EXPECT_TRUE(after.exr == before.exr) << "image.exr changed";
  EXPECT_TRUE(after.png == before.png) << "preview.png changed";
  EXPECT_TRUE(after.stats == before.stats) << "stats.json changed";
  EXPECT_EQ(http.get("/v1/jobs").json()["jobs"].size(), 3u);
}

TEST(HttpRestart, SigtermWhileAJobIsCancellingLeavesItCancelledAndNotRunAgain) {
  TemporaryFolder folder;
  const std::string data = folder.path() + "/data";
  const std::vector<std::string> args{"--workers", "1", "--threads-per-job", "1"};
  std::string id;
  {
    ServerProcess server(data, args);
    HttpTestClient http(server.http_port());
    const Json job = submit_job(http, long_job());
    ASSERT_TRUE(job.is_object());
    id = job["id"];
    ASSERT_EQ(wait_until_started(http, id)["state"], "JOB_STATE_RUNNING");
    const HttpReply cancelled = http.cancel(id);
    ASSERT_EQ(cancelled.status, 200) << cancelled;
    ASSERT_EQ(cancelled.json()["state"], "JOB_STATE_CANCELLING");
    EXPECT_EQ(server.stop(), 0) << server.output();  // at once, whether or not the worker got to the request
  }
  ServerProcess restarted(data, args);
  HttpTestClient http(restarted.http_port());
  const Json job = http.get("/v1/jobs/" + id).json();
  EXPECT_EQ(job["state"], "JOB_STATE_CANCELLED") << job.dump();
  EXPECT_EQ(job["attempts"], 1);
  EXPECT_FALSE(has_reason(job, "requeued")) << job["history"].dump();
  // The only worker is free for the next job, and the cancelled one stays as it was.
  const Json next = submit_job(http, tiny_job());
  ASSERT_TRUE(next.is_object());
  EXPECT_EQ(wait_until_final(http, next["id"])["state"], "JOB_STATE_SUCCEEDED");
  EXPECT_EQ(http.get("/v1/jobs/" + id).json(), job);
  EXPECT_TRUE(is_error(http.send("POST", "/v1/jobs/" + id + ":cancel"), 409, "conflict"));
}

}  // namespace
}  // namespace dacrt::server::http_testing
