// Which nodes sample (engine/dacrt/sampling_decision.h) and our variant of the sampled traversal order
// (engine/dacrt/traversal_order.h): the rules as documented, at their boundaries.

#include <gtest/gtest.h>

#include "dacrt/sampling_decision.h"
#include "dacrt/traversal_order.h"

namespace dacrt {
namespace {

TEST(SamplingDecision, FollowsTheSeedsThresholdAndThenTheCostRule) {
  DacrtConfig c = DacrtConfig::ours();
  EXPECT_FALSE(sampling_pays(999, 100000, 15, c)) << "below sampling_min_rays";
  EXPECT_TRUE(sampling_pays(1000, 100000, 15, c)) << "a large node: the seed's rule admits it, so does the cost";
  // 64 triangles, three levels above 8-triangle leaves: 0.15 * 2 n * 3 >= 2 * 100 * 15 needs n >= 3334.
  EXPECT_FALSE(sampling_pays(3333, 64, 15, c));
  EXPECT_TRUE(sampling_pays(3334, 64, 15, c));
  // Fewer candidates cost fewer sampled tests.
  EXPECT_TRUE(sampling_pays(1000, 64, 4, c));
  // The seed's rule alone, and no sampling at all for afra.
  c.sampling_expected_saving = 0.f;
  EXPECT_TRUE(sampling_pays(1000, 16, 15, c));
  EXPECT_FALSE(sampling_pays(1000000, 100000, 15, DacrtConfig::afra()));
}

TEST(SampledOrder, CountsOnlySamplesMeetingBothAndFallsBackToTheFirstRay) {
  CandidateCounts counts;
  counts.first_left = 10;  // Algorithm 2's counts would say left ...
  counts.first_right = 2;
  counts.both_left_first = 1;  // ... but of the samples that meet both, more enter the right child first
  counts.both_right_first = 3;
  EXPECT_TRUE(sampled_order_visits_left_first(counts));
  EXPECT_FALSE(order_from_samples_meeting_both(counts, +1.f));
  counts.both_left_first = counts.both_right_first = 0;  // none meets both: the first ray decides
  EXPECT_TRUE(order_from_samples_meeting_both(counts, +1.f));
  EXPECT_FALSE(order_from_samples_meeting_both(counts, -1.f));
  counts.both_left_first = counts.both_right_first = 5;  // a tie, likewise
  EXPECT_FALSE(order_from_samples_meeting_both(counts, -0.5f));
}

}  // namespace
}  // namespace dacrt
