// Secondary rays never hit the triangle they leave, with the DACRT kernels, where the triangle is much larger than
// the hit point's own coordinates: conference.glb's floor (y = -1.57, x and z up to 1653) made afra hit it again at
// t ~ 0 on 7 % of the mirror rays, because Wächter-Binder's offset (256 ulps of p's coordinates: 3e-5 in y) is
// smaller than the watertight test's rounding of t, which scales with the vertices (~1e-4).

#include <gtest/gtest.h>

#include "rays/ray_generation.h"
#include "support/test_scenes.h"

namespace dacrt::testing {
namespace {

TEST(SecondaryRayOrigins, NeverHitTheHugeFloorTheyLeave) {
  TriangleMesh mesh;
  const float y = -1.57216f, x0 = -946.888f, x1 = 1653.25f, z0 = -1016.1f, z1 = 668.489f;
  mesh.add_triangle({x0, y, z0}, {x0, y, z1}, {x1, y, z0});
  mesh.add_triangle({x0, y, z1}, {x1, y, z1}, {x1, y, z0});
  mesh.add_triangle({x0, 650.f, z0}, {x1, 650.f, z0}, {x0, 650.f, z1});  // a ceiling, so that rays hit something
  mesh.add_triangle({x1, 650.f, z0}, {x1, 650.f, z1}, {x0, 650.f, z1});
  const RayStream camera = camera_rays({-400, 330, -100}, {1500, -200, -100}, 200, 100, 65.f);
  const HitStream primary = trace_with("naive", mesh, camera);
  for (const bool mirror : {true, false}) {
    std::vector<uint32_t> parent;
    const RayStream rays = mirror ? make_mirror_rays(camera, primary, mesh, &parent)
                                  : make_diffuse_rays(camera, primary, mesh, 3, &parent);
    ASSERT_GT(rays.size(), camera.size() / 2);
    for (const std::string method : {"naive", "afra", "ours"}) {
      const HitStream hits = trace_with(method, mesh, rays);
      size_t self_hits = 0;
      for (size_t k = 0; k < rays.size(); ++k) self_hits += hits.prim[k] == primary.prim[parent[k]];
      EXPECT_EQ(self_hits, 0u) << method << (mirror ? " mirror" : " diffuse") << " rays of " << rays.size();
    }
  }
}

}  // namespace
}  // namespace dacrt::testing
