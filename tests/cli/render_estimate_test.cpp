// The estimate dacrt-render prints before a long render: which jobs get a probe, the probe's shape, and how its
// measured times scale to the job.

#include <gtest/gtest.h>

#include <cmath>

#include "cli/render_estimate.h"

namespace dacrt::cli {
namespace {

TEST(RenderEstimate, SmallJobsGetNoProbe) {
  RenderSettings job;  // 512 x 512 x 16: 4 M samples
  EXPECT_FALSE(estimate_probe_settings(job).has_value());
  job.width = job.height = 4096;
  job.spp = 1;  // exactly 2^24
  EXPECT_FALSE(estimate_probe_settings(job).has_value());
  job.spp = 2;
  EXPECT_TRUE(estimate_probe_settings(job).has_value());
}

TEST(RenderEstimate, TheProbeKeepsTheFramingAtOneSampleAndAboutKProbeSamplesPixels) {
  RenderSettings job;
  job.width = 8192;
  job.height = 2048;
  job.spp = 64;
  job.bounces = 7;
  job.method = "afra";
  job.aovs = true;
  CameraPose pose;
  pose.eye = {1, 2, 3};
  job.camera_pose = pose;
  const std::optional<RenderSettings> probe = estimate_probe_settings(job);
  ASSERT_TRUE(probe.has_value());
  EXPECT_EQ(probe->spp, 1);
  EXPECT_EQ(probe->width, 4 * probe->height) << "the aspect ratio, and so the framing, is kept";
  EXPECT_NEAR(double(job_samples(*probe)), double(kProbeSamples), 0.02 * double(kProbeSamples));
  EXPECT_EQ(probe->bounces, 7);
  EXPECT_EQ(probe->method, "afra");
  EXPECT_FALSE(probe->aovs) << "the probe's image is thrown away";
  ASSERT_TRUE(probe->camera_pose.has_value());
  EXPECT_EQ(probe->camera_pose->eye.y, 2.f);
}

TEST(RenderEstimate, TheLineThroughTwoProbesCountsTheFixedCostOnce) {
  // 0.5 s fixed (build, overheads) + 1 s per 65536 samples.
  const ProbeTime small{65536, 1.5}, large{4 * 65536, 4.5};
  EXPECT_DOUBLE_EQ(estimated_seconds(small, large, 65536), 1.5);
  EXPECT_DOUBLE_EQ(estimated_seconds(small, large, 100 * 65536), 0.5 + 100.0);
  // Noise that makes the larger probe no slower: its own rate, never a negative or falling line.
  EXPECT_DOUBLE_EQ(estimated_seconds({65536, 2.0}, {4 * 65536, 2.0}, 40 * 65536), 20.0);
}

TEST(RenderEstimate, TheLargerProbeHasAboutFourTimesTheSamples) {
  RenderSettings job;
  job.width = job.height = 4096;
  job.spp = 8;
  const RenderSettings small = *estimate_probe_settings(job), large = *estimate_probe_settings(job, 4 * kProbeSamples);
  EXPECT_EQ(job_samples(small), kProbeSamples);
  EXPECT_EQ(job_samples(large), 4 * kProbeSamples);
}

TEST(RenderEstimate, DurationsReadAsAPersonWouldSayThem) {
  EXPECT_EQ(duration_text(42), "42 s");
  EXPECT_EQ(duration_text(210), "3.5 min");
  EXPECT_EQ(duration_text(2.5 * 3600), "2.5 h");
  EXPECT_EQ(duration_text(10 * 86400), "10.0 days");
}

}  // namespace
}  // namespace dacrt::cli
