// EmbreeOptions::refit (Embree's dynamic scene, refitted when only the vertices move): after every update of a
// mesh moved by hand, its hits are the hits of a BVH built anew for that mesh, on every Embree ISA.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "embree_ref/embree_tracer.h"
#include "support/embree_isa.h"
#include "support/test_scenes.h"

namespace dacrt {
namespace {

using testing::EmbreeDistanceEq;

/// `mesh` deformed as an animation would at step k: a twist about y growing with height, a bend and a shift, so
/// that every triangle moves by a different amount and the first BVH's boxes no longer fit.
TriangleMesh moved(const TriangleMesh& mesh, int k) {
  TriangleMesh out = mesh;
  const float s = 0.15f * float(k);
  for (Vec3f& p : out.positions) {
    const float angle = s * (p.y + 1.f);
    const float c = std::cos(angle), n = std::sin(angle);
    p = {c * p.x + n * p.z + 0.1f * s, p.y + 0.05f * s * p.x * p.x, -n * p.x + c * p.z};
  }
  return out;
}

class EmbreeRefitIsa : public testing::EmbreeIsaTest {
 protected:
  std::unique_ptr<EmbreeTracer> tracer(bool refit) {
    EmbreeOptions options = embree_options();
    options.refit = refit;
    return std::make_unique<EmbreeTracer>(TracerOptions{}, options);
  }
};

/// Every ray: the same triangle at Embree's distance tolerance, or (a tie) another triangle at that distance.
void expect_same_hits(const RayStream& rays, const HitStream& rebuilt, const HitStream& refitted, int step) {
  ASSERT_EQ(rebuilt.size(), refitted.size());
  size_t hits = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(rebuilt.hit(i), refitted.hit(i)) << "ray " << i << ", step " << step;
    if (!rebuilt.hit(i)) continue;
    ++hits;
    EXPECT_PRED_FORMAT2(EmbreeDistanceEq, refitted.t[i], rebuilt.t[i]) << "ray " << i << ", step " << step;
  }
  EXPECT_GT(hits, rays.size() / 10) << "enough rays should hit to mean something, step " << step;
}

TEST_P(EmbreeRefitIsa, HitsEqualARebuildAfterEveryUpdate) {
  const TriangleMesh base = testing::closed_shapes_scene(7, 24);
  const RayStream camera = testing::camera_rays({0.3f, 0.4f, 3.5f}, {0, 0, 0}, 64, 64);
  const RayStream random = testing::random_rays(11, 4096, BBox3f{{-1, -1, -1}, {1, 1, 1}});
  auto refit = tracer(true);
  EXPECT_EQ(refit->name(), "embree-refit");
  for (int step = 0; step <= 5; ++step) {
    const TriangleMesh mesh = moved(base, step);
    refit->set_scene(mesh);  // step 0 builds the dynamic scene, every later step refits it
    auto rebuilt = tracer(false);
    rebuilt->set_scene(mesh);
    for (const RayStream* rays : {&camera, &random}) {
      HitStream a, b;
      rebuilt->trace_closest(*rays, a);
      refit->trace_closest(*rays, b);
      expect_same_hits(*rays, a, b, step);
      OcclusionStream occluded_a, occluded_b;
      rebuilt->trace_any(*rays, occluded_a);
      refit->trace_any(*rays, occluded_b);
      EXPECT_EQ(occluded_a, occluded_b) << "step " << step;
    }
  }
}

TEST_P(EmbreeRefitIsa, AnotherTopologyIsBuiltAnew) {
  auto refit = tracer(true);
  refit->set_scene(testing::closed_shapes_scene(3, 10));
  const TriangleMesh other = testing::open_room_scene(5);  // other triangles: no refit can serve it
  refit->set_scene(other);
  auto rebuilt = tracer(false);
  rebuilt->set_scene(other);
  const RayStream rays = testing::random_rays(2, 4096, BBox3f{{-1, -1, -1}, {1, 1, 1}});
  HitStream a, b;
  rebuilt->trace_closest(rays, a);
  refit->trace_closest(rays, b);
  for (size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(a.hit(i), b.hit(i)) << "ray " << i;
    if (a.hit(i)) {
      EXPECT_PRED_FORMAT2(EmbreeDistanceEq, b.t[i], a.t[i]) << "ray " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryIsa, EmbreeRefitIsa, ::testing::ValuesIn(kAllCpuIsas), testing::embree_isa_name);

}  // namespace
}  // namespace dacrt
