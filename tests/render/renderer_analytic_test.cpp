// Scenes whose radiance is known in closed form: white furnaces (a Lambertian, a mirror and a glass sphere
// under a constant environment), an emitting enclosure (L = Le (1 - a^(B+1)) / (1 - a) after B bounces),
// punctual lights in KHR_lights_punctual units and an area light's form factor. Noisy estimates are judged
// against the standard error computed from the pixels' sample variance.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "image/image_io.h"
#include "render/renderer.h"
#include "render_test_support.h"
#include "scene/mesh_builders.h"

namespace dacrt {
namespace {

using namespace render_testing;

constexpr double kPi = std::numbers::pi;

RenderScene sphere_under_sky(const Material& m) {
  RenderScene s = scene_of(make_icosphere({0.f, 0.f, 0.f}, 1.f, 3), m);
  s.cameras = {look({0.f, 0.f, 4.f}, {0.f, 0.f, 0.f}, 40.f)};
  return s;
}

// A convex white Lambertian sphere under a constant sky E: every path that hits it bounces once (weight
// exactly the albedo 1) and escapes to E, so every pixel is E up to float rounding.
TEST(RendererFurnace, WhiteLambertianSphereUnderConstantSkyIsExactlyTheSky) {
  RenderSettings settings = small_settings(32, 4, 8);
  settings.environment = {0.7f, 0.7f, 0.7f};
  const RenderResult r = render(sphere_under_sky(lambert(1.f)), settings);
  int covered = 0;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      const float* p = r.color.at(x, y);
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(p[c], 0.7f, 2e-5f) << x << "," << y;
      covered += p[3] > 0.f;
    }
  }
  EXPECT_GT(covered, 100);  // the sphere is in view
  EXPECT_EQ(r.statistics.nonfinite_pixels, 0u);
}

// A perfect white mirror (metallic 1, base colour 1, roughness 0: Schlick with F0 = 1 reflects everything).
TEST(RendererFurnace, WhiteMirrorSphereIsExactlyTheSky) {
  Material mirror;
  mirror.metallic = 1.f;
  mirror.roughness = 0.f;
  RenderSettings settings = small_settings(32, 2, 8);
  settings.environment = {0.5f, 0.5f, 0.5f};
  const RenderResult r = render(sphere_under_sky(mirror), settings);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(r.color.at(x, y)[c], 0.5f, 1e-5f);
}

// Smooth glass (transmission 1, ior 1.5, white): reflection F and refraction 1 - F lose nothing, the radiance
// scaling 1/eta^2 on entry cancels on exit, so a closed glass sphere is invisible under a constant sky. The
// only noise is Russian roulette on the paths trapped by total internal reflection.
TEST(RendererFurnace, SmoothGlassSphereConservesEnergy) {
  Material glass;
  glass.metallic = 0.f;
  glass.roughness = 0.f;
  glass.transmission = 1.f;
  glass.ior = 1.5f;
  RenderSettings settings = small_settings(32, 16, 64);
  settings.environment = {1.f, 1.f, 1.f};
  const RenderResult r = render(sphere_under_sky(glass), settings);
  const RegionMean m = region_mean(r.color, 8, 8, 24, 24);  // inside the sphere's silhouette
  EXPECT_NEAR(m.mean, 1.0, 5.0 * m.standard_error + 2e-3) << "se " << m.standard_error;
  uint64_t refracted = 0;
  for (const BounceStatistics& b : r.statistics.bounces) refracted += b.refraction_rays;
  EXPECT_GT(refracted, 0u);
}

// Rough GGX metal loses the energy of multiple scattering between microfacets (single-scatter model) and never
// gains any.
TEST(RendererFurnace, RoughWhiteMetalNeverAddsEnergy) {
  Material metal;
  metal.metallic = 1.f;
  metal.roughness = 0.5f;
  RenderSettings settings = small_settings(32, 16, 8);
  settings.environment = {1.f, 1.f, 1.f};
  const RenderResult r = render(sphere_under_sky(metal), settings);
  const RegionMean m = region_mean(r.color, 10, 10, 22, 22);
  EXPECT_LT(m.mean, 1.0 + 4.0 * m.standard_error);
  EXPECT_GT(m.mean, 0.85);
}

/// Inside a closed box whose walls emit Le and reflect with albedo a (Lambertian, two-sided), the radiance is
/// the same everywhere: after B bounces, Le (1 + a + ... + a^B).
RenderScene emitting_enclosure(float albedo, float emission) {
  Material wall = lambert(albedo, emission);
  wall.double_sided = true;
  RenderScene s = scene_of(make_box({{-1.f, -1.f, -1.f}, {1.f, 1.f, 1.f}}, 2), wall);
  s.cameras = {look({0.1f, -0.2f, 0.3f}, {0.f, 0.f, -1.f}, 90.f)};
  return s;
}

double enclosure_radiance(double le, double a, int bounces) {
  return le * (1.0 - std::pow(a, bounces + 1)) / (1.0 - a);
}

TEST(RendererFurnace, EmittingEnclosureMatchesTheGeometricSeriesAtEveryDepth) {
  const RenderScene scene = emitting_enclosure(0.5f, 1.f);
  for (int bounces : {0, 1, 2, 3, 5, 12}) {
    RenderSettings settings = small_settings(32, 8, bounces);
    const RenderResult r = render(scene, settings);
    const RegionMean m = region_mean(r.color);
    const double expected = enclosure_radiance(1.0, 0.5, bounces);
    EXPECT_NEAR(m.mean, expected, 5.0 * m.standard_error + 1e-4)
        << "bounces " << bounces << ", standard error " << m.standard_error;
    EXPECT_EQ(r.statistics.nonfinite_pixels, 0u);
  }
}

// The same seed keeps every random decision of the first B bounces, so B + 1 bounces only add light: per
// pixel the image never darkens, and its mean stays below the infinite-bounce limit Le / (1 - a).
TEST(RendererFurnace, EnergyNeverGrowsBeyondTheLimitAndNeverShrinksWithBounces) {
  const RenderScene scene = emitting_enclosure(0.7f, 0.5f);
  ImageRGBA previous;
  double previous_mean = -1.0;
  const double limit = 0.5 / (1.0 - 0.7);
  for (int bounces = 0; bounces <= 8; ++bounces) {
    const RenderResult r = render(scene, small_settings(24, 4, bounces));
    const RegionMean m = region_mean(r.color);
    EXPECT_GE(m.mean, previous_mean - 1e-6) << "bounces " << bounces;
    EXPECT_LT(m.mean, limit + 4.0 * m.standard_error) << "bounces " << bounces;
    if (bounces > 0) {
      for (size_t i = 0; i < r.color.pixels.size(); ++i) {
        ASSERT_GE(r.color.pixels[i], previous.pixels[i] * (1.f - 1e-5f)) << "bounces " << bounces << ", value " << i;
      }
    }
    previous = r.color;
    previous_mean = m.mean;
  }
}

/// A large Lambertian floor (albedo a) at y = 0 seen straight down through a narrow camera at height 0.5.
RenderScene floor_scene(float albedo) {
  const float r = 100.f;
  RenderScene s = scene_of(quad({-r, 0.f, -r}, {-r, 0.f, r}, {r, 0.f, r}, {r, 0.f, -r}), lambert(albedo));
  s.cameras = {look({0.f, 0.5f, 0.f}, {0.f, 0.f, 0.f}, 1.f, {0.f, 0.f, -1.f})};
  return s;
}

// KHR_lights_punctual: a point light of I candela at height h gives the floor below irradiance I / h^2, so its
// radiance is a I / (pi h^2). Delta lights have no noise; the 1-degree view keeps cos^3 within 1e-4 of 1.
TEST(RendererLights, PointLightFollowsTheInverseSquareLaw) {
  RenderScene s = floor_scene(0.6f);
  PunctualLight light;
  light.type = PunctualLight::Type::point;
  light.position = {0.f, 2.f, 0.f};
  light.intensity = 10.f;
  s.lights = {light};
  const RenderResult r = render(s, small_settings(16, 2, 1));
  const double expected = 0.6 / kPi * 10.0 / 4.0;
  EXPECT_NEAR(region_mean(r.color).mean, expected, 1e-3 * expected);
  // Range windowing: (1 - (d / range)^4) at d = 2, range 4 -> 15/16.
  s.lights[0].range = 4.f;
  const RenderResult windowed = render(s, small_settings(16, 2, 1));
  EXPECT_NEAR(region_mean(windowed.color).mean, expected * 15.0 / 16.0, 2e-3 * expected);
}

TEST(RendererLights, SpotLightIsFullInsideTheInnerConeAndDarkOutsideTheOuter) {
  RenderScene s = floor_scene(0.5f);
  PunctualLight spot;
  spot.type = PunctualLight::Type::spot;
  spot.position = {0.f, 2.f, 0.f};
  spot.direction = {0.f, -1.f, 0.f};
  spot.intensity = 8.f;
  spot.inner_cone_angle = 0.2f;
  spot.outer_cone_angle = 0.3f;
  s.lights = {spot};
  const RenderResult inside = render(s, small_settings(16, 2, 1));
  const double expected = 0.5 / kPi * 8.0 / 4.0;
  EXPECT_NEAR(region_mean(inside.color).mean, expected, 1e-3 * expected);
  // Tilt the spot by 0.5 rad: the floor below lies outside the outer cone.
  spot.direction = {std::sin(0.5f), -std::cos(0.5f), 0.f};
  s.lights = {spot};
  const RenderResult outside = render(s, small_settings(16, 2, 1));
  EXPECT_EQ(region_mean(outside.color).mean, 0.0);
  // Halfway between the cone angles the KHR falloff is ((cos 0.25 - cos 0.3) / (cos 0.2 - cos 0.3))^2.
  spot.direction = {std::sin(0.25f), -std::cos(0.25f), 0.f};
  s.lights = {spot};
  const RenderResult edge = render(s, small_settings(16, 2, 1));
  const double f = (std::cos(0.25) - std::cos(0.3)) / (std::cos(0.2) - std::cos(0.3));
  EXPECT_NEAR(region_mean(edge.color).mean, expected * f * f, 5e-3 * expected);
}

TEST(RendererLights, DirectionalLightGivesItsIlluminance) {
  RenderScene s = floor_scene(0.8f);
  PunctualLight sun;
  sun.type = PunctualLight::Type::directional;
  sun.direction = {0.f, -1.f, 0.f};
  sun.intensity = 3.f;
  sun.color = {1.f, 0.5f, 0.25f};
  s.lights = {sun};
  const RenderResult r = render(s, small_settings(8, 1, 1));
  const double expected = 0.8 / kPi * 3.0;
  EXPECT_NEAR(region_mean(r.color, 0, 0, -1, -1, 0).mean, expected, 1e-3 * expected);
  EXPECT_NEAR(region_mean(r.color, 0, 0, -1, -1, 2).mean, expected * 0.25, 1e-3 * expected);
}

// A square emitter of half-side w at height h over the floor: the irradiance below its centre is
// Le pi F with the point-to-parallel-rectangle form factor F = (2 / pi) (X / sqrt(1 + X^2) atan(X / sqrt(1 +
// X^2))) * 2, X = w / h (four corner rectangles). Light sampling and BSDF hits are combined by MIS.
TEST(RendererLights, SquareAreaLightMatchesItsFormFactor) {
  RenderScene s = floor_scene(0.5f);
  const float w = 0.5f, h = 1.f;
  Material emitter = lambert(0.f, 4.f);
  add_part(s, quad({-w, h, -w}, {w, h, -w}, {w, h, w}, {-w, h, w}), emitter);  // faces down
  for (int bounces : {1, 3}) {
    const RenderResult r = render(s, small_settings(16, 64, bounces));
    const double x = w / h;
    const double corner = (x / std::sqrt(1 + x * x)) * std::atan(x / std::sqrt(1 + x * x));
    const double form_factor = 4.0 * corner / (2.0 * kPi) * 2.0;  // both terms of the corner formula are equal
    const double expected = 0.5 / kPi * 4.0 * kPi * form_factor;
    const RegionMean m = region_mean(r.color);
    EXPECT_NEAR(m.mean, expected, 5.0 * m.standard_error + 1e-3 * expected) << "bounces " << bounces;
    EXPECT_GT(r.statistics.bounces[0].shadow_rays, 0u);
  }
}

// An equirectangular map is looked up by direction (+y up: the top row is the zenith, the bottom the nadir)
// and multiplied by the constant environment when that is not black.
TEST(RendererEnvironment, MapIsLookedUpByDirectionAndScaled) {
  const TempFolder dir;
  ImageRGBA map(4, 2);
  for (int x = 0; x < 4; ++x) {
    float* top = map.at(x, 0);
    float* bottom = map.at(x, 1);
    top[0] = 0.25f, top[1] = 0.5f, top[2] = 1.f, top[3] = 1.f;
    bottom[0] = 0.5f, bottom[1] = 0.25f, bottom[2] = 0.125f, bottom[3] = 1.f;
  }
  const std::string path = dir.file("sky.exr");
  write_exr(path, map, {}, {});
  // One triangle far behind the camera, so that the scene is not empty; every camera ray escapes.
  TriangleMesh far;
  far.add_triangle({0.f, 0.f, 100.f}, {1.f, 0.f, 100.f}, {0.f, 1.f, 100.f});
  RenderScene s = scene_of(far, lambert(0.5f));
  s.cameras = {look({0.f, 0.f, 0.f}, {0.f, 1.f, 0.f}, 1.f, {0.f, 0.f, -1.f}),   // straight up
               look({0.f, 0.f, 0.f}, {0.f, -1.f, 0.f}, 1.f, {0.f, 0.f, -1.f})};  // straight down
  RenderSettings settings = small_settings(4, 2, 1);
  settings.environment_map = path;
  settings.camera = 0;
  const RenderResult up = render(s, settings);
  EXPECT_NEAR(region_mean(up.color, 0, 0, -1, -1, 0).mean, 0.25, 1e-3);
  EXPECT_NEAR(region_mean(up.color, 0, 0, -1, -1, 2).mean, 1.0, 1e-3);
  settings.camera = 1;
  settings.environment = {2.f, 2.f, 2.f};
  const RenderResult down = render(s, settings);
  EXPECT_NEAR(region_mean(down.color, 0, 0, -1, -1, 0).mean, 1.0, 2e-3);
  EXPECT_NEAR(region_mean(down.color, 0, 0, -1, -1, 2).mean, 0.25, 2e-3);
  EXPECT_EQ(region_mean(down.color, 0, 0, -1, -1, 3).mean, 0.0);  // nothing hit: alpha 0
}

}  // namespace
}  // namespace dacrt
