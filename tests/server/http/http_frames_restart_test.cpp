// kill -9 of the server in the middle of a frame job, then a restart on the same data folder: the job resumes
// from its first unfinished frame and never renders a finished frame again. Proved three ways: every frame is
// recorded once, with the attempt that rendered it (the first run's before the kill, the second's after, and
// the second starting at the first frame the first did not finish); the finished frames' statistics files are
// byte for byte what they were before the kill; and the restarted server's counter of rendered frames equals the
// frames its attempt recorded.
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "tests/server/http/frame_test_support.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

TEST(HttpFramesRestart, KillMidSequenceThenRestartResumesWithoutRenderingFinishedFramesAgain) {
  TemporaryFolder folder;
  const std::string data = folder.path() + "/data";
  const std::vector<std::string> args{"--workers", "1", "--threads-per-job", "1"};
  std::string id;
  std::map<int, std::string> stats_before;  // frame -> its stats.json before the kill
  {
    ServerProcess server(data, args);
    HttpTestClient http(server.http_port());
    const std::string scene = upload_animated_scene(http);
    // 1000 frames of milliseconds each: the kill comes long before the last.
    const Json job = submit_job(http, frame_job(scene, {{"start", 0}, {"end", 999}, {"fps", 100}}));
    ASSERT_TRUE(job.is_object());
    id = job["id"];
    const Json running = wait_for_finished_frames(http, id, 3);
    ASSERT_EQ(running["state"], "JOB_STATE_RUNNING") << running.dump();
    for (const int frame : finished_frames(running)) {
      const HttpReply stats = http.get(frame_route(id, frame, "stats.json"));
      ASSERT_EQ(stats.status, 200) << stats;
      stats_before[frame] = stats.body;
    }
    server.kill_hard();
  }

  ServerProcess restarted(data, args);
  HttpTestClient http(restarted.http_port());
  const Json requeued = http.get("/v1/jobs/" + id).json();
  ASSERT_TRUE(requeued.is_object());
  bool said_requeued = false;
  for (const Json& change : requeued["history"]) {
    said_requeued = said_requeued || change["reason"] == "requeued after a server restart";
  }
  EXPECT_TRUE(said_requeued) << requeued["history"].dump();
  // The second run renders a few frames, then the test cancels it (the rest would take seconds for nothing).
  const Json resumed = wait_until(http, id, [](const Json& j) {
    if (is_final_state(j.value("state", ""))) return true;
    int second = 0;
    for (const Json& f : j["finishedFrames"]) second += f["attempt"] == 2;
    return second >= 3;
  });
  ASSERT_EQ(resumed["state"], "JOB_STATE_RUNNING") << resumed.dump();
  ASSERT_EQ(http.cancel(id).status, 200);
  const Json job = wait_until_final(http, id);
  ASSERT_EQ(job["state"], "JOB_STATE_CANCELLED") << job.dump();

  std::set<int> seen;
  std::vector<int> first_run, second_run;
  for (const Json& f : job["finishedFrames"]) {
    const int frame = f["frame"];
    EXPECT_TRUE(seen.insert(frame).second) << "frame " << frame << " recorded twice: " << job["finishedFrames"].dump();
    (f["attempt"] == 1 ? first_run : second_run).push_back(frame);
    EXPECT_TRUE(f["attempt"] == 1 || f["attempt"] == 2) << f.dump();
  }
  // The first run: frames 0.. in order, including all seen before the kill; the second goes on from the next.
  ASSERT_GE(first_run.size(), stats_before.size());
  ASSERT_GE(second_run.size(), 3u);
  for (size_t i = 0; i < first_run.size(); ++i) EXPECT_EQ(first_run[i], int(i));
  for (size_t i = 0; i < second_run.size(); ++i) EXPECT_EQ(second_run[i], int(first_run.size() + i));
  // The frames finished before the kill were not written again.
  for (const auto& [frame, bytes] : stats_before) {
    EXPECT_EQ(http.get(frame_route(id, frame, "stats.json")).body, bytes) << "frame " << frame;
  }
  // This process rendered exactly the frames its attempt recorded.
  EXPECT_EQ(metric_value(http, "dacrt_frames_rendered_total"), double(second_run.size()));
}

}  // namespace
}  // namespace dacrt::server::http_testing
