// TracerOptions::profile (engine/trace/trace_profile.h, dacrt-bench --profile): profiling changes no hit and no
// counter, and its per-phase work counts add up to the trace's own statistics, for both methods and both filters.

#include <gtest/gtest.h>

#include "support/test_scenes.h"

namespace dacrt::testing {
namespace {

struct Case {
  std::string method;
  DacrtConfig config;
};

class TraceProfileTest : public ::testing::Test {
 protected:
  TriangleMesh mesh = closed_shapes_scene(5, 30);
  RayStream rays = camera_rays({0.2f, 0.3f, 3.5f}, {0, 0, 0}, 192, 192);
};

TEST_F(TraceProfileTest, CountsAddUpToTheStatisticsAndChangeNothing) {
  const Case cases[] = {{"afra", DacrtConfig::afra()},
                        {"ours", DacrtConfig::ours()},
                        {"afra", DacrtConfig::afra().as_published()},  // the two-pass filter's two phases
                        {"ours", DacrtConfig::ours().as_published()}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.method + (c.config.one_pass_filter ? "" : " as published"));
    TracerOptions plain;
    plain.dacrt = c.config;
    TracerOptions profiled = plain;
    profiled.profile = true;
    TraceStats off, on;
    const HitStream hits_off = trace_with(c.method, mesh, rays, plain, true, &off);
    const HitStream hits_on = trace_with(c.method, mesh, rays, profiled, true, &on);
    ASSERT_EQ(off.profile, nullptr);
    ASSERT_NE(on.profile, nullptr);
    EXPECT_EQ(compare_hits(hits_off, hits_on).mismatches, 0u);
    EXPECT_EQ(on.ray_box_tests, off.ray_box_tests);
    EXPECT_EQ(on.ray_swaps, off.ray_swaps);
    EXPECT_EQ(on.nodes, off.nodes);

    const TraceProfile& p = *on.profile;
    EXPECT_GT(p.cycles_per_ms, 0.0);
    const PhaseCounter classification = p.total(TracePhase::classification), partition = p.total(TracePhase::partition);
    const PhaseCounter fused = p.total(TracePhase::fused_filter), leaves = p.total(TracePhase::leaves);
    const PhaseCounter sampling = p.total(TracePhase::sampling), binning = p.total(TracePhase::binning);
    // Every filtered ray is one box test; the rest of the box tests are the sampled candidate tests.
    EXPECT_EQ(classification.items + fused.items, on.ray_box_tests - on.sample_box_tests);
    EXPECT_EQ(sampling.items, on.sample_box_tests);
    EXPECT_EQ(partition.swaps + fused.swaps, on.ray_swaps);
    EXPECT_EQ(leaves.items, on.ray_triangle_tests);
    EXPECT_EQ(leaves.calls, on.leaves);
    EXPECT_EQ(binning.calls + leaves.calls, on.nodes);  // each inner node bins once, each leaf is a leaf
    if (!c.config.one_pass_filter) {
      EXPECT_EQ(fused.calls, 0u);
      EXPECT_EQ(classification.calls, partition.calls);
    }
    if (c.method == "afra") {
      EXPECT_EQ(sampling.calls, 0u);
      EXPECT_EQ(p.sampled_splits, 0u);
    } else {
      EXPECT_EQ(sampling.calls, on.sampled_nodes);
      EXPECT_EQ(p.sampled_splits, on.sampled_nodes);
      EXPECT_EQ(p.sampled_orders, on.sampled_nodes);
      EXPECT_EQ(p.skips, on.skipped_filterings);
      uint64_t alphas = 0;
      for (uint64_t n : p.alpha_histogram) alphas += n;
      EXPECT_EQ(alphas, 2 * on.sampled_nodes);  // both children of every sampled node
      EXPECT_LE(p.splits_unlike_sah, p.sampled_splits);
      EXPECT_GE(p.predicted_tests_saved, 0.0);  // the sampled choice is the cheapest by its own cost
    }
    // Depth bands: the root's filter is at depth 0.
    EXPECT_GT(p.phases[int(fused.calls ? TracePhase::fused_filter : TracePhase::classification)][0].calls, 0u);
  }
}

// --profile-choices: the SAH's alternative is traced on copies, so the trace itself (hits, counters) is the same,
// and the chosen side's measured work is part of the trace's own.
TEST_F(TraceProfileTest, SplitChoicesAreMeasuredOnCopiesAndLeaveTheTraceAlone) {
  TracerOptions plain;
  plain.dacrt = DacrtConfig::ours();
  plain.dacrt.sampling_min_rays = 200;  // sampled decisions deep enough in this small scene to differ from SAH
  plain.dacrt.sampling_expected_saving = 0.f;
  TracerOptions choices = plain;
  choices.profile = choices.profile_split_choices = true;
  TraceStats off, on;
  const HitStream hits_off = trace_with("ours", mesh, rays, plain, true, &off);
  const HitStream hits_on = trace_with("ours", mesh, rays, choices, true, &on);
  EXPECT_EQ(compare_hits(hits_off, hits_on).mismatches, 0u);
  EXPECT_EQ(on.ray_box_tests, off.ray_box_tests);
  EXPECT_EQ(on.ray_swaps, off.ray_swaps);
  EXPECT_EQ(on.ray_triangle_tests, off.ray_triangle_tests);
  ASSERT_NE(on.profile, nullptr);
  const SplitChoiceCosts& c = on.profile->split_choices;
  ASSERT_GT(c.nodes, 0u) << "no sampled split differed from the SAH's: the test scene does not exercise this";
  EXPECT_LE(c.nodes, on.profile->splits_unlike_sah);
  EXPECT_LE(c.chosen.box_tests, on.ray_box_tests);
  EXPECT_LE(c.chosen.triangle_tests, on.ray_triangle_tests);
  EXPECT_GT(c.sah.box_tests, 0u);
  EXPECT_GT(c.sah.triangle_tests, 0u);

  TracerOptions afra = choices;
  afra.dacrt = DacrtConfig::afra();
  TraceStats afra_stats;
  trace_with("afra", mesh, rays, afra, true, &afra_stats);
  EXPECT_EQ(afra_stats.profile->split_choices.nodes, 0u) << "afra makes no sampled choice";
}

}  // namespace
}  // namespace dacrt::testing
