// SubmitJob, GetJob, ListJobs, WatchJob and CancelJob against the real dacrt-server: defaults filled in, jobs
// listed newest first, a watch that follows a render to its end, and a cancel that stops a long one. A job that
// must still be queued or running when a test acts waits behind, or is, long_job(), which never ends by itself;
// tests wait on watch updates, never on the clock.
#include <algorithm>
#include <set>
#include <thread>

#include <gtest/gtest.h>

#include "tests/server/grpc/grpc_test_client.h"

namespace dacrt::server::testing::grpc_client {
namespace {

class GrpcJobs : public SharedServerTest<GrpcJobs> {
 public:
  static std::vector<std::string> server_args() { return {"--workers", "1"}; }
};

/// The deadline of a watch that follows a long_job(): a guard against a hang (a render's first wave of 2^24 paths
/// takes seconds to set up on a loaded machine), not a measure.
constexpr int kWatchGuardSeconds = 300;

v1::Job submit(Stub& stub, const v1::RenderJob& spec, grpc::ClientContext* context = nullptr) {
  v1::SubmitJobRequest request;
  *request.mutable_job() = spec;
  v1::Job job;
  const grpc::Status status = stub.SubmitJob(context ? context : call_context().get(), request, &job);
  EXPECT_TRUE(status.ok()) << status.error_message();
  return job;
}

/// WatchJob to its end: every update into *seen, the final status returned.
grpc::Status watch_to_end(Stub& stub, const std::string& job_id, std::vector<v1::Job>* seen) {
  auto context = call_context({}, kWatchGuardSeconds);
  v1::WatchJobRequest request;
  request.set_id(job_id);
  auto reader = stub.WatchJob(context.get(), request);
  for (v1::Job update; reader->Read(&update);) seen->push_back(update);
  return reader->Finish();
}

/// A watch of `job_id` whose context lives as long as it does.
struct Watch {
  Watch(Stub& stub, const std::string& job_id) : context(call_context({}, kWatchGuardSeconds)) {
    v1::WatchJobRequest request;
    request.set_id(job_id);
    reader = stub.WatchJob(context.get(), request);
  }
  std::unique_ptr<grpc::ClientContext> context;
  std::unique_ptr<grpc::ClientReader<v1::Job>> reader;
};

v1::Job cancel(Stub& stub, const std::string& job_id, grpc::Status* status) {
  v1::CancelJobRequest request;
  request.set_id(job_id);
  v1::Job job;
  *status = stub.CancelJob(call_context().get(), request, &job);
  return job;
}

bool is_rendering(const v1::Job& job) {
  return job.state() == v1::JOB_STATE_RUNNING && (job.progress().phase() == "trace" || job.progress().phase() == "shade");
}

bool is_job_id(const std::string& id) {
  return id.size() == 32 && std::all_of(id.begin(), id.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

TEST_F(GrpcJobs, SubmittedJobHasItsDefaultsFilledAndGetJobReturnsIt) {
  v1::RenderJob spec;
  spec.set_scene_id("cornell");
  spec.set_width(32);
  spec.set_height(24);
  spec.set_spp(1);
  const v1::Job job = submit(stub(), spec);
  EXPECT_TRUE(is_job_id(job.id())) << job.id();
  EXPECT_EQ(job.spec().scene_id(), "cornell");
  EXPECT_EQ(job.spec().width(), 32);
  EXPECT_EQ(job.spec().height(), 24);
  EXPECT_EQ(job.spec().spp(), 1);
  // What the client left out, as ListMethods documents.
  EXPECT_EQ(job.spec().bounces(), 4);
  EXPECT_EQ(job.spec().method(), "ours");
  EXPECT_EQ(job.spec().seed(), 1u);
  EXPECT_EQ(job.spec().threads(), 0);
  EXPECT_TRUE(job.spec().has_aovs());
  EXPECT_FALSE(job.spec().aovs());
  ASSERT_FALSE(job.history().empty());
  EXPECT_EQ(job.history(0).state(), v1::JOB_STATE_QUEUED);
  EXPECT_FALSE(job.created_at().empty());

  v1::GetJobRequest request;
  request.set_id(job.id());
  v1::Job fetched;
  const grpc::Status status = stub().GetJob(call_context().get(), request, &fetched);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(fetched.id(), job.id());
  EXPECT_EQ(fetched.spec().SerializeAsString(), job.spec().SerializeAsString());

  const v1::Job done = wait_for_final_state(stub(), job.id());
  EXPECT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED) << done.error();
  EXPECT_EQ(done.progress().fraction(), 1.0);
  EXPECT_GT(done.statistics().rays(), 0u);
  EXPECT_GE(done.attempts(), 1u);
}

TEST_F(GrpcJobs, ListJobsIsNewestFirstAndHonoursStateAndLimit) {
  const v1::Job first = submit(stub(), tiny_job());
  const v1::Job second = submit(stub(), tiny_job());
  ASSERT_NE(first.id(), second.id());
  ASSERT_EQ(wait_for_final_state(stub(), first.id()).state(), v1::JOB_STATE_SUCCEEDED);
  ASSERT_EQ(wait_for_final_state(stub(), second.id()).state(), v1::JOB_STATE_SUCCEEDED);

  v1::ListJobsResponse all;
  ASSERT_TRUE(stub().ListJobs(call_context().get(), {}, &all).ok());
  std::vector<std::string> ids;
  for (const v1::Job& job : all.jobs()) ids.push_back(job.id());
  const auto first_at = std::find(ids.begin(), ids.end(), first.id());
  const auto second_at = std::find(ids.begin(), ids.end(), second.id());
  ASSERT_NE(first_at, ids.end());
  ASSERT_NE(second_at, ids.end());
  EXPECT_LT(second_at, first_at);  // newest first
  EXPECT_EQ(std::set<std::string>(ids.begin(), ids.end()).size(), ids.size());  // none twice

  v1::ListJobsRequest newest;
  newest.set_limit(1);
  v1::ListJobsResponse one;
  ASSERT_TRUE(stub().ListJobs(call_context().get(), newest, &one).ok());
  ASSERT_EQ(one.jobs_size(), 1);
  EXPECT_EQ(one.jobs(0).id(), ids.front());

  v1::ListJobsRequest succeeded;
  succeeded.set_state(v1::JOB_STATE_SUCCEEDED);
  v1::ListJobsResponse finished;
  ASSERT_TRUE(stub().ListJobs(call_context().get(), succeeded, &finished).ok());
  EXPECT_GE(finished.jobs_size(), 2);
  for (const v1::Job& job : finished.jobs()) EXPECT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << job.id();
}

TEST_F(GrpcJobs, WatchJobFollowsAQueuedJobUpToItsSuccessAndEnds) {
  // The watched job waits behind one that never ends by itself, so the watch certainly starts in the queue.
  const v1::Job blocker = submit(stub(), long_job());
  v1::RenderJob spec = tiny_job();
  spec.set_width(96);
  spec.set_height(96);
  spec.set_spp(4);
  const v1::Job job = submit(stub(), spec);
  Watch watch(stub(), job.id());
  v1::Job first;
  ASSERT_TRUE(watch.reader->Read(&first));
  std::vector<v1::Job> seen = {first};
  EXPECT_EQ(seen.front().state(), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(seen.front().progress().fraction(), 0.0);
  grpc::Status status;
  cancel(stub(), blocker.id(), &status);
  ASSERT_TRUE(status.ok()) << status.error_message();
  for (v1::Job update; watch.reader->Read(&update);) seen.push_back(update);
  status = watch.reader->Finish();
  ASSERT_TRUE(status.ok()) << status.error_message();

  ASSERT_GE(seen.size(), 2u);
  for (const v1::Job& update : seen) EXPECT_EQ(update.id(), job.id());
  EXPECT_EQ(seen.back().state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(seen.back().progress().fraction(), 1.0);
  EXPECT_EQ(seen.back().progress().phase(), "done");
  for (size_t i = 1; i < seen.size(); ++i) {
    // Every message is news (a state or progress change), and a single run never goes back.
    EXPECT_NE(seen[i].SerializeAsString(), seen[i - 1].SerializeAsString()) << "update " << i << " repeats";
    EXPECT_GE(seen[i].progress().fraction(), seen[i - 1].progress().fraction()) << "update " << i;
  }
  // Only the last update is final: the stream ended right after it.
  for (size_t i = 0; i + 1 < seen.size(); ++i) EXPECT_FALSE(is_final(seen[i].state())) << "update " << i;
}

TEST_F(GrpcJobs, WatchOfAFinishedJobSendsItOnceAndEnds) {
  const v1::Job job = submit(stub(), tiny_job());
  ASSERT_EQ(wait_for_final_state(stub(), job.id()).state(), v1::JOB_STATE_SUCCEEDED);
  std::vector<v1::Job> seen;
  EXPECT_TRUE(watch_to_end(stub(), job.id(), &seen).ok());
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].state(), v1::JOB_STATE_SUCCEEDED);
}

TEST_F(GrpcJobs, CancelStopsARunningJobAndACancelledJobHasNoImage) {
  const v1::Job job = submit(stub(), long_job());
  // Wait until it renders: cancelling a running job is the case that needs the render to stop. It renders on
  // until cancelled, so the watch shows its progress whenever this thread gets to look.
  Watch watch(stub(), job.id());
  std::vector<v1::Job> seen;
  bool rendering = false;
  const v1::Job running = read_until(*watch.reader, is_rendering, &rendering, &seen);
  ASSERT_TRUE(rendering) << "the watch ended in state " << v1::JobState_Name(running.state());
  EXPECT_GT(running.progress().fraction(), 0.0);
  EXPECT_LT(running.progress().fraction(), 1.0);

  // The answer comes at once, with the request recorded; the render stops after it.
  grpc::Status status;
  const v1::Job answer = cancel(stub(), job.id(), &status);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(answer.state(), v1::JOB_STATE_CANCELLING);
  ASSERT_FALSE(answer.history().empty());
  EXPECT_EQ(answer.history().rbegin()->state(), v1::JOB_STATE_CANCELLING);
  EXPECT_EQ(answer.history().rbegin()->reason(), "cancel requested by the client");
  // Not final: the outputs are refused as for a running job (the worker may have finished it by now; then too).
  std::string bytes;
  EXPECT_EQ(read_output(stub(), job.id(), v1::OUTPUT_KIND_EXR, &bytes).error_code(),
            grpc::StatusCode::FAILED_PRECONDITION);

  // The watch goes on past CANCELLING and ends with CANCELLED as its last update.
  for (v1::Job update; watch.reader->Read(&update);) seen.push_back(update);
  status = watch.reader->Finish();
  EXPECT_TRUE(status.ok()) << status.error_message();
  const v1::Job& last = seen.back();
  EXPECT_EQ(last.state(), v1::JOB_STATE_CANCELLED);
  ASSERT_GE(last.history_size(), 2);
  EXPECT_EQ(last.history(last.history_size() - 2).state(), v1::JOB_STATE_CANCELLING);
  EXPECT_EQ(last.history(last.history_size() - 1).reason(), "cancelled by the client");
  for (size_t i = 1; i < seen.size(); ++i) {
    EXPECT_NE(seen[i].SerializeAsString(), seen[i - 1].SerializeAsString()) << "update " << i << " repeats";
    EXPECT_GE(seen[i].progress().fraction(), seen[i - 1].progress().fraction()) << "update " << i;
    // Once cancelling, never running again.
    if (seen[i - 1].state() == v1::JOB_STATE_CANCELLING) {
      EXPECT_NE(seen[i].state(), v1::JOB_STATE_RUNNING) << "update " << i;
    }
  }
  for (size_t i = 0; i + 1 < seen.size(); ++i) EXPECT_FALSE(is_final(seen[i].state())) << "update " << i;

  EXPECT_EQ(read_output(stub(), job.id(), v1::OUTPUT_KIND_EXR, &bytes).error_code(),
            grpc::StatusCode::FAILED_PRECONDITION);
  cancel(stub(), job.id(), &status);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::ALREADY_EXISTS);

  // The worker is free again: the next job runs to its end.
  EXPECT_EQ(wait_for_final_state(stub(), submit(stub(), tiny_job()).id()).state(), v1::JOB_STATE_SUCCEEDED);
}

TEST_F(GrpcJobs, WatchOfAQueuedJobIsQuietUntilItChangesAndCancelEndsIt) {
  const v1::Job running = submit(stub(), long_job());
  const v1::Job queued = submit(stub(), tiny_job());  // behind the long one on the only worker, for good
  Watch watch(stub(), queued.id());
  v1::Job update;
  ASSERT_TRUE(watch.reader->Read(&update));
  EXPECT_EQ(update.state(), v1::JOB_STATE_QUEUED);
  // Meanwhile the job ahead starts rendering (seconds for its first wave): the queued job does not change, so
  // its watch, which looks again every 200 ms, must send nothing all that time.
  Watch ahead(stub(), running.id());
  bool rendering = false;
  read_until(*ahead.reader, is_rendering, &rendering);
  ASSERT_TRUE(rendering);

  grpc::Status status;
  const v1::Job cancelled = cancel(stub(), queued.id(), &status);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(cancelled.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(cancelled.history().rbegin()->reason(), "cancelled by the client while queued");
  EXPECT_EQ(cancelled.attempts(), 0u);
  std::vector<v1::Job> seen = {update};
  while (watch.reader->Read(&update)) seen.push_back(update);
  EXPECT_TRUE(watch.reader->Finish().ok());
  // Exactly the job as it was, then its one change.
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[1].state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(seen[1].SerializeAsString(), cancelled.SerializeAsString());

  EXPECT_EQ(cancel(stub(), running.id(), &status).state(), v1::JOB_STATE_CANCELLING);
  ASSERT_TRUE(status.ok()) << status.error_message();
  ahead.context->TryCancel();
  ahead.reader->Finish();
  EXPECT_EQ(wait_for_final_state(stub(), running.id()).state(), v1::JOB_STATE_CANCELLED);
}

TEST_F(GrpcJobs, SameClientTokenOrIdempotencyKeyReturnsTheSameJob) {
  v1::RenderJob spec = tiny_job();
  spec.set_client_token("grpc-test-token-1");
  const v1::Job first = submit(stub(), spec);
  const v1::Job second = submit(stub(), spec);
  EXPECT_EQ(first.id(), second.id());

  auto keyed = [&] {
    auto context = call_context();
    context->AddMetadata("idempotency-key", "grpc-test-key-1");
    return submit(stub(), tiny_job(), context.get());
  };
  const v1::Job third = keyed();
  EXPECT_NE(third.id(), first.id());
  EXPECT_EQ(keyed().id(), third.id());
}

TEST_F(GrpcJobs, AReferenceJobGivesTheErrorAgainstItsImageAndABadOneIsRefusedNamingTheField) {
  v1::RenderJob spec;
  spec.set_scene_id("cornell");
  spec.set_width(24);
  spec.set_height(16);
  spec.set_spp(2);
  spec.set_bounces(2);
  const v1::Job reference = wait_for_final_state(stub(), submit(stub(), spec).id());
  ASSERT_EQ(reference.state(), v1::JOB_STATE_SUCCEEDED) << reference.error();
  spec.set_spp(1);
  spec.set_reference_job_id(reference.id());
  const v1::Job job = wait_for_final_state(stub(), submit(stub(), spec).id());
  ASSERT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << job.error();
  EXPECT_EQ(job.statistics().vs_reference().job_id(), reference.id());
  EXPECT_GT(job.statistics().vs_reference().rmse(), 0.0);  // 1 spp against 2
  EXPECT_GT(job.statistics().vs_reference().psnr_db(), 0.0);

  spec.set_width(25);
  v1::SubmitJobRequest request;
  *request.mutable_job() = spec;
  v1::Job refused;
  auto context = call_context();
  const grpc::Status status = stub().SubmitJob(context.get(), request, &refused);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(trailing_metadata(*context, "dacrt-error-field"), "referenceJobId");
}

}  // namespace
}  // namespace dacrt::server::testing::grpc_client
