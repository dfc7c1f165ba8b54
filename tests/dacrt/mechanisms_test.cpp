// The three mechanisms of `ours` do what their papers say, visibly in the statistics, while `afra` never
// samples: the two methods differ in these decisions only.

#include <gtest/gtest.h>

#include "support/test_scenes.h"

namespace dacrt::testing {
namespace {

struct Traced {
  TraceStats stats;
  HitStream hits;
};

Traced trace(const std::string& method, const DacrtConfig& config, bool keep, const TriangleMesh& mesh,
             const RayStream& rays) {
  TracerOptions options;
  options.dacrt = config;
  Traced t;
  t.hits = trace_with(method, mesh, rays, options, keep, &t.stats);
  return t;
}

class Mechanisms : public ::testing::Test {
 protected:
  TriangleMesh mesh = closed_shapes_scene(3, 30);
  RayStream rays = camera_rays({0.2f, 0.3f, 3.5f}, {0, 0, 0}, 256, 256);
};

TEST_F(Mechanisms, AfraNeverSamplesNorSkips) {
  const Traced afra = trace("afra", DacrtConfig::afra(), false, mesh, rays);
  EXPECT_EQ(afra.stats.sampled_nodes, 0u);
  EXPECT_EQ(afra.stats.sampled_rays, 0u);
  EXPECT_EQ(afra.stats.skipped_filterings, 0u);
  EXPECT_GT(afra.stats.nodes, 100u);
}

TEST_F(Mechanisms, OursSamplesHundredRaysPerLargeNode) {
  const Traced ours = trace("ours", DacrtConfig::ours(), false, mesh, rays);
  EXPECT_GT(ours.stats.sampled_nodes, 0u);
  EXPECT_EQ(ours.stats.sampled_rays, 100u * ours.stats.sampled_nodes);
  EXPECT_GT(ours.stats.skipped_filterings, 0u);
  EXPECT_GT(ours.stats.sample_box_tests, 0u);
  EXPECT_LE(ours.stats.sample_box_tests, ours.stats.ray_box_tests);
}

TEST_F(Mechanisms, SkippingOffMeansNoSkippedFilterings) {
  DacrtConfig config = DacrtConfig::ours();
  config.skip_filtering = false;
  const Traced t = trace("ours", config, true, mesh, rays);
  EXPECT_EQ(t.stats.skipped_filterings, 0u);
  EXPECT_GT(t.stats.sampled_nodes, 0u);
}

TEST_F(Mechanisms, ThresholdOneNeverSkipsThresholdZeroSkipsWhereverAnySampleHits) {
  DacrtConfig never = DacrtConfig::ours();
  never.skip_alpha_threshold = 1.f;
  EXPECT_EQ(trace("ours", never, true, mesh, rays).stats.skipped_filterings, 0u);
  DacrtConfig always = DacrtConfig::ours();
  always.skip_alpha_threshold = 0.f;
  const Traced a = trace("ours", always, true, mesh, rays);
  EXPECT_GT(a.stats.skipped_filterings, trace("ours", DacrtConfig::ours(), true, mesh, rays).stats.skipped_filterings);
}

TEST_F(Mechanisms, EachMechanismAloneChangesTheWorkNotTheHits) {
  const Traced afra = trace("afra", DacrtConfig::afra(), false, mesh, rays);
  const char* names[] = {"split cost", "traversal order", "filter skipping"};
  for (int m = 0; m < 3; ++m) {
    DacrtConfig only = DacrtConfig::afra();
    only.ray_sampled_split_cost = m == 0;
    only.sampled_traversal_order = m == 1;
    only.skip_filtering = m == 2;
    const Traced t = trace("ours", only, true, mesh, rays);
    EXPECT_EQ(compare_hits(afra.hits, t.hits).mismatches, 0u) << names[m];
    EXPECT_NE(t.stats.ray_box_tests, afra.stats.ray_box_tests) << names[m] << " changed nothing";
  }
}

TEST_F(Mechanisms, StatisticsAreDeterministic) {
  const Traced a = trace("ours", DacrtConfig::ours(), false, mesh, rays);
  const Traced b = trace("ours", DacrtConfig::ours(), false, mesh, rays);
  EXPECT_EQ(a.stats.ray_box_tests, b.stats.ray_box_tests);
  EXPECT_EQ(a.stats.ray_triangle_tests, b.stats.ray_triangle_tests);
  EXPECT_EQ(a.stats.nodes, b.stats.nodes);
  EXPECT_EQ(a.stats.skipped_filterings, b.stats.skipped_filterings);
}

}  // namespace
}  // namespace dacrt::testing
