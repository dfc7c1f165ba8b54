// kill -9 during a render, then a restart on the same data folder: the interrupted job runs again and succeeds,
// and a job that had finished before the kill still serves byte-identical files.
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

TEST(HttpRestart, KillDuringARenderThenRestartFinishesTheJobAndKeepsEarlierFiles) {
  TemporaryFolder folder;
  const std::string data = folder.path() + "/data";
  const std::vector<std::string> args{"--workers", "1", "--threads-per-job", "1"};
  std::string finished_id, interrupted_id;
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

    // Seconds of rendering on one thread: the kill lands in the middle of it.
    const Json interrupted = submit_job(http, {{"sceneId", "cornell"}, {"width", 256}, {"height", 256}, {"spp", 32}});
    ASSERT_TRUE(interrupted.is_object());
    interrupted_id = interrupted["id"];
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    Json job;
    do {
      job = http.get("/v1/jobs/" + interrupted_id).json();
      if (job["state"] == "JOB_STATE_RUNNING" && job["progress"]["fraction"].get<double>() > 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    } while (std::chrono::steady_clock::now() < deadline);
    ASSERT_EQ(job["state"], "JOB_STATE_RUNNING") << job.dump();
    ASSERT_LT(job["progress"]["fraction"].get<double>(), 1.0) << "the render ended before the kill";
    server.kill_hard();
  }

  ServerProcess restarted(data, args);
  HttpTestClient http(restarted.http_port());
  const Json requeued = http.get("/v1/jobs/" + interrupted_id).json();
  ASSERT_TRUE(requeued.is_object());
  EXPECT_FALSE(is_final_state(requeued["state"])) << requeued.dump();
  const Json done = wait_until_final(http, interrupted_id);
  ASSERT_EQ(done["state"], "JOB_STATE_SUCCEEDED") << done.dump();
  EXPECT_EQ(done["attempts"], 2);
  bool requeue_recorded = false;
  for (const Json& change : done["history"]) {
    requeue_recorded |= change["reason"].get<std::string>().find("restart") != std::string::npos;
  }
  EXPECT_TRUE(requeue_recorded) << done["history"].dump();
  EXPECT_EQ(http.get("/v1/jobs/" + interrupted_id + "/image.exr").status, 200);

  const JobFiles after = download(http, finished_id);
  EXPECT_TRUE(after.exr == before.exr) << "image.exr changed";
  EXPECT_TRUE(after.png == before.png) << "preview.png changed";
  EXPECT_TRUE(after.stats == before.stats) << "stats.json changed";
  EXPECT_EQ(http.get("/v1/jobs").json()["jobs"].size(), 2u);
}

}  // namespace
}  // namespace dacrt::server::http_testing
