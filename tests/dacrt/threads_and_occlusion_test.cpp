// Threads change nothing in the answers; occlusion agrees with closest hit for every method.

#include <gtest/gtest.h>

#include "support/test_scenes.h"

namespace dacrt::testing {
namespace {

TEST(Threads, SingleAndMultiThreadedResultsAreIdentical) {
  const TriangleMesh mesh = open_room_scene(9);
  const RayStream rays = random_rays(4, 150000, mesh.bounds());
  for (const std::string method : {"afra", "ours", "naive"}) {
    const HitStream one = trace_with(method, mesh, rays, {});
    for (int threads : {2, 3}) {
      TracerOptions options;
      options.threads = threads;
      const HitStream many = trace_with(method, mesh, rays, options);
      EXPECT_EQ(one.prim, many.prim) << method << " with " << threads << " threads";
      EXPECT_EQ(one.t, many.t) << method << " with " << threads << " threads";
    }
  }
}

TEST(Occlusion, AgreesWithClosestHitForEveryMethod) {
  const TriangleMesh mesh = closed_shapes_scene(21, 20);
  RayStream rays = random_rays(8, 60000, mesh.bounds());
  // Finite segments, as shadow rays have: some end before the first hit, some after.
  for (size_t i = 0; i < rays.size(); ++i) rays.tmax[i] = 0.05f + float(i % 17) * 0.1f;
  const HitStream expected = trace_with("naive", mesh, rays, {});
  size_t occluded_count = 0;
  for (const std::string& method : tracer_names()) {
    for (int threads : {1, 2}) {
      TracerOptions options;
      options.threads = threads;
      auto tracer = make_tracer(method, options);
      tracer->set_scene(mesh);
      OcclusionStream occluded;
      tracer->trace_any(rays, occluded);
      ASSERT_EQ(occluded.size(), rays.size());
      size_t disagreements = 0;
      occluded_count = 0;
      for (size_t i = 0; i < rays.size(); ++i) {
        disagreements += (occluded[i] != 0) != expected.hit(i);
        occluded_count += occluded[i] != 0;
      }
      // Embree's triangle test is not the watertight one: allow a handful of rays at edges to differ.
      const size_t allowed = method == "embree" ? rays.size() / 2000 : 0;
      EXPECT_LE(disagreements, allowed) << method << " threads " << threads;
    }
  }
  EXPECT_GT(occluded_count, rays.size() / 10);
  EXPECT_LT(occluded_count, rays.size() * 9 / 10);
}

}  // namespace
}  // namespace dacrt::testing
