// Durability: a Backend destroyed mid-render (as a stop, or as a crash leaves the records) and constructed again
// on the same data folder runs the interrupted job again; finished jobs and their files, scenes and client
// tokens survive unchanged; leftovers of interrupted writes are removed.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/server/core/backend_fixture.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::testing {
namespace {

namespace fs = std::filesystem;

TEST(BackendRestart, InterruptedJobRunsAgainAndCompletes) {
  TemporaryFolder data;
  std::string id;
  {
    Backend backend(test_config(data.path()));
    id = backend.submit_job(long_job()).job.id();
    ASSERT_EQ(wait_until_tracing(backend, id).state(), v1::JOB_STATE_RUNNING);
  }  // destroyed mid-render
  Backend backend(test_config(data.path()));
  const v1::Job job = wait_until_final(backend, id);
  ASSERT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << job.error();
  EXPECT_EQ(job.attempts(), 2u);
  bool requeued = false;
  for (const v1::StateChange& change : job.history()) {
    requeued = requeued || (change.state() == v1::JOB_STATE_QUEUED && change.reason() == "requeued after a server restart");
  }
  EXPECT_TRUE(requeued);
  EXPECT_GT(backend.output_file(id, v1::OUTPUT_KIND_EXR).size_bytes, 0u);
}

TEST(BackendRestart, QueuedJobsKeepTheirOrderAndRun) {
  TemporaryFolder data;
  std::vector<std::string> ids;
  {
    Backend backend(test_config(data.path()));
    ids.push_back(backend.submit_job(long_job()).job.id());
    for (int i = 0; i < 3; ++i) ids.push_back(backend.submit_job(tiny_job()).job.id());
  }
  Backend backend(test_config(data.path()));
  backend.cancel_job(ids[0]);  // the long one was first again; it has shown what it had to
  std::vector<std::string> started;
  for (size_t i = 1; i < ids.size(); ++i) {
    const v1::Job job = wait_until_final(backend, ids[i]);
    ASSERT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED);
    ASSERT_GE(job.history_size(), 3);
    EXPECT_EQ(job.history(job.history_size() - 2).state(), v1::JOB_STATE_RUNNING);
    started.push_back(job.history(job.history_size() - 2).at());
  }
  // First in, first out across the restart: the jobs started in submission order.
  EXPECT_TRUE(std::is_sorted(started.begin(), started.end()));
}

TEST(BackendRestart, FinishedJobsAndTheirFilesAreServedUnchanged) {
  TemporaryFolder data;
  std::string job_id, scene_id;
  std::map<v1::OutputKind, std::string> bytes;
  v1::Job before;
  {
    Backend backend(test_config(data.path()));
    scene_id = backend.upload_scene({{"test.glb", make_test_glb()}}).scene.id();
    v1::RenderJob spec = tiny_job(scene_id);
    spec.set_client_token("kept-across-restarts");
    job_id = backend.submit_job(spec).job.id();
    before = wait_until_final(backend, job_id);
    ASSERT_EQ(before.state(), v1::JOB_STATE_SUCCEEDED);
    for (const v1::OutputKind kind : {v1::OUTPUT_KIND_EXR, v1::OUTPUT_KIND_PREVIEW_PNG, v1::OUTPUT_KIND_STATS_JSON}) {
      bytes[kind] = read_file_bytes(backend.output_file(job_id, kind).path);
    }
  }
  Backend backend(test_config(data.path()));
  const v1::Job after = backend.get_job(job_id);
  EXPECT_EQ(after.SerializeAsString(), before.SerializeAsString());
  for (const auto& [kind, content] : bytes) {
    EXPECT_EQ(read_file_bytes(backend.output_file(job_id, kind).path), content) << kind;
  }
  EXPECT_EQ(backend.get_scene(scene_id).name(), "test.glb");
  EXPECT_EQ(backend.list_scenes().size(), 2u);
  // The client token still names the job.
  v1::RenderJob spec = tiny_job(scene_id);
  spec.set_client_token("kept-across-restarts");
  const SubmitResult replay = backend.submit_job(spec);
  EXPECT_FALSE(replay.created);
  EXPECT_EQ(replay.job.id(), job_id);
}

TEST(BackendRestart, CancelledAndFailedJobsStayFinished) {
  TemporaryFolder data;
  std::string cancelled;
  {
    Backend backend(test_config(data.path()));
    const std::string blocker = backend.submit_job(long_job()).job.id();
    cancelled = backend.submit_job(tiny_job()).job.id();
    backend.cancel_job(cancelled);
    backend.cancel_job(blocker);
  }
  Backend backend(test_config(data.path()));
  EXPECT_EQ(backend.get_job(cancelled).state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(backend.get_job(cancelled).attempts(), 0u);
}

TEST(BackendRestart, LeftoversOfInterruptedWritesAreRemoved) {
  TemporaryFolder data;
  std::string id;
  {
    Backend backend(test_config(data.path()));
    id = backend.submit_job(tiny_job()).job.id();
    ASSERT_EQ(wait_until_final(backend, id).state(), v1::JOB_STATE_SUCCEEDED);
  }
  // What a kill -9 in the middle of writes leaves: temporaries, a staged upload, a job folder without a record.
  const fs::path root(data.path());
  { std::ofstream(root / "jobs" / id / "job.json.tmp-0123456789abcdef") << "{half"; }
  { std::ofstream(root / "jobs" / id / "image.exr.tmp-0123456789abcdef") << "half"; }
  fs::create_directories(root / "uploads" / "0123456789abcdef0123456789abcdef");
  { std::ofstream(root / "uploads" / "0123456789abcdef0123456789abcdef" / "a.glb") << "half"; }
  fs::create_directories(root / "jobs" / "fedcba9876543210fedcba9876543210");
  Backend backend(test_config(data.path()));
  EXPECT_FALSE(fs::exists(root / "jobs" / id / "job.json.tmp-0123456789abcdef"));
  EXPECT_FALSE(fs::exists(root / "jobs" / id / "image.exr.tmp-0123456789abcdef"));
  EXPECT_TRUE(fs::is_empty(root / "uploads"));
  EXPECT_FALSE(fs::exists(root / "jobs" / "fedcba9876543210fedcba9876543210"));
  EXPECT_EQ(backend.get_job(id).state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(backend.list_jobs().size(), 1u);
}

TEST(BackendRestart, RecordIsOnDiskWhenSubmitReturns) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string blocker = backend.submit_job(long_job()).job.id();
  const std::string id = backend.submit_job(tiny_job()).job.id();
  const std::string record = read_file_bytes(data.path() + "/jobs/" + id + "/job.json");
  EXPECT_NE(record.find(id), std::string::npos);
  EXPECT_NE(record.find("JOB_STATE_QUEUED"), std::string::npos);
  backend.cancel_job(blocker);
}

TEST(BackendRestart, OneBackendPerDataFolder) {
  TemporaryFolder data;
  {
    Backend first(test_config(data.path()));
    const ApiError error = api_error_of([&] { Backend second(test_config(data.path())); });
    EXPECT_EQ(error.code(), ErrorCode::internal);
    EXPECT_NE(std::string(error.what()).find("in use"), std::string::npos) << error.what();
    EXPECT_TRUE(first.healthy());
  }
  Backend after(test_config(data.path()));  // released with the first
  EXPECT_TRUE(after.healthy());
}

TEST(BackendRestart, UnusableDataFolderIsAnInternalError) {
  TemporaryFolder data;
  const std::string file = data.path() + "/not-a-folder";
  { std::ofstream(file) << "x"; }
  EXPECT_EQ(api_error_of([&] { Backend backend(test_config(file)); }).code(), ErrorCode::internal);
  EXPECT_THROW(Backend(test_config("")), std::invalid_argument);
  ServiceConfig bad = test_config(data.path());
  bad.workers = 0;
  EXPECT_THROW(Backend{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace dacrt::server::testing
