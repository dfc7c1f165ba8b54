// Jobs through the in-process Backend: the path from submission to files, states and their reasons, progress,
// the bounded queue, parallel submissions, idempotency and cancellation. Nothing here depends on how fast the
// machine is: a job that must still be queued or running when the test acts waits behind, or is, long_job(),
// which never ends by itself, and every wait is for an event (with a guard of minutes against a hang).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/server/core/backend_fixture.h"
#include "tests/server/support/stalled_scene.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::testing {
namespace {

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
  EXPECT_EQ(job.progress().eta_seconds(), 0.0);
  EXPECT_TRUE(job.warnings().empty()) << "the Cornell box has its light";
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

/// The test scene without its point light: nothing in it emits.
UploadResult upload_unlit_scene(Backend& backend) {
  std::string bin;
  nlohmann::json doc = nlohmann::json::parse(make_test_gltf("unlit.bin", &bin));
  doc.erase("extensionsUsed");
  doc.erase("extensions");
  for (nlohmann::json& node : doc["nodes"]) node.erase("extensions");
  return backend.upload_scene({{"unlit.gltf", doc.dump()}, {"unlit.bin", bin}});
}

TEST(BackendJobs, UnlitScenesWarnAndEnvironmentAutoLightsThem) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string scene = upload_unlit_scene(backend).scene.id();
  const v1::Job dark = wait_until_final(backend, backend.submit_job(tiny_job(scene)).job.id());
  ASSERT_EQ(dark.state(), v1::JOB_STATE_SUCCEEDED) << dark.error();
  ASSERT_EQ(dark.warnings_size(), 1);
  EXPECT_NE(dark.warnings(0).find("nothing in the scene emits light and the environment is black"),
            std::string::npos) << dark.warnings(0);
  v1::RenderJob sky = tiny_job(scene);
  sky.mutable_environment()->set_auto_(true);
  const v1::Job lit = wait_until_final(backend, backend.submit_job(sky).job.id());
  ASSERT_EQ(lit.state(), v1::JOB_STATE_SUCCEEDED) << lit.error();
  ASSERT_EQ(lit.warnings_size(), 1);
  EXPECT_NE(lit.warnings(0).find("lit by a constant white environment"), std::string::npos) << lit.warnings(0);
  EXPECT_TRUE(lit.spec().environment().auto_());
  EXPECT_NE(backend.statistics(lit.id()).report_json().find("\"lit_by_auto_environment\": true"), std::string::npos);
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
  // (Left to the Backend's destructor, which stops it wherever it is.)
}

TEST(BackendJobs, ProgressMovesAndNeverGoesBack) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  // A render that goes on until cancelled, so that however late this thread looks, there is progress to see.
  const std::string id = backend.submit_job(long_job()).job.id();
  std::set<std::string> phases;
  std::vector<double> fractions;
  JobSnapshot snapshot = backend.wait_for_change(id, 0, std::chrono::milliseconds(0));
  const auto guard = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  while (!is_final(snapshot.job.state()) && phases.size() < 3 && std::chrono::steady_clock::now() < guard) {
    const JobSnapshot next = backend.wait_for_change(id, snapshot.version, std::chrono::seconds(5));
    EXPECT_GE(next.version, snapshot.version);
    snapshot = next;
    if (snapshot.job.state() == v1::JOB_STATE_RUNNING) {
      phases.insert(snapshot.job.progress().phase());
      fractions.push_back(snapshot.job.progress().fraction());
      // Once a trace has been timed (the shade phase starts after it), the renderer has an estimate.
      if (snapshot.job.progress().phase() == "shade") {
        EXPECT_TRUE(snapshot.job.progress().has_eta_seconds());
        EXPECT_GE(snapshot.job.progress().eta_seconds(), 0.0);
      }
    }
  }
  ASSERT_EQ(snapshot.job.state(), v1::JOB_STATE_RUNNING);
  // Waiters can miss intermediate versions, but a render that runs on shows one phase after another.
  EXPECT_GE(phases.size(), 3u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_GT(fractions.back(), 0.0);
  EXPECT_LT(fractions.back(), 1.0);
  for (const std::string& phase : phases) {
    EXPECT_TRUE(phase == "load" || phase == "build" || phase == "trace" || phase == "shade" || phase == "write")
        << phase;
  }
  backend.cancel_job(id);
  const v1::Job cancelled = wait_until_final(backend, id);
  ASSERT_EQ(cancelled.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(cancelled.progress().phase(), "done");
  // A final job never changes: the wait times out and hands back the same version.
  const uint64_t version = backend.wait_for_change(id, 0, std::chrono::milliseconds(0)).version;
  EXPECT_EQ(backend.wait_for_change(id, version, std::chrono::milliseconds(50)).version, version);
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
  const std::string queued = backend.submit_job(tiny_job()).job.id();  // behind it on the only worker
  const ApiError error = api_error_of([&] { backend.output_file(queued, v1::OUTPUT_KIND_EXR); });
  EXPECT_EQ(error.code(), ErrorCode::not_ready);
  EXPECT_NE(std::string(error.what()).find("queued"), std::string::npos) << error.what();
  EXPECT_EQ(api_error_of([&] { backend.statistics(queued); }).code(), ErrorCode::not_ready);
  ASSERT_EQ(wait_until_tracing(backend, running).state(), v1::JOB_STATE_RUNNING);
  const ApiError while_running = api_error_of([&] { backend.output_file(running, v1::OUTPUT_KIND_PREVIEW_PNG); });
  EXPECT_EQ(while_running.code(), ErrorCode::not_ready);
  EXPECT_NE(std::string(while_running.what()).find("running"), std::string::npos) << while_running.what();
  EXPECT_EQ(backend.cancel_job(queued).state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(backend.cancel_job(running).state(), v1::JOB_STATE_CANCELLING);
}

TEST(BackendJobs, FullQueueIsRefusedWithRetryAfter) {
  TemporaryFolder data;
  ServiceConfig config = test_config(data.path());
  config.limits.max_queued_jobs = 2;
  Backend backend(config);
  const std::string running = backend.submit_job(long_job()).job.id();
  ASSERT_EQ(wait_until_tracing(backend, running).state(), v1::JOB_STATE_RUNNING);  // out of the queue, in the worker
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
  const std::string queued = backend.submit_job(tiny_job()).job.id();  // behind it on the only worker
  const v1::Job cancelled = backend.cancel_job(queued);
  EXPECT_EQ(cancelled.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(states_of(cancelled), (std::vector{v1::JOB_STATE_QUEUED, v1::JOB_STATE_CANCELLED}));
  EXPECT_EQ(last_change(cancelled).reason(), "cancelled by the client while queued");
  EXPECT_EQ(cancelled.progress().phase(), "done");
  EXPECT_EQ(cancelled.attempts(), 0u);
  EXPECT_EQ(backend.get_job(queued).SerializeAsString(), cancelled.SerializeAsString());
  const ApiError again = api_error_of([&] { backend.cancel_job(queued); });
  EXPECT_EQ(again.code(), ErrorCode::conflict);
  EXPECT_NE(std::string(again.what()).find("cancelled"), std::string::npos) << again.what();
  backend.cancel_job(running);
  // It never runs: the worker, once free, finds nothing of it to do.
  EXPECT_EQ(wait_until_final(backend, backend.submit_job(tiny_job()).job.id()).state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(backend.get_job(queued).SerializeAsString(), cancelled.SerializeAsString());
  EXPECT_EQ(metric_value(backend.metrics_text(), "dacrt_jobs_finished_total{state=\"cancelled\"}"), 2.0);
}

TEST(BackendJobs, CancelRunningJobAnswersCancellingAtOnceThenItBecomesCancelled) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string id = backend.submit_job(long_job()).job.id();
  ASSERT_EQ(wait_until_tracing(backend, id).state(), v1::JOB_STATE_RUNNING);
  // The answer does not wait for the render: the request is recorded, and the worker does the rest.
  const v1::Job answer = backend.cancel_job(id);
  EXPECT_EQ(answer.state(), v1::JOB_STATE_CANCELLING);
  EXPECT_EQ(last_change(answer).state(), v1::JOB_STATE_CANCELLING);
  EXPECT_EQ(last_change(answer).reason(), "cancel requested by the client");
  EXPECT_EQ(api_error_of([&] { backend.output_file(id, v1::OUTPUT_KIND_EXR); }).code(), ErrorCode::not_ready);

  const v1::Job job = wait_until_final(backend, id);
  ASSERT_EQ(job.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(states_of(job), (std::vector{v1::JOB_STATE_QUEUED, v1::JOB_STATE_RUNNING, v1::JOB_STATE_CANCELLING,
                                         v1::JOB_STATE_CANCELLED}));
  EXPECT_EQ(last_change(job).reason(), "cancelled by the client");
  EXPECT_EQ(job.progress().phase(), "done");
  EXPECT_EQ(job.attempts(), 1u);
  EXPECT_TRUE(job.error().empty()) << job.error();
  EXPECT_EQ(api_error_of([&] { backend.output_file(id, v1::OUTPUT_KIND_EXR); }).code(), ErrorCode::not_ready);
  EXPECT_EQ(api_error_of([&] { backend.cancel_job(id); }).code(), ErrorCode::conflict);
  // No output of the stopped render is left behind, and the worker takes the next job.
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(data.path()) / "jobs" / id / "image.exr"));
  EXPECT_EQ(wait_until_final(backend, backend.submit_job(tiny_job()).job.id()).state(), v1::JOB_STATE_SUCCEEDED);
  const std::string metrics = backend.metrics_text();
  EXPECT_EQ(metric_value(metrics, "dacrt_jobs_finished_total{state=\"cancelled\"}"), 1.0);  // once, not twice
  EXPECT_EQ(metric_value(metrics, "dacrt_jobs{state=\"cancelled\"}"), 1.0);
  EXPECT_EQ(metric_value(metrics, "dacrt_jobs{state=\"cancelling\"}"), 0.0);
}

// A job whose worker is held in its scene load (StalledScene) stays CANCELLING for as long as the test needs.
TEST(BackendJobs, CancellingJobIsDurableRefusesOutputsAndASecondCancelChangesNothing) {
  TemporaryFolder data;
  ServiceConfig config = uncached_test_config(data.path());
  Backend backend(config);
  StalledScene scene(backend, data.path());
  const std::string id = backend.submit_job(tiny_job(scene.id())).job.id();
  ASSERT_EQ(wait_until_dequeued(backend, id).state(), v1::JOB_STATE_RUNNING);

  const v1::Job cancelling = backend.cancel_job(id);
  ASSERT_EQ(cancelling.state(), v1::JOB_STATE_CANCELLING);
  EXPECT_EQ(last_change(cancelling).reason(), "cancel requested by the client");
  // On disk before the answer: a crash now would leave this record (BackendRestart shows what a start makes of it).
  const std::string record = read_file_bytes(data.path() + "/jobs/" + id + "/job.json");
  EXPECT_NE(record.find("JOB_STATE_CANCELLING"), std::string::npos) << record;
  EXPECT_NE(record.find("cancel requested by the client"), std::string::npos) << record;

  // Again: the same job, no new history entry, no new version.
  const uint64_t version = backend.wait_for_change(id, 0, std::chrono::milliseconds(0)).version;
  const v1::Job again = backend.cancel_job(id);
  EXPECT_EQ(again.SerializeAsString(), cancelling.SerializeAsString());
  EXPECT_EQ(backend.wait_for_change(id, 0, std::chrono::milliseconds(0)).version, version);

  // Not final: its outputs are refused as a running job's, its scene is in use, it is listed by its state.
  for (const v1::OutputKind kind : {v1::OUTPUT_KIND_EXR, v1::OUTPUT_KIND_PREVIEW_PNG, v1::OUTPUT_KIND_STATS_JSON}) {
    const ApiError error = api_error_of([&] { backend.output_file(id, kind); });
    EXPECT_EQ(error.code(), ErrorCode::not_ready);
    EXPECT_NE(std::string(error.what()).find("cancelling"), std::string::npos) << error.what();
  }
  EXPECT_EQ(api_error_of([&] { backend.statistics(id); }).code(), ErrorCode::not_ready);
  EXPECT_EQ(api_error_of([&] { backend.delete_scene(scene.id()); }).code(), ErrorCode::conflict);
  const std::vector<v1::Job> listed = backend.list_jobs(v1::JOB_STATE_CANCELLING);
  ASSERT_EQ(listed.size(), 1u);
  EXPECT_EQ(listed[0].id(), id);
  EXPECT_TRUE(backend.list_jobs(v1::JOB_STATE_RUNNING).empty());
  std::string metrics = backend.metrics_text();
  EXPECT_EQ(metric_value(metrics, "dacrt_jobs{state=\"cancelling\"}"), 1.0);
  EXPECT_EQ(metric_value(metrics, "dacrt_jobs_finished_total{state=\"cancelled\"}"), 0.0);

  // The worker goes on; its load fails, but the client's request wins: CANCELLED, not FAILED.
  scene.release();
  const v1::Job job = wait_until_final(backend, id);
  ASSERT_EQ(job.state(), v1::JOB_STATE_CANCELLED) << job.error();
  EXPECT_EQ(states_of(job), (std::vector{v1::JOB_STATE_QUEUED, v1::JOB_STATE_RUNNING, v1::JOB_STATE_CANCELLING,
                                         v1::JOB_STATE_CANCELLED}));
  EXPECT_EQ(last_change(job).reason(), "cancelled by the client");
  EXPECT_TRUE(job.error().empty()) << job.error();
  metrics = backend.metrics_text();
  EXPECT_EQ(metric_value(metrics, "dacrt_jobs{state=\"cancelling\"}"), 0.0);
  EXPECT_EQ(metric_value(metrics, "dacrt_jobs_finished_total{state=\"cancelled\"}"), 1.0);
  EXPECT_EQ(metric_value(metrics, "dacrt_jobs_finished_total{state=\"failed\"}"), 0.0);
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
