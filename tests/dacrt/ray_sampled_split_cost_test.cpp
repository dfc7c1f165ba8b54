// Mechanism 1's choice (engine/dacrt/ray_sampled_split_cost.h): the sampled cost of eq. 2, its sampling noise,
// and the rule that leaves the SAH's split only for a saving beyond that noise.

#include <gtest/gtest.h>

#include "dacrt/ray_sampled_split_cost.h"

namespace dacrt {
namespace {

/// Two candidates of 50 + 50 triangles; candidate 0 is the SAH's choice.
struct TwoCandidates {
  SplitCandidates c;
  CandidateCounts counts[2];
  TwoCandidates(uint32_t sah_hits, uint32_t other_hits) {
    c.count = 2;
    for (int j = 0; j < 2; ++j) c.left_count[j] = c.right_count[j] = 50;
    counts[0].hits_left = counts[0].hits_right = sah_hits;
    counts[1].hits_left = counts[1].hits_right = other_hits;
  }
};

TEST(RaySampledSplitCost, IsEquationTwoWithSampledAlphas) {
  const TwoCandidates t(60, 55);
  const DacrtConfig c = DacrtConfig::ours();
  EXPECT_FLOAT_EQ(ray_sampled_split_cost(t.c, t.counts[0], 0, 100, c), 1.f + 0.6f * 50.f + 0.6f * 50.f);
  // Binomial variance of each alpha, weighted by its child's triangles: 2 * 50^2 * 0.6 * 0.4 / 100 = 12.
  EXPECT_FLOAT_EQ(ray_sampled_split_cost_variance(t.c, t.counts[0], 0, 100, c), 12.f);
  // A child no sample reaches, or one every sample reaches, has no sampling noise.
  const TwoCandidates certain(0, 100);
  EXPECT_FLOAT_EQ(ray_sampled_split_cost_variance(certain.c, certain.counts[0], 0, 100, c), 0.f);
  EXPECT_FLOAT_EQ(ray_sampled_split_cost_variance(certain.c, certain.counts[1], 1, 100, c), 0.f);
}

TEST(RaySampledSplitCost, LeavesTheSahSplitOnlyBeyondOneStandardError) {
  DacrtConfig c = DacrtConfig::ours();
  ASSERT_FLOAT_EQ(c.sampled_split_confidence, 1.f);
  // Saving 10 (61 against 51) against a standard error of sqrt(12 + 2 * 2500 * 0.5 * 0.5 / 100) = 4.9.
  const TwoCandidates clear(60, 50);
  EXPECT_EQ(chosen_ray_sampled_split(clear.c, clear.counts, 100, 1.f, 0, c), 1);
  // Saving 2 (61 against 59): within the noise, the SAH's split stays.
  const TwoCandidates noise(60, 58);
  EXPECT_EQ(chosen_ray_sampled_split(noise.c, noise.counts, 100, 1.f, 0, c), 0);
  // As published (confidence 0), the cheapest sampled cost wins however small its saving.
  c.sampled_split_confidence = 0.f;
  EXPECT_EQ(chosen_ray_sampled_split(noise.c, noise.counts, 100, 1.f, 0, c), 1);
  EXPECT_EQ(DacrtConfig::ours().as_published().sampled_split_confidence, 0.f);
  // Where the SAH's split is also the sampled cheapest, it is chosen whatever the confidence.
  const TwoCandidates agree(50, 60);
  c.sampled_split_confidence = 3.f;
  EXPECT_EQ(chosen_ray_sampled_split(agree.c, agree.counts, 100, 1.f, 0, c), 0);
}

TEST(RaySampledSplitCost, AsPublishedRestoresEquationSixsSkipThreshold) {
  EXPECT_FLOAT_EQ(DacrtConfig::ours().as_published().skip_alpha_threshold, 0.5f);
  EXPECT_FLOAT_EQ(DacrtConfig::ours().skip_alpha_threshold, 0.6f);
}

}  // namespace
}  // namespace dacrt
