// RenderJob.reference_job_id: a job compared with a succeeded job's image gets the error that dacrt-render
// --reference reports (engine/image/image_io.h's compare_images on the two EXRs) in its statistics and in
// stats.json; a reference that does not exist, has not succeeded or has another size is refused naming the field.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "image/image_io.h"
#include "tests/server/core/backend_fixture.h"

namespace dacrt::server::testing {
namespace {

v1::RenderJob cornell(const char* method, int spp, uint64_t seed = 1) {
  v1::RenderJob spec = tiny_job();
  spec.set_spp(spp);
  spec.set_bounces(2);
  spec.set_method(method);
  spec.set_seed(seed);
  return spec;
}

std::string exr_of(const Backend& backend, const std::string& id) {
  return backend.output_file(id, v1::OUTPUT_KIND_EXR).path.string();
}

nlohmann::json report_of(const Backend& backend, const std::string& id) {
  return nlohmann::json::parse(read_file_bytes(backend.output_file(id, v1::OUTPUT_KIND_STATS_JSON).path));
}

TEST(BackendReferenceJob, ErrorAgainstTheReferenceIsCompareImagesOfTheTwoImages) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const v1::Job reference = wait_until_final(backend, backend.submit_job(cornell("ours", 8)).job.id());
  ASSERT_EQ(reference.state(), v1::JOB_STATE_SUCCEEDED) << reference.error();

  v1::RenderJob spec = cornell("ours", 1, 7);
  spec.set_reference_job_id(reference.id());
  const v1::Job job = wait_until_final(backend, backend.submit_job(spec).job.id());
  ASSERT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << job.error();
  EXPECT_EQ(job.spec().reference_job_id(), reference.id());

  const ImageDifference expected = compare_images(read_image(exr_of(backend, job.id())),
                                                  read_image(exr_of(backend, reference.id())));
  ASSERT_GT(expected.rmse, 0.0);  // 1 spp against 8: a noisier image
  const v1::ImageDifference& error = job.statistics().vs_reference();
  EXPECT_EQ(error.job_id(), reference.id());
  EXPECT_DOUBLE_EQ(error.rmse(), expected.rmse);
  EXPECT_DOUBLE_EQ(error.relative_mse(), expected.relative_mse);
  EXPECT_DOUBLE_EQ(error.psnr_db(), expected.psnr_db);
  const nlohmann::json report = report_of(backend, job.id());
  ASSERT_TRUE(report.contains("reference")) << report.dump();
  EXPECT_DOUBLE_EQ(report["reference"]["rmse"].get<double>(), expected.rmse);
  EXPECT_DOUBLE_EQ(report["reference"]["relative_mse"].get<double>(), expected.relative_mse);
  EXPECT_DOUBLE_EQ(report["reference"]["psnr_db"].get<double>(), expected.psnr_db);

  // Without a reference: no error in the statistics, none in the report.
  EXPECT_FALSE(reference.statistics().has_vs_reference());
  EXPECT_FALSE(report_of(backend, reference.id()).contains("reference"));
}

TEST(BackendReferenceJob, AfraAgainstOursIsExact) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const v1::Job ours = wait_until_final(backend, backend.submit_job(cornell("ours", 2)).job.id());
  ASSERT_EQ(ours.state(), v1::JOB_STATE_SUCCEEDED) << ours.error();
  v1::RenderJob spec = cornell("afra", 2);
  spec.set_reference_job_id(ours.id());
  const v1::Job afra = wait_until_final(backend, backend.submit_job(spec).job.id());
  ASSERT_EQ(afra.state(), v1::JOB_STATE_SUCCEEDED) << afra.error();
  EXPECT_EQ(afra.statistics().vs_reference().rmse(), 0.0);
  EXPECT_EQ(afra.statistics().vs_reference().relative_mse(), 0.0);
  EXPECT_TRUE(std::isinf(afra.statistics().vs_reference().psnr_db()));
  EXPECT_TRUE(report_of(backend, afra.id())["reference"]["psnr_db"].is_null());  // as dacrt-render writes +inf
}

TEST(BackendReferenceJob, RefusedUnlessASucceededJobOfTheSameSize) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const v1::Job done = wait_until_final(backend, backend.submit_job(cornell("ours", 1)).job.id());
  ASSERT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED) << done.error();
  const std::string running = backend.submit_job(long_job()).job.id();

  const auto refusal = [&](const std::string& reference, int width) {
    v1::RenderJob spec = cornell("ours", 1);
    spec.set_width(width);
    spec.set_reference_job_id(reference);
    return api_error_of([&] { backend.submit_job(spec); });
  };
  for (const auto& [reference, width, words] : std::vector<std::tuple<std::string, int, std::string>>{
           {"0123456789abcdef0123456789abcdef", 32, "no job with the id"},
           {"not-a-job", 32, "is not a job id"},
           {std::string(32, 'A'), 32, "is not a job id"},
           {running, 32, "a reference must have succeeded"},
           {done.id(), 33, "is 32x32, this job 33x32; a reference must have the same size"},
       }) {
    const ApiError error = refusal(reference, width);
    EXPECT_EQ(error.code(), ErrorCode::invalid_argument) << reference;
    EXPECT_EQ(error.field(), "referenceJobId") << reference;
    EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    EXPECT_EQ(std::string(error.what()).rfind("referenceJobId: ", 0), 0u) << error.what();
  }
  backend.cancel_job(running);
}

TEST(BackendReferenceJob, AReferenceDeletedBeforeTheRenderFailsTheJobNamingTheField) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const v1::Job reference = wait_until_final(backend, backend.submit_job(cornell("ours", 1)).job.id());
  ASSERT_EQ(reference.state(), v1::JOB_STATE_SUCCEEDED) << reference.error();
  // Queued behind a job that holds the one worker, so that the reference can go before this job starts.
  const std::string blocker = backend.submit_job(long_job()).job.id();
  wait_until_dequeued(backend, blocker);
  v1::RenderJob spec = cornell("ours", 1);
  spec.set_reference_job_id(reference.id());
  const std::string id = backend.submit_job(spec).job.id();
  backend.delete_job(reference.id());
  backend.cancel_job(blocker);
  const v1::Job job = wait_until_final(backend, id);
  EXPECT_EQ(job.state(), v1::JOB_STATE_FAILED);
  EXPECT_NE(job.error().find("referenceJobId: the image of the reference job " + reference.id()), std::string::npos)
      << job.error();
}

}  // namespace
}  // namespace dacrt::server::testing
