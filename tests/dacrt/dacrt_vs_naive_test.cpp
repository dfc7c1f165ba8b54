// Every DACRT method, `ours` with each mechanism switched off alone, and both methods with each variant of the
// shared recursion (two-pass filter, every child at the front, the end with fewer swaps, the papers' recursion)
// return exactly the brute-force answer (same hit/miss, same triangle, same t) on seeded scenes and three kinds of
// ray streams: about 700K distinct rays, each traced by thirteen method variants.

#include <gtest/gtest.h>

#include "support/test_scenes.h"

namespace dacrt::testing {
namespace {

struct MethodCase {
  std::string label;
  std::string method;
  DacrtConfig config;
  bool keep_mechanisms;
};

std::vector<MethodCase> method_cases() {
  DacrtConfig no_split = DacrtConfig::ours(), no_order = DacrtConfig::ours(), no_skip = DacrtConfig::ours();
  no_split.ray_sampled_split_cost = false;
  no_order.sampled_traversal_order = false;
  no_skip.skip_filtering = false;
  // Small sampling threshold too, so that the sampled decisions are exercised deep in small test scenes.
  DacrtConfig eager = DacrtConfig::ours();
  eager.sampling_min_rays = 100;
  eager.sample_count = 20;
  DacrtConfig neither = DacrtConfig::ours();
  neither.double_miss_counts_right = false;
  neither.sampling = RaySampling::random;
  // The shared recursion's variants: they change where rays move, never which rays a child receives.
  DacrtConfig afra_two_pass = DacrtConfig::afra(), ours_fewer = DacrtConfig::ours(), afra_fewer = DacrtConfig::afra();
  afra_two_pass.one_pass_filter = false;
  ours_fewer.child_placement = afra_fewer.child_placement = ChildPlacement::fewer_swaps;
  DacrtConfig afra_front = DacrtConfig::afra();
  afra_front.child_placement = ChildPlacement::front;
  return {{"afra_paper_recursion", "afra", DacrtConfig::afra().as_published(), true},
          {"ours_paper_recursion", "ours", DacrtConfig::ours().as_published(), true},
          {"afra_two_pass_filter", "afra", afra_two_pass, true},
          {"afra_children_at_the_front", "afra", afra_front, true},
          {"afra_fewer_swaps", "afra", afra_fewer, true},
          {"ours_fewer_swaps", "ours", ours_fewer, true},
          {"afra", "afra", DacrtConfig::afra(), false},
          {"ours", "ours", DacrtConfig::ours(), false},
          {"ours_without_sampled_split_cost", "ours", no_split, true},
          {"ours_without_sampled_order", "ours", no_order, true},
          {"ours_without_filter_skipping", "ours", no_skip, true},
          {"ours_eager_sampling", "ours", eager, true},
          {"ours_random_sampling_double_miss_for_neither", "ours", neither, true}};
}

struct SceneCase {
  std::string label;
  TriangleMesh mesh;
  Vec3f eye, target;
};

std::vector<SceneCase> scene_cases() {
  return {{"soup", random_triangle_soup(7, 2500, 0.08f), {0.3f, 0.2f, 3.f}, {0, 0, 0}},
          {"closed_shapes", closed_shapes_scene(11, 24), {0.1f, 0.4f, 3.5f}, {0, 0, 0}},
          {"open_room", open_room_scene(5), {-0.3f, 1.2f, -1.2f}, {0.6f, 0.7f, 3.f}}};
}

class DacrtVsNaive : public ::testing::TestWithParam<int> {};

TEST_P(DacrtVsNaive, SameHitsAsBruteForce) {
  const SceneCase scene = scene_cases()[GetParam()];
  const BBox3f bounds = scene.mesh.bounds();
  const RayStream camera = camera_rays(scene.eye, scene.target, 320, 240);
  BBox3f region = bounds;
  region.extend(scene.eye);
  const RayStream incoherent = random_rays(1000 + GetParam(), 100000, region);
  const HitStream camera_hits = trace_with("naive", scene.mesh, camera, {});
  const RayStream leaving = rays_leaving_surfaces(77, camera, camera_hits, scene.mesh);
  const std::vector<std::pair<std::string, const RayStream*>> streams = {
      {"camera", &camera}, {"incoherent", &incoherent}, {"leaving_surfaces", &leaving}};
  for (const auto& [stream_name, rays] : streams) {
    const HitStream expected = stream_name == "camera" ? camera_hits : trace_with("naive", scene.mesh, *rays, {});
    size_t hit_count = 0;
    for (size_t i = 0; i < expected.size(); ++i) hit_count += expected.hit(i);
    // The streams must be interesting: neither all hits nor all misses.
    EXPECT_GT(hit_count, expected.size() / 20) << stream_name;
    EXPECT_LT(hit_count, expected.size()) << stream_name;
    for (const MethodCase& m : method_cases()) {
      TracerOptions options;
      options.dacrt = m.config;
      TraceStats stats;
      const HitStream actual = trace_with(m.method, scene.mesh, *rays, options, m.keep_mechanisms, &stats);
      const HitComparison c = compare_hits(expected, actual);
      EXPECT_EQ(c.mismatches, 0u) << scene.label << "/" << stream_name << "/" << m.label << ": " << c.first_mismatch;
      EXPECT_EQ(c.ties, 0u) << "ties are broken by the lower triangle index, so there are none";
      EXPECT_LT(stats.ray_triangle_tests, uint64_t(rays->size()) * scene.mesh.triangle_count() / 4)
          << scene.label << "/" << stream_name << "/" << m.label << ": DACRT should cull most pairs";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, DacrtVsNaive, ::testing::Range(0, 3), [](const auto& info) {
  return scene_cases()[info.param].label;
});

}  // namespace
}  // namespace dacrt::testing
