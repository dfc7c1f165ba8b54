// DACRT against the reference users would otherwise pick: Embree 3 on the same streams. Embree's triangle test
// differs from the watertight one, so per ray hit/miss must match and t agree to 1e-5 relative, except for a
// small number of rays at shared edges; where surfaces coincide or cross (the procedural scenes have both),
// the triangle may differ at the same t.

#include <gtest/gtest.h>

#include <cmath>

#include "embree_ref/embree_tracer.h"
#include "scene/camera_pose.h"
#include "scene/gltf_render_scene_loader.h"
#include "scene/procedural_scenes.h"
#include "scene/scene_source.h"
#include "support/embree_isa.h"
#include "support/test_scenes.h"

namespace dacrt::testing {
namespace {

struct Agreement {
  size_t rays = 0, hits = 0, different = 0, other_triangle_same_t = 0;
};

Agreement agree(const HitStream& a, const HitStream& b) {
  Agreement r;
  r.rays = a.size();
  for (size_t i = 0; i < a.size(); ++i) {
    r.hits += a.hit(i);
    const bool same_t = std::fabs(a.t[i] - b.t[i]) <= 1e-5f * std::fmax(1.f, std::fabs(a.t[i]));
    const bool same = a.hit(i) == b.hit(i) && (!a.hit(i) || same_t);
    r.different += !same;
    r.other_triangle_same_t += same && a.prim[i] != b.prim[i];
  }
  return r;
}

/// Once per Embree ISA (support/embree_isa.h): the agreement must hold for whichever kernels a user's CPU runs.
class DacrtVsEmbree : public EmbreeIsaTest {
 protected:
  void expect_agreement(const TriangleMesh& mesh, const RayStream& rays, const std::string& label) const;
};

void DacrtVsEmbree::expect_agreement(const TriangleMesh& mesh, const RayStream& rays, const std::string& label) const {
  EmbreeTracer embree(TracerOptions{}, embree_options());
  embree.set_scene(mesh);
  HitStream reference;
  embree.trace_closest(rays, reference);
  for (const std::string method : {"afra", "ours"}) {
    const Agreement a = agree(reference, trace_with(method, mesh, rays, {}));
    EXPECT_GT(a.hits, a.rays / 10) << label;
    EXPECT_LE(a.different, a.rays / 5000 + 2) << label << "/" << method << ": " << a.different << " of " << a.rays;
    EXPECT_LE(a.other_triangle_same_t, a.rays / 500) << label << "/" << method;
  }
}

TEST_P(DacrtVsEmbree, ProceduralHallCameraAndRandomRays) {
  const LoadedScene hall = make_procedural_scene("hall");
  const RayStream camera = camera_rays(hall.camera.eye, hall.camera.target, 320, 240, hall.camera.vertical_fov_degrees);
  expect_agreement(hall.mesh, camera, "hall camera");
  expect_agreement(hall.mesh, random_rays(2, 100000, hall.mesh.bounds()), "hall random");
}

TEST_P(DacrtVsEmbree, ScannedBunny) {
  const std::string dir = shared_scenes_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/scenes is absent: the scanned bunny test is skipped";
  const LoadedScene bunny = load_scene(dir + "/bunny.glb");
  const RayStream camera = camera_rays(bunny.camera.eye, bunny.camera.target, 320, 240, bunny.camera.vertical_fov_degrees);
  expect_agreement(bunny.mesh, camera, "bunny camera");
}

// The skinned, animated figure posed at three times of its walk (scene/gltf_animation.h, gltf_skins.h): every
// frame is a new mesh that DACRT traces with no structure to rebuild, and its hits are Embree's; afra and ours
// give the same hits bit for bit.
TEST_P(DacrtVsEmbree, AnimatedBrainStemOnEveryFrame) {
  const std::string dir = shared_scenes_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/scenes is absent: the animated figure test is skipped";
  for (const double t : {0.0, 0.5, 1.25}) {
    RenderSceneOptions options;
    options.animation_time = t;
    const RenderScene frame = load_render_scene(dir + "/animated/BrainStem/BrainStem.gltf", options);
    const CameraPose camera = frame_bounds(frame.mesh.bounds());
    // The framing camera zoomed in 2.5 x: the thin figure then covers a good share of the image.
    const RayStream rays = camera_rays(camera.eye, camera.target, 160, 120, camera.vertical_fov_degrees / 2.5f);
    expect_agreement(frame.mesh, rays, "BrainStem at t = " + std::to_string(t));
    const HitStream afra = trace_with("afra", frame.mesh, rays, {}), ours = trace_with("ours", frame.mesh, rays, {});
    for (size_t i = 0; i < rays.size(); ++i) {
      ASSERT_EQ(afra.prim[i], ours.prim[i]) << "ray " << i << " at t = " << t;
      ASSERT_EQ(afra.t[i], ours.t[i]) << "ray " << i << " at t = " << t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryIsa, DacrtVsEmbree, ::testing::ValuesIn(kAllCpuIsas), embree_isa_name);

}  // namespace
}  // namespace dacrt::testing
