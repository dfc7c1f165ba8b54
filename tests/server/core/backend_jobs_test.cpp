// Jobs through the in-process Backend: the path from submission to files, states and their reasons, progress,
// the bounded queue, parallel submissions, idempotency and cancellation.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <thread>

#include "tests/server/core/backend_fixture.h"

namespace dacrt::server::testing {
namespace {

std::vector<v1::JobState> states_of(const v1::Job& job) {
  std::vector<v1::JobState> states;
  for (const v1::StateChange& change : job.history()) states.push_back(change.state());
  return states;
}

TEST(BackendJobs, CornellJobRunsToItsFiles) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const SubmitResult submitted = backend.submit_job(tiny_job());
  EXPECT_TRUE(submitted.created);
  EXPECT_EQ(submitted.job.id().size(), 32u);
  EXPECT_EQ(submitted.job.state(), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(submitted.job.progress().phase(), "queued");

  const v1::Job job = wait_until_final(backend, submitted.job.id());
  ASSERT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << job.error();
  EXPECT_EQ(states_of(job), (std::vector{v1::JOB_STATE_QUEUED, v1::JOB_STATE_RUNNING, v1::JOB_STATE_SUCCEEDED}));
  for (const v1::StateChange& change : job.history()) {
    EXPECT_FALSE(change.reason().empty());
    EXPECT_EQ(change.at().size(), 27u) << change.at();  // 2024-05-01T12:34:56.789012Z
    EXPECT_EQ(change.at().back(), 'Z');
  }
  EXPECT_EQ(job.history(0).reason(), "submitted");
  EXPECT_EQ(job.attempts(), 1u);
  EXPECT_DOUBLE_EQ(job.progress().fraction(), 1.0);
  EXPECT_EQ(job.progress().phase(), "done");
  EXPECT_GT(job.statistics().rays(), 32u * 32u);  // at least the camera rays
  EXPECT_GT(job.statistics().waves(), 0u);
  EXPECT_FALSE(job.statistics().effects().empty());
  EXPECT_GT(job.timings().render_ms(), 0.0);
  EXPECT_GE(job.timings().render_ms(), job.timings().trace_ms());
  EXPECT_GT(job.timings().write_ms(), 0.0);

  for (const auto& [kind, type] : {std::pair{v1::OUTPUT_KIND_EXR, "image/x-exr"},
                                   {v1::OUTPUT_KIND_UNSPECIFIED, "image/x-exr"},
                                   {v1::OUTPUT_KIND_PREVIEW_PNG, "image/png"},
                                   {v1::OUTPUT_KIND_STATS_JSON, "application/json"}}) {
    const OutputFile file = backend.output_file(job.id(), kind);
    EXPECT_EQ(file.content_type, type);
    EXPECT_TRUE(std::filesystem::exists(file.path));
    EXPECT_EQ(file.size_bytes, std::filesystem::file_size(file.path));
    EXPECT_GT(file.size_bytes, 0u);
  }
  const v1::Statistics statistics = backend.statistics(job.id());
  EXPECT_EQ(statistics.rays(), job.statistics().rays());
  EXPECT_NE(statistics.report_json().find("\"rays\""), std::string::npos);
}

TEST(BackendJobs, DefaultsAreFilledIn) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  v1::RenderJob spec;
  spec.set_scene_id("cornell");
  spec.set_width(8);  // everything else from the defaults
  const v1::Job job = backend.submit_job(spec).job;
  EXPECT_EQ(job.spec().width(), 8);
  EXPECT_EQ(job.spec().height(), 512);
  EXPECT_EQ(job.spec().spp(), 16);
  EXPECT_EQ(job.spec().bounces(), 4);
  EXPECT_EQ(job.spec().method(), "ours");
  EXPECT_EQ(job.spec().seed(), 1u);
  EXPECT_EQ(job.spec().threads(), 0);
  EXPECT_TRUE(job.spec().has_aovs());
  EXPECT_FALSE(job.spec().aovs());
  backend.cancel_job(job.id());
}

TEST(BackendJobs, ProgressMovesAndNeverGoesBack) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  v1::RenderJob spec = tiny_job();
  spec.set_width(96);
  spec.set_height(96);
  spec.set_spp(4);
  spec.set_bounces(3);
  const std::string id = backend.submit_job(spec).job.id();
  std::vector<std::string> phases;
  std::vector<double> fractions;
  JobSnapshot snapshot = backend.wait_for_change(id, 0, std::chrono::milliseconds(0));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!is_final(snapshot.job.state()) && std::chrono::steady_clock::now() < deadline) {
    const JobSnapshot next = backend.wait_for_change(id, snapshot.version, std::chrono::seconds(5));
    EXPECT_GE(next.version, snapshot.version);
    snapshot = next;
    if (snapshot.job.state() == v1::JOB_STATE_RUNNING) {
      phases.push_back(snapshot.job.progress().phase());
      fractions.push_back(snapshot.job.progress().fraction());
    }
  }
  ASSERT_EQ(snapshot.job.state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  // Waiters can miss intermediate versions, but a render of several bounces shows more than one phase.
  std::set<std::string> seen(phases.begin(), phases.end());
  EXPECT_GE(seen.size(), 2u);
  for (const std::string& phase : seen) {
    EXPECT_TRUE(phase == "load" || phase == "build" || phase == "trace" || phase == "shade" || phase == "write")
        << phase;
  }
  // Without a change the wait times out and hands back the same version.
  const JobSnapshot idle = backend.wait_for_change(id, snapshot.version, std::chrono::milliseconds(50));
  EXPECT_EQ(idle.version, snapshot.version);
}

TEST(BackendJobs, TwentyParallelSubmissionsAllSucceedOnce) {
  TemporaryFolder data;
  Backend backend(test_config(data.path(), 2));
  constexpr int kJobs = 20;
  std::vector<std::string> ids(kJobs);
  std::vector<std::thread> threads;
  for (int i = 0; i < kJobs; ++i) {
    threads.emplace_back([&, i] {
      v1::RenderJob spec = tiny_job();
      spec.set_seed(uint64_t(i + 1));
      ids[size_t(i)] = backend.submit_job(spec).job.id();
    });
  }
  for (std::thread& t : threads) t.join();
  const std::set<std::string> distinct(ids.begin(), ids.end());
  EXPECT_EQ(distinct.size(), size_t(kJobs));
  for (const std::string& id : ids) {
    const v1::Job job = wait_until_final(backend, id);
    EXPECT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << id << ": " << job.error();
    EXPECT_EQ(job.attempts(), 1u);
  }
  const std::vector<v1::Job> listed = backend.list_jobs();
  EXPECT_EQ(listed.size(), size_t(kJobs));
  EXPECT_EQ(backend.list_jobs(v1::JOB_STATE_SUCCEEDED).size(), size_t(kJobs));
  EXPECT_EQ(backend.list_jobs(v1::JOB_STATE_UNSPECIFIED, 5).size(), 5u);
  EXPECT_TRUE(backend.list_jobs(v1::JOB_STATE_FAILED).empty());
  // Every seed rendered once: the jobs' seeds are 1..20 exactly.
  std::set<uint64_t> seeds;
  for (const v1::Job& job : listed) seeds.insert(job.spec().seed());
  EXPECT_EQ(seeds.size(), size_t(kJobs));
  EXPECT_EQ(*seeds.begin(), 1u);
  EXPECT_EQ(*seeds.rbegin(), uint64_t(kJobs));
}

TEST(BackendJobs, ListIsNewestFirst) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  std::vector<std::string> ids;
  for (int i = 0; i < 3; ++i) ids.push_back(backend.submit_job(tiny_job()).job.id());
  const std::vector<v1::Job> listed = backend.list_jobs();
  ASSERT_EQ(listed.size(), 3u);
  EXPECT_EQ(listed[0].id(), ids[2]);
  EXPECT_EQ(listed[2].id(), ids[0]);
  EXPECT_EQ(api_error_of([&] { backend.list_jobs(v1::JOB_STATE_UNSPECIFIED, -1); }).code(),
            ErrorCode::invalid_argument);
}

TEST(BackendJobs, UnknownAndMalformedJobIdsAreNotFound) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  for (const std::string id : {"0123456789abcdef0123456789abcdef", "../../etc/passwd", "", "ABCDEF"}) {
    EXPECT_EQ(api_error_of([&] { backend.get_job(id); }).code(), ErrorCode::not_found) << id;
    EXPECT_EQ(api_error_of([&] { backend.cancel_job(id); }).code(), ErrorCode::not_found) << id;
    EXPECT_EQ(api_error_of([&] { backend.output_file(id, v1::OUTPUT_KIND_EXR); }).code(), ErrorCode::not_found);
    EXPECT_EQ(api_error_of([&] { backend.statistics(id); }).code(), ErrorCode::not_found);
    EXPECT_EQ(api_error_of([&] { backend.wait_for_change(id, 0, std::chrono::milliseconds(1)); }).code(),
              ErrorCode::not_found);
  }
}

TEST(BackendJobs, OutputsOfAnUnfinishedJobAreNotReady) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string running = backend.submit_job(long_job()).job.id();
  const std::string queued = backend.submit_job(tiny_job()).job.id();
  const ApiError error = api_error_of([&] { backend.output_file(queued, v1::OUTPUT_KIND_EXR); });
  EXPECT_EQ(error.code(), ErrorCode::not_ready);
  EXPECT_NE(std::string(error.what()).find("queued"), std::string::npos) << error.what();
  EXPECT_EQ(api_error_of([&] { backend.statistics(queued); }).code(), ErrorCode::not_ready);
  backend.cancel_job(queued);
  backend.cancel_job(running);
}

TEST(BackendJobs, FullQueueIsRefusedWithRetryAfter) {
  TemporaryFolder data;
  ServiceConfig config = test_config(data.path());
  config.limits.max_queued_jobs = 2;
  Backend backend(config);
  const std::string running = backend.submit_job(long_job()).job.id();
  wait_until_tracing(backend, running);  // out of the queue, in the worker
  backend.submit_job(tiny_job());
  backend.submit_job(tiny_job());
  const ApiError error = api_error_of([&] { backend.submit_job(tiny_job()); });
  EXPECT_EQ(error.code(), ErrorCode::resource_exhausted);
  EXPECT_GE(error.retry_after_seconds(), 1);
  EXPECT_EQ(backend.list_jobs().size(), 3u);  // the refused job left no trace
  backend.cancel_job(running);
}

TEST(BackendJobs, SameClientTokenGivesTheSameJob) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  v1::RenderJob spec = tiny_job();
  spec.set_client_token("nightly-42");
  const SubmitResult first = backend.submit_job(spec);
  EXPECT_TRUE(first.created);
  const SubmitResult again = backend.submit_job(spec);
  EXPECT_FALSE(again.created);
  EXPECT_EQ(again.job.id(), first.job.id());
  // The Idempotency-Key header takes the token's place.
  v1::RenderJob without_token = tiny_job();
  const SubmitResult by_key = backend.submit_job(without_token, "nightly-42");
  EXPECT_FALSE(by_key.created);
  EXPECT_EQ(by_key.job.id(), first.job.id());
  // Defaults count as given: the same job spelled out explicitly is the same job.
  v1::RenderJob explicit_spec = spec;
  explicit_spec.set_method("ours");
  explicit_spec.set_seed(1);
  EXPECT_EQ(backend.submit_job(explicit_spec).job.id(), first.job.id());

  v1::RenderJob different = spec;
  different.set_spp(2);
  const ApiError conflict = api_error_of([&] { backend.submit_job(different); });
  EXPECT_EQ(conflict.code(), ErrorCode::conflict);
  EXPECT_EQ(conflict.field(), "clientToken");
  const ApiError mismatch = api_error_of([&] { backend.submit_job(spec, "another-key"); });
  EXPECT_EQ(mismatch.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(mismatch.field(), "clientToken");
  EXPECT_EQ(backend.list_jobs().size(), 1u);
}

TEST(BackendJobs, ParallelSubmissionsWithOneTokenMakeOneJob) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  std::vector<std::string> ids(8);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < ids.size(); ++i) {
    threads.emplace_back([&, i] { ids[i] = backend.submit_job(tiny_job(), "same-key").job.id(); });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(std::set<std::string>(ids.begin(), ids.end()).size(), 1u);
  EXPECT_EQ(backend.list_jobs().size(), 1u);
}

TEST(BackendJobs, CancelQueuedJobAtOnce) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string running = backend.submit_job(long_job()).job.id();
  const std::string queued = backend.submit_job(tiny_job()).job.id();
  const v1::Job cancelled = backend.cancel_job(queued);
  EXPECT_EQ(cancelled.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(cancelled.history(cancelled.history_size() - 1).reason(), "cancelled by the client while queued");
  EXPECT_EQ(cancelled.attempts(), 0u);
  const ApiError again = api_error_of([&] { backend.cancel_job(queued); });
  EXPECT_EQ(again.code(), ErrorCode::conflict);
  backend.cancel_job(running);
}

TEST(BackendJobs, CancelRunningJobStopsItWithinASecond) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string id = backend.submit_job(long_job()).job.id();
  ASSERT_EQ(wait_until_tracing(backend, id).state(), v1::JOB_STATE_RUNNING);
  const auto start = std::chrono::steady_clock::now();
  const v1::Job job = backend.cancel_job(id);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(job.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_LT(seconds, 1.0);  // the requirement: cancellation stops work within a second
  EXPECT_EQ(job.history(job.history_size() - 1).reason(), "cancelled by the client");
  EXPECT_EQ(api_error_of([&] { backend.output_file(id, v1::OUTPUT_KIND_EXR); }).code(), ErrorCode::not_ready);
  // No output of the stopped render is left behind, and the worker takes the next job.
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(data.path()) / "jobs" / id / "image.exr"));
  EXPECT_EQ(wait_until_final(backend, backend.submit_job(tiny_job()).job.id()).state(), v1::JOB_STATE_SUCCEEDED);
}

TEST(BackendJobs, FinishedJobCannotBeCancelled) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string id = backend.submit_job(tiny_job()).job.id();
  ASSERT_EQ(wait_until_final(backend, id).state(), v1::JOB_STATE_SUCCEEDED);
  const ApiError error = api_error_of([&] { backend.cancel_job(id); });
  EXPECT_EQ(error.code(), ErrorCode::conflict);
  EXPECT_NE(std::string(error.what()).find("succeeded"), std::string::npos);
}

}  // namespace
}  // namespace dacrt::server::testing
