#include "scene/camera_pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace dacrt {
namespace {

/// True when `p` projects inside the camera's vertical field of view and the same half-angle horizontally
/// (an aspect ratio of 1, the narrowest frame_bounds promises to fill).
bool in_view(const CameraPose& camera, const Vec3f& p) {
  const Vec3f f = normalize(camera.target - camera.eye), r = normalize(cross(f, camera.up)), u = cross(r, f);
  const Vec3f d = p - camera.eye;
  const float depth = dot(d, f);
  if (depth <= 0.f) return false;
  const float limit = std::tan(camera.vertical_fov_degrees * std::numbers::pi_v<float> / 360.f) * depth;
  return std::fabs(dot(d, r)) <= limit && std::fabs(dot(d, u)) <= limit;
}

TEST(CameraPose, FrameBoundsSeesEveryCornerFromOutside) {
  const BBox3f boxes[] = {{{-1.f, -1.f, -1.f}, {1.f, 1.f, 1.f}},
                          {{100.f, 0.f, -3.f}, {140.f, 2.f, 3.f}},   // long and flat
                          {{0.f, 0.f, 0.f}, {0.f, 5.f, 0.f}},        // a segment
                          {{2.f, 3.f, 4.f}, {2.f, 3.f, 4.f}}};       // a point
  for (const BBox3f& box : boxes) {
    for (float fov : {20.f, 45.f, 90.f}) {
      const CameraPose camera = frame_bounds(box, fov);
      EXPECT_EQ(camera.vertical_fov_degrees, fov);
      EXPECT_EQ(camera.target, box.center());
      EXPECT_FALSE(box.contains(camera.eye));
      EXPECT_GT(camera.eye.z, box.center().z) << "looks from the +z side";
      EXPECT_GT(camera.eye.y, box.center().y) << "from above";
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3f p{(corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                      (corner & 4) ? box.hi.z : box.lo.z};
        EXPECT_TRUE(in_view(camera, p)) << "corner " << corner << " at fov " << fov;
      }
    }
  }
}

TEST(CameraPose, FrameBoundsRefusesBadInput) {
  EXPECT_THROW(frame_bounds(BBox3f{}), std::invalid_argument);
  const BBox3f unit{{0.f, 0.f, 0.f}, {1.f, 1.f, 1.f}};
  EXPECT_THROW(frame_bounds(unit, 0.f), std::invalid_argument);
  EXPECT_THROW(frame_bounds(unit, 180.f), std::invalid_argument);
  EXPECT_THROW(frame_bounds(unit, std::numeric_limits<float>::quiet_NaN()), std::invalid_argument);
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_THROW(frame_bounds({{0.f, 0.f, 0.f}, {inf, 1.f, 1.f}}), std::invalid_argument);
}

}  // namespace
}  // namespace dacrt
