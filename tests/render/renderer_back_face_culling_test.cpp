// glTF back-face culling ("doubleSided": false, RenderScene::cull_back_faces): a single-sided face is invisible
// from behind to camera rays and to shadow rays alike, a double-sided one is not, and a scene without
// cull_back_faces (builtin and hand-built scenes) keeps every face.

#include <gtest/gtest.h>

#include "render/renderer.h"
#include "render_test_support.h"

namespace dacrt {
namespace {

using namespace render_testing;

constexpr float kGround = 0.f, kOccluderHeight = 1.f;

/// A grey ground quad at y = 0 facing up, lit by a point light straight above the origin, and (optionally) a
/// small single-sided occluder quad at y = 1 over the origin, facing up or down.
RenderScene ground_and_occluder(bool occluder, bool occluder_faces_up, bool double_sided = false) {
  Material grey = lambert(0.5f);
  grey.double_sided = double_sided;
  RenderScene s = scene_of(quad({-4.f, kGround, 4.f}, {4.f, kGround, 4.f}, {4.f, kGround, -4.f}, {-4.f, kGround, -4.f}),
                           grey);
  if (occluder) {
    const float h = kOccluderHeight;
    const Vec3f a{-0.5f, h, 0.5f}, b{0.5f, h, 0.5f}, c{0.5f, h, -0.5f}, d{-0.5f, h, -0.5f};
    add_part(s, occluder_faces_up ? quad(a, b, c, d) : quad(d, c, b, a), grey);
  }
  PunctualLight light;
  light.type = PunctualLight::Type::point;
  light.position = {0.f, 10.f, 0.f};
  light.intensity = 100.f;
  s.lights = {light};
  s.cull_back_faces = true;
  return s;
}

TEST(BackFaceCulling, CameraRaysPassTheBackOfASingleSidedFace) {
  // Straight down from y = 5: the occluder (facing down, away from the camera) is at distance 4, the ground 5.
  RenderSettings settings = small_settings(9, 1, 1);
  settings.aovs = true;
  settings.camera_pose = look({0.f, 5.f, 0.f}, {0.f, 0.f, 0.f}, 10.f, {0.f, 0.f, -1.f});
  const float culled = render(ground_and_occluder(true, false), settings).depth.at(4, 4)[0];
  EXPECT_NEAR(culled, 5.f, 1e-3f);
  const float double_sided = render(ground_and_occluder(true, false, true), settings).depth.at(4, 4)[0];
  EXPECT_NEAR(double_sided, 4.f, 1e-3f);
  RenderScene unculled = ground_and_occluder(true, false);
  unculled.cull_back_faces = false;  // a hand-built scene: no winding convention
  EXPECT_NEAR(render(unculled, settings).depth.at(4, 4)[0], 4.f, 1e-3f);
  const float front = render(ground_and_occluder(true, true), settings).depth.at(4, 4)[0];
  EXPECT_NEAR(front, 4.f, 1e-3f);  // seen from the front: there
}

TEST(BackFaceCulling, ShadowRaysPassTheBackOfASingleSidedFace) {
  // From the side, looking at the ground below the occluder past its edge: the ground's shadow rays go
  // straight up through the occluder.
  RenderSettings settings = small_settings(16, 4, 1);
  settings.camera_pose = look({0.f, 5.f, 5.f}, {0.f, 0.f, 0.f}, 8.f);
  const ImageRGBA open = render(ground_and_occluder(false, true), settings).color;
  const ImageRGBA facing_up = render(ground_and_occluder(true, true), settings).color;
  const ImageRGBA facing_down = render(ground_and_occluder(true, false), settings).color;
  const RegionMean lit = region_mean(open, 6, 6, 10, 10);
  ASSERT_GT(lit.mean, 0.05);
  // The back of the occluder faces the ground: culled, so the ground is lit exactly as with no occluder
  // (every path below it passes the culled face as if it were not there).
  for (int y = 6; y < 10; ++y)
    for (int x = 6; x < 10; ++x)
      for (int c = 0; c < 3; ++c) ASSERT_EQ(open.at(x, y)[c], facing_up.at(x, y)[c]) << x << ", " << y;
  // Its front faces the ground: it casts its shadow.
  EXPECT_LT(region_mean(facing_down, 6, 6, 10, 10).mean, 0.1 * lit.mean);
}

}  // namespace
}  // namespace dacrt
