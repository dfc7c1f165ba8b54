#include "render/shading_normal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dacrt {
namespace {

Vec3f reflect(const Vec3f& wo, const Vec3f& n) { return n * (2.f * dot(wo, n)) - wo; }

Vec3f unit(float x, float y, float z) { return normalize(Vec3f{x, y, z}); }

TEST(ReflectionSafeShadingNormal, KeepsANormalWhoseMirrorDirectionStaysAbove) {
  const Vec3f ng{0, 0, 1};
  const Vec3f wo = unit(0.3f, 0.f, 1.f);
  const Vec3f ns = unit(0.1f, 0.2f, 1.f);
  const Vec3f n = reflection_safe_shading_normal(ng, wo, ns);
  EXPECT_EQ(n.x, ns.x);
  EXPECT_EQ(n.y, ns.y);
  EXPECT_EQ(n.z, ns.z);
}

TEST(ReflectionSafeShadingNormal, BendsATiltedNormalUntilTheMirrorDirectionIsJustAbove) {
  // A normal tilted 60 degrees toward +x, seen from 10 degrees: the mirror direction leaves at 2 * 60 - 10 = 110
  // degrees from the geometric normal, into the surface.
  const Vec3f ng{0, 0, 1};
  const Vec3f wo = unit(std::sin(0.1745f), 0.f, std::cos(0.1745f));
  const Vec3f ns = unit(std::sin(1.047f), 0.f, std::cos(1.047f));
  ASSERT_LT(dot(reflect(wo, ns), ng), 0.f);
  const Vec3f n = reflection_safe_shading_normal(ng, wo, ns);
  EXPECT_NEAR(length(n), 1.f, 1e-5f);
  const Vec3f r = reflect(wo, n);
  EXPECT_NEAR(dot(r, ng), 0.01f, 1e-4f) << "the mirror direction rises exactly to the minimum height";
  EXPECT_NEAR(r.y, 0.f, 1e-6f) << "it stays in the plane of wo and the tilt";
  EXPECT_GT(r.x, 0.f) << "and keeps the tilted normal's direction along the surface";
}

TEST(ReflectionSafeShadingNormal, GrazingViewsGetALowerMinimumHeight) {
  const Vec3f ng{0, 0, 1};
  // wo 89.7 degrees from ng, ns tilted 0.2 degrees the other way: the mirror leaves at -90.1 degrees. The
  // height asked for is 0.9 cos(89.7 degrees), below 0.01.
  const float deg = 3.14159265f / 180.f;
  const Vec3f wo = unit(std::sin(89.7f * deg), 0.f, std::cos(89.7f * deg));
  const Vec3f ns = unit(std::sin(-0.2f * deg), 0.f, std::cos(-0.2f * deg));
  ASSERT_LT(dot(reflect(wo, ns), ng), 0.f);
  const Vec3f n = reflection_safe_shading_normal(ng, wo, ns);
  EXPECT_NEAR(dot(reflect(wo, n), ng), 0.9f * dot(wo, ng), 1e-4f);
}

TEST(ReflectionSafeShadingNormal, ANormalBehindTheSurfaceOrFacingAwayFromTheViewGivesWayToTheGeometricOne) {
  const Vec3f ng{0, 0, 1};
  const Vec3f wo = unit(0.2f, 0.1f, 1.f);
  for (const Vec3f ns : {Vec3f{0, 0, -1}, unit(1.f, 0.f, -0.2f), unit(-1.f, -0.5f, 0.01f)}) {
    const Vec3f n = reflection_safe_shading_normal(ng, wo, ns);
    EXPECT_NEAR(n.z, 1.f, 1e-6f) << ns.x << " " << ns.y << " " << ns.z;
  }
}

TEST(ReflectionSafeShadingNormal, EveryResultIsUnitFacesTheViewAndMirrorsAboveTheSurface) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  const Vec3f ng = unit(0.3f, -0.2f, 0.9f);
  int bent = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec3f wo = unit(u(rng), u(rng), u(rng));
    if (dot(wo, ng) <= 1e-3f) wo = wo - ng * (2.f * dot(wo, ng)) + ng * 2e-3f, wo = normalize(wo);
    if (dot(wo, ng) <= 1e-3f) continue;
    const Vec3f ns = unit(u(rng), u(rng), u(rng));
    const Vec3f n = reflection_safe_shading_normal(ng, wo, ns);
    ASSERT_NEAR(length(n), 1.f, 1e-4f);
    ASSERT_GT(dot(wo, n), 0.f);
    const float height = dot(reflect(wo, n), ng);
    ASSERT_GE(height, std::min(0.01f, 0.9f * dot(wo, ng)) - 2e-4f) << i;
    bent += n.x != ns.x || n.y != ns.y || n.z != ns.z;
  }
  EXPECT_GT(bent, 1000) << "random normals include many that need bending";
}

}  // namespace
}  // namespace dacrt
