// Durability: a Backend destroyed mid-render (as a stop, or as a crash leaves the records) and constructed again
// on the same data folder runs the interrupted job again; a job that was being cancelled ends cancelled and is
// not run again; finished jobs and their files, scenes and client tokens survive unchanged; leftovers of
// interrupted writes are removed. The interrupted jobs are long_job(), which never ends by itself, so each is
// certainly mid-render when its Backend goes.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "server/core/job_store.h"
#include "server/core/proto_json.h"
#include "tests/server/core/backend_fixture.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::testing {
namespace {

namespace fs = std::filesystem;

v1::Job record_on_disk(const std::string& data_dir, const std::string& id) {
  v1::Job job;
  std::string error;
  EXPECT_TRUE(parse_record_json(read_file_bytes(data_dir + "/jobs/" + id + "/job.json"), &job, &error)) << error;
  return job;
}

bool has_change(const v1::Job& job, v1::JobState state, const std::string& reason) {
  for (const v1::StateChange& change : job.history()) {
    if (change.state() == state && change.reason() == reason) return true;
  }
  return false;
}

TEST(BackendRestart, InterruptedJobIsRequeuedAndRunsAgain) {
  TemporaryFolder data;
  std::string id;
  {
    Backend backend(test_config(data.path()));
    id = backend.submit_job(long_job()).job.id();
    ASSERT_EQ(wait_until_tracing(backend, id).state(), v1::JOB_STATE_RUNNING);
  }  // destroyed mid-render
  // A stop is not a cancel: the record still says running, as a crash would leave it.
  const v1::Job left = record_on_disk(data.path(), id);
  EXPECT_EQ(left.state(), v1::JOB_STATE_RUNNING);
  EXPECT_EQ(left.attempts(), 1u);

  Backend backend(test_config(data.path()));
  EXPECT_TRUE(has_change(backend.get_job(id), v1::JOB_STATE_QUEUED, "requeued after a server restart"));
  const v1::Job again = wait_until(backend, id, [](const v1::Job& job) {
    return is_final(job.state()) || (job.state() == v1::JOB_STATE_RUNNING && job.attempts() == 2);
  });
  ASSERT_EQ(again.state(), v1::JOB_STATE_RUNNING) << again.error();
  EXPECT_EQ(again.attempts(), 2u);
  EXPECT_EQ(states_of(again), (std::vector{v1::JOB_STATE_QUEUED, v1::JOB_STATE_RUNNING, v1::JOB_STATE_QUEUED,
                                           v1::JOB_STATE_RUNNING}));
  // (That a requeued job runs to its files: QueuedJobsKeepTheirOrderAndRun; this one would take too long.)
  backend.cancel_job(id);
  EXPECT_EQ(wait_until_final(backend, id).state(), v1::JOB_STATE_CANCELLED);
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
    EXPECT_TRUE(has_change(job, v1::JOB_STATE_QUEUED, "requeued after a server restart"));
    EXPECT_EQ(job.attempts(), 1u);
    EXPECT_GT(backend.output_file(ids[i], v1::OUTPUT_KIND_EXR).size_bytes, 0u);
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

TEST(BackendRestart, CancelledJobsStayFinished) {
  TemporaryFolder data;
  std::string cancelled, blocker;
  {
    Backend backend(test_config(data.path()));
    blocker = backend.submit_job(long_job()).job.id();
    cancelled = backend.submit_job(tiny_job()).job.id();  // behind it on the only worker
    ASSERT_EQ(backend.cancel_job(cancelled).state(), v1::JOB_STATE_CANCELLED);
    ASSERT_EQ(wait_until_tracing(backend, blocker).state(), v1::JOB_STATE_RUNNING);
    backend.cancel_job(blocker);
    ASSERT_EQ(wait_until_final(backend, blocker).state(), v1::JOB_STATE_CANCELLED);
  }
  Backend backend(test_config(data.path()));
  EXPECT_EQ(backend.get_job(cancelled).state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(backend.get_job(cancelled).attempts(), 0u);
  EXPECT_EQ(backend.get_job(blocker).state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(last_change(backend.get_job(blocker)).reason(), "cancelled by the client");
  EXPECT_EQ(backend.get_job(blocker).attempts(), 1u);
}

// What a crash (kill -9) just after CancelJob answered leaves: the record says CANCELLING, the render's partial
// files may be there. The next start honours the request instead of running the job again.
TEST(BackendRestart, CancellingRecordOnDiskEndsCancelledAndIsNotRunAgain) {
  TemporaryFolder data;
  std::string id;
  {
    Backend backend(test_config(data.path()));
    id = backend.submit_job(long_job()).job.id();
    ASSERT_EQ(wait_until_tracing(backend, id).state(), v1::JOB_STATE_RUNNING);
  }  // left running on disk
  v1::Job record = record_on_disk(data.path(), id);
  ASSERT_EQ(record.state(), v1::JOB_STATE_RUNNING);
  change_state(record, v1::JOB_STATE_CANCELLING, "cancel requested by the client");
  const fs::path folder = fs::path(data.path()) / "jobs" / id;
  { std::ofstream(folder / "job.json") << record_json(record); }
  { std::ofstream(folder / "image.exr") << "a partial image"; }
  { std::ofstream(folder / "stats.json") << "{}"; }

  Backend backend(test_config(data.path()));
  const v1::Job job = backend.get_job(id);
  EXPECT_EQ(job.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(states_of(job), (std::vector{v1::JOB_STATE_QUEUED, v1::JOB_STATE_RUNNING, v1::JOB_STATE_CANCELLING,
                                         v1::JOB_STATE_CANCELLED}));
  EXPECT_EQ(last_change(job).reason(), "cancelled: the server stopped while it was being cancelled");
  EXPECT_EQ(job.progress().phase(), "done");
  EXPECT_EQ(job.attempts(), 1u);
  EXPECT_FALSE(fs::exists(folder / "image.exr"));
  EXPECT_FALSE(fs::exists(folder / "stats.json"));
  EXPECT_EQ(record_on_disk(data.path(), id).SerializeAsString(), job.SerializeAsString());  // written at start
  EXPECT_EQ(api_error_of([&] { backend.output_file(id, v1::OUTPUT_KIND_EXR); }).code(), ErrorCode::not_ready);
  EXPECT_EQ(api_error_of([&] { backend.cancel_job(id); }).code(), ErrorCode::conflict);
  EXPECT_EQ(metric_value(backend.metrics_text(), "dacrt_jobs_finished_total{state=\"cancelled\"}"), 1.0);
  // Not queued: the only worker takes the next job at once, and the cancelled one is as it was.
  EXPECT_EQ(wait_until_final(backend, backend.submit_job(tiny_job()).job.id()).state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(backend.get_job(id).SerializeAsString(), job.SerializeAsString());
}

// A stop (SIGTERM) while the job is CANCELLING: its worker still ends it as cancelled, and the next start keeps
// it so.
TEST(BackendRestart, StopWhileCancellingEndsCancelledAndIsNotRunAgain) {
  TemporaryFolder data;
  std::string id;
  {
    Backend backend(test_config(data.path()));
    id = backend.submit_job(long_job()).job.id();
    ASSERT_EQ(wait_until_tracing(backend, id).state(), v1::JOB_STATE_RUNNING);
    ASSERT_EQ(backend.cancel_job(id).state(), v1::JOB_STATE_CANCELLING);
  }  // destroyed at once, whether or not the worker has got to the request yet
  EXPECT_EQ(record_on_disk(data.path(), id).state(), v1::JOB_STATE_CANCELLED);
  Backend backend(test_config(data.path()));
  const v1::Job job = backend.get_job(id);
  EXPECT_EQ(job.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(job.attempts(), 1u);
  EXPECT_FALSE(has_change(job, v1::JOB_STATE_QUEUED, "requeued after a server restart"));
  EXPECT_EQ(wait_until_final(backend, backend.submit_job(tiny_job()).job.id()).state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(backend.get_job(id).SerializeAsString(), job.SerializeAsString());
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
  const std::string id = backend.submit_job(tiny_job()).job.id();  // stays queued behind the blocker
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
