// Deleting finished jobs and queueing failed or cancelled ones again, through the in-process Backend: a deleted
// job is gone from memory and disk (and stays gone after a restart), an unfinished one cannot be deleted, a
// requeued job keeps its history and loses its old files. A job that must stay queued waits behind long_job(),
// which never ends by itself; every wait is for an event.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/server/core/backend_fixture.h"
#include "tests/server/support/stalled_scene.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::testing {
namespace {

namespace fs = std::filesystem;

fs::path job_folder(const TemporaryFolder& data, const std::string& id) { return fs::path(data.path()) / "jobs" / id; }

void write_file(const fs::path& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

TEST(BackendJobDelete, FinishedJobIsRemovedWithItsFilesAndStaysGone) {
  TemporaryFolder data;
  std::string succeeded, cancelled;
  {
    Backend backend(test_config(data.path()));
    v1::RenderJob spec = tiny_job();
    spec.set_client_token("render-1");
    succeeded = backend.submit_job(spec).job.id();
    ASSERT_EQ(wait_until_final(backend, succeeded).state(), v1::JOB_STATE_SUCCEEDED);
    ASSERT_TRUE(fs::exists(job_folder(data, succeeded) / "image.exr"));
    const std::string running = backend.submit_job(long_job()).job.id();
    cancelled = backend.submit_job(tiny_job()).job.id();
    ASSERT_EQ(backend.cancel_job(cancelled).state(), v1::JOB_STATE_CANCELLED);

    backend.delete_job(succeeded);
    EXPECT_EQ(api_error_of([&] { backend.get_job(succeeded); }).code(), ErrorCode::not_found);
    EXPECT_EQ(api_error_of([&] { backend.output_file(succeeded, v1::OUTPUT_KIND_EXR); }).code(), ErrorCode::not_found);
    EXPECT_EQ(api_error_of([&] { backend.delete_job(succeeded); }).code(), ErrorCode::not_found);
    EXPECT_FALSE(fs::exists(job_folder(data, succeeded)));
    backend.delete_job(cancelled);
    EXPECT_FALSE(fs::exists(job_folder(data, cancelled)));
    // Its client token is free again: the same token makes a new job.
    const SubmitResult again = backend.submit_job(spec);
    EXPECT_TRUE(again.created);
    EXPECT_NE(again.job.id(), succeeded);
    backend.cancel_job(again.job.id());
    backend.cancel_job(running);
    ASSERT_EQ(wait_until_final(backend, running).state(), v1::JOB_STATE_CANCELLED);
  }
  Backend restarted(test_config(data.path()));
  EXPECT_EQ(api_error_of([&] { restarted.get_job(succeeded); }).code(), ErrorCode::not_found);
  EXPECT_EQ(api_error_of([&] { restarted.get_job(cancelled); }).code(), ErrorCode::not_found);
  EXPECT_EQ(restarted.list_jobs().size(), 2u);  // the long job and the token's second job, both cancelled
}

TEST(BackendJobDelete, QueuedRunningAndCancellingJobsAreNotDeleted) {
  TemporaryFolder data;
  ServiceConfig config = uncached_test_config(data.path());
  Backend backend(config);
  StalledScene scene(backend, data.path());
  const std::string running = backend.submit_job(tiny_job(scene.id())).job.id();
  const std::string queued = backend.submit_job(tiny_job()).job.id();
  ASSERT_EQ(wait_until_dequeued(backend, running).state(), v1::JOB_STATE_RUNNING);
  for (const auto& [id, state] : {std::pair{running, "running"}, std::pair{queued, "queued"}}) {
    const ApiError error = api_error_of([&] { backend.delete_job(id); });
    EXPECT_EQ(error.code(), ErrorCode::failed_precondition);
    EXPECT_NE(std::string(error.what()).find(state), std::string::npos) << error.what();
    EXPECT_TRUE(fs::exists(job_folder(data, id) / "job.json"));
  }
  ASSERT_EQ(backend.cancel_job(running).state(), v1::JOB_STATE_CANCELLING);
  EXPECT_EQ(api_error_of([&] { backend.delete_job(running); }).code(), ErrorCode::failed_precondition);
  EXPECT_EQ(backend.get_job(running).state(), v1::JOB_STATE_CANCELLING);
  scene.release();
  EXPECT_EQ(wait_until_final(backend, running).state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(wait_until_final(backend, queued).state(), v1::JOB_STATE_SUCCEEDED);
  backend.delete_job(running);  // finished now
  EXPECT_EQ(api_error_of([&] { backend.delete_job(std::string(32, '0')); }).code(), ErrorCode::not_found);
  EXPECT_EQ(api_error_of([&] { backend.delete_job("../x"); }).code(), ErrorCode::not_found);
}

TEST(BackendJobRequeue, CancelledJobIsQueuedAgainWithItsHistoryAndWithoutItsOldFiles) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string running = backend.submit_job(long_job()).job.id();  // holds the only worker
  const std::string id = backend.submit_job(tiny_job()).job.id();
  ASSERT_EQ(backend.cancel_job(id).state(), v1::JOB_STATE_CANCELLED);
  // What an earlier attempt might have left: requeue removes it before the job can run again.
  write_file(job_folder(data, id) / "image.exr", "stale");
  write_file(job_folder(data, id) / "preview.png", "stale");

  const v1::Job requeued = backend.requeue_job(id);
  EXPECT_EQ(requeued.state(), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(states_of(requeued), (std::vector{v1::JOB_STATE_QUEUED, v1::JOB_STATE_CANCELLED, v1::JOB_STATE_QUEUED}));
  EXPECT_EQ(last_change(requeued).reason(), "requeued by the client");
  EXPECT_EQ(requeued.progress().phase(), "queued");
  EXPECT_GT(requeued.queued_at(), requeued.created_at());
  EXPECT_FALSE(fs::exists(job_folder(data, id) / "image.exr"));
  EXPECT_FALSE(fs::exists(job_folder(data, id) / "preview.png"));
  const std::string record = read_file_bytes((job_folder(data, id) / "job.json").string());
  EXPECT_NE(record.find("requeued by the client"), std::string::npos) << record;  // durable before the answer
  // Only failed and cancelled jobs: a queued (or running, or succeeded) one is refused.
  const ApiError twice = api_error_of([&] { backend.requeue_job(id); });
  EXPECT_EQ(twice.code(), ErrorCode::failed_precondition);
  EXPECT_NE(std::string(twice.what()).find("queued"), std::string::npos) << twice.what();
  EXPECT_EQ(api_error_of([&] { backend.requeue_job(running); }).code(), ErrorCode::failed_precondition);

  backend.cancel_job(running);
  const v1::Job job = wait_until_final(backend, id);
  ASSERT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << job.error();
  EXPECT_EQ(states_of(job), (std::vector{v1::JOB_STATE_QUEUED, v1::JOB_STATE_CANCELLED, v1::JOB_STATE_QUEUED,
                                         v1::JOB_STATE_RUNNING, v1::JOB_STATE_SUCCEEDED}));
  EXPECT_GT(backend.output_file(id, v1::OUTPUT_KIND_PREVIEW_PNG).size_bytes, 5u);  // the new preview, not "stale"
  EXPECT_EQ(api_error_of([&] { backend.requeue_job(id); }).code(), ErrorCode::failed_precondition);
  EXPECT_EQ(api_error_of([&] { backend.requeue_job(std::string(32, '0')); }).code(), ErrorCode::not_found);
}

TEST(BackendJobRequeue, FailedJobRunsAgainAndItsErrorIsCleared) {
  TemporaryFolder data;
  ServiceConfig config = uncached_test_config(data.path());
  Backend backend(config);
  StalledScene scene(backend, data.path());
  const std::string id = backend.submit_job(tiny_job(scene.id())).job.id();
  ASSERT_EQ(wait_until_dequeued(backend, id).state(), v1::JOB_STATE_RUNNING);
  scene.release();  // its load fails
  const v1::Job failed = wait_until_final(backend, id);
  ASSERT_EQ(failed.state(), v1::JOB_STATE_FAILED);
  ASSERT_FALSE(failed.error().empty());

  const v1::Job requeued = backend.requeue_job(id);
  EXPECT_EQ(requeued.state(), v1::JOB_STATE_QUEUED);
  EXPECT_TRUE(requeued.error().empty());
  EXPECT_EQ(requeued.attempts(), 1u);  // runs started so far
  const v1::Job again = wait_until_final(backend, id);
  EXPECT_EQ(again.state(), v1::JOB_STATE_FAILED);  // the scene's file is still not there
  EXPECT_EQ(again.attempts(), 2u);
  EXPECT_EQ(states_of(again), (std::vector{v1::JOB_STATE_QUEUED, v1::JOB_STATE_RUNNING, v1::JOB_STATE_FAILED,
                                           v1::JOB_STATE_QUEUED, v1::JOB_STATE_RUNNING, v1::JOB_STATE_FAILED}));
}

TEST(BackendJobRequeue, JobWhoseSceneWasDeletedIsNotRequeued) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string running = backend.submit_job(long_job()).job.id();
  const std::string scene = backend.upload_scene({{"scene.glb", make_test_glb()}}).scene.id();
  const std::string id = backend.submit_job(tiny_job(scene)).job.id();
  backend.cancel_job(id);
  backend.delete_scene(scene);
  const ApiError error = api_error_of([&] { backend.requeue_job(id); });
  EXPECT_EQ(error.code(), ErrorCode::not_found);
  EXPECT_EQ(error.field(), "sceneId");
  EXPECT_EQ(backend.get_job(id).state(), v1::JOB_STATE_CANCELLED);
  backend.cancel_job(running);
}

}  // namespace
}  // namespace dacrt::server::testing
