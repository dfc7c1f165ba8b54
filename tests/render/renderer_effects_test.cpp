// "Simulate only the effects a scene calls for": the analysis leaves out the stages a scene cannot use (no
// shadow rays without lights, no refraction rays in an opaque scene, no bounces when nothing emits), leaving
// them out changes nothing beyond noise (compared with every stage forced on), and switching off a stage the
// analysis kept does change the image.

#include <gtest/gtest.h>

#include <string>

#include "render/effects.h"
#include "render/render_with_effects.h"
#include "render/renderer.h"
#include "render_test_support.h"
#include "scene/builtin_scenes.h"
#include "scene/mesh_builders.h"

namespace dacrt {
namespace {

using namespace render_testing;

const EffectDecision& decision(const RenderStatistics& stats, const std::string& name) {
  for (const EffectDecision& d : stats.effects) {
    if (d.name == name) return d;
  }
  static const EffectDecision missing{"missing", false, "missing"};
  ADD_FAILURE() << "no decision named " << name;
  return missing;
}

uint64_t total(const RenderStatistics& stats, uint64_t BounceStatistics::*field) {
  uint64_t n = 0;
  for (const BounceStatistics& b : stats.bounces) n += b.*field;
  return n;
}

RenderScene sphere_under_sky(const Material& m) {
  RenderScene s = scene_of(make_icosphere({0.f, 0.f, 0.f}, 1.f, 2), m);
  s.cameras = {look({0.f, 0.f, 4.f}, {0.f, 0.f, 0.f}, 40.f)};
  return s;
}

/// A floor under a point light, with a sphere casting a shadow.
RenderScene lit_floor() {
  const float r = 4.f;
  RenderScene s = scene_of(quad({-r, 0.f, -r}, {-r, 0.f, r}, {r, 0.f, r}, {r, 0.f, -r}), lambert(0.7f));
  add_part(s, make_icosphere({0.f, 0.6f, 0.f}, 0.5f, 2), lambert(0.5f));
  PunctualLight light;
  light.position = {0.5f, 3.f, 0.5f};
  light.intensity = 20.f;
  s.lights = {light};
  s.cameras = {look({0.f, 3.f, 5.f}, {0.f, 0.f, 0.f}, 45.f)};
  return s;
}

TEST(RendererEffects, EnvironmentOnlySceneTracesNoShadowRays) {
  RenderSettings settings = small_settings(24, 4, 4);
  settings.environment = {1.f, 1.f, 1.f};
  const RenderResult r = render(sphere_under_sky(lambert(0.5f)), settings);
  const EffectDecision& direct = decision(r.statistics, "direct_lighting");
  EXPECT_FALSE(direct.enabled);
  EXPECT_NE(direct.reason.find("no punctual lights and no emissive surfaces"), std::string::npos) << direct.reason;
  EXPECT_EQ(total(r.statistics, &BounceStatistics::shadow_rays), 0u);
  EXPECT_TRUE(decision(r.statistics, "environment").enabled);
  EXPECT_GT(total(r.statistics, &BounceStatistics::secondary_rays), 0u);
}

TEST(RendererEffects, EmissiveOnlySceneSamplesItsEmitters) {
  Material wall = lambert(0.5f, 1.f);
  wall.double_sided = true;
  RenderScene s = scene_of(make_box({{-1.f, -1.f, -1.f}, {1.f, 1.f, 1.f}}), wall);
  s.cameras = {look({0.f, 0.f, 0.f}, {0.f, 0.f, -1.f}, 90.f)};
  const RenderResult r = render(s, small_settings(16, 2, 2));
  const EffectDecision& direct = decision(r.statistics, "direct_lighting");
  EXPECT_TRUE(direct.enabled);
  EXPECT_NE(direct.reason.find("12 emissive triangles"), std::string::npos) << direct.reason;
  EXPECT_GT(total(r.statistics, &BounceStatistics::shadow_rays), 0u);
}

TEST(RendererEffects, NothingEmitsMeansNoBouncesAndABlackImage) {
  const RenderResult r = render(sphere_under_sky(lambert(0.8f)), small_settings(16, 2, 6));
  EXPECT_EQ(r.statistics.max_depth, 0);
  EXPECT_FALSE(decision(r.statistics, "bounces").enabled);
  EXPECT_NE(decision(r.statistics, "bounces").reason.find("nothing emits"), std::string::npos);
  ASSERT_EQ(r.statistics.bounces.size(), 1u);  // the camera rays only, for coverage
  EXPECT_EQ(r.statistics.bounces[0].secondary_rays + r.statistics.bounces[0].shadow_rays, 0u);
  for (size_t i = 0; i < r.color.pixels.size(); i += 4) EXPECT_EQ(r.color.pixels[i], 0.f);
  EXPECT_GT(region_mean(r.color, 0, 0, -1, -1, 3).mean, 0.1);  // alpha still marks the sphere
  // ... and the render says why it is black.
  EXPECT_FALSE(r.statistics.lit_by_auto_environment);
  ASSERT_EQ(r.statistics.warnings.size(), 1u);
  EXPECT_NE(r.statistics.warnings[0].find("nothing in the scene emits light"), std::string::npos);
}

TEST(RendererEffects, AutoEnvironmentLightsAnUnlitSceneAsAWhiteSkyAndSaysSo) {
  RenderSettings settings = small_settings(16, 2, 3);
  settings.environment_auto = true;
  const RenderResult lit = render(sphere_under_sky(lambert(0.8f)), settings);
  EXPECT_TRUE(lit.statistics.lit_by_auto_environment);
  ASSERT_EQ(lit.statistics.warnings.size(), 1u);
  EXPECT_NE(lit.statistics.warnings[0].find("environment auto"), std::string::npos);
  // The same image as asking for a constant environment of 1 outright.
  RenderSettings white = small_settings(16, 2, 3);
  white.environment = {1.f, 1.f, 1.f};
  const RenderResult expected = render(sphere_under_sky(lambert(0.8f)), white);
  EXPECT_EQ(lit.color.pixels, expected.color.pixels);
  EXPECT_TRUE(expected.statistics.warnings.empty());
  // Where something emits, auto changes nothing.
  RenderSettings lamp = small_settings(16, 2, 3);
  const RenderResult plain = render(lit_floor(), lamp);
  lamp.environment_auto = true;
  const RenderResult with_auto = render(lit_floor(), lamp);
  EXPECT_FALSE(with_auto.statistics.lit_by_auto_environment);
  EXPECT_TRUE(with_auto.statistics.warnings.empty());
  EXPECT_EQ(with_auto.color.pixels, plain.color.pixels);
}

TEST(RendererEffects, NonScatteringMaterialsNeedNoBounces) {
  Material black = lambert(0.f);  // ior 1 and black: neither specular nor diffuse reflection
  RenderSettings settings = small_settings(16, 2, 6);
  settings.environment = {1.f, 1.f, 1.f};
  const EffectSet fx = analyze_effects(sphere_under_sky(black), settings, true);
  EXPECT_EQ(fx.max_depth, 0);
  // A black dielectric with ior 1.5 still reflects specularly, and a black metal at grazing angles (Schlick).
  black.ior = 1.5f;
  EXPECT_EQ(analyze_effects(sphere_under_sky(black), settings, true).max_depth, 6);
  Material black_metal;
  black_metal.base_color[0] = black_metal.base_color[1] = black_metal.base_color[2] = 0.f;
  EXPECT_EQ(analyze_effects(sphere_under_sky(black_metal), settings, true).max_depth, 6);
}

TEST(RendererEffects, OpaqueSceneSpawnsNoRefractionRays) {
  const RenderResult r = render(make_cornell_box(), small_settings(24, 4, 4));
  EXPECT_FALSE(decision(r.statistics, "transmission").enabled);
  EXPECT_EQ(decision(r.statistics, "transmission").reason, "no material is transmissive");
  EXPECT_EQ(total(r.statistics, &BounceStatistics::refraction_rays), 0u);
  EXPECT_GT(total(r.statistics, &BounceStatistics::secondary_rays), 0u);
  EXPECT_TRUE(decision(r.statistics, "direct_lighting").enabled);
  EXPECT_FALSE(decision(r.statistics, "alpha_test").enabled);
  EXPECT_EQ(total(r.statistics, &BounceStatistics::continuation_rays), 0u);
}

/// Renders `scene` with the analysis and with every stage forced on, and checks the two agree within noise.
void expect_forced_render_agrees(const RenderScene& scene, RenderSettings settings) {
  const RenderResult analysed = render(scene, settings);
  settings.force_all_effects = true;
  const RenderResult forced = render(scene, settings);
  for (const EffectDecision& d : forced.statistics.effects) {
    if (d.name != "aovs" && d.name != "russian_roulette" && d.name != "bounces") {
      EXPECT_TRUE(d.enabled) << d.name;
    }
  }
  const double z = z_score(region_mean(analysed.color), region_mean(forced.color));
  EXPECT_LT(std::fabs(z), 4.0) << "analysed " << region_mean(analysed.color).mean << ", forced "
                               << region_mean(forced.color).mean;
  for (int c = 0; c < 3; ++c) {
    const double zc = z_score(region_mean(analysed.color, 0, 0, -1, -1, c), region_mean(forced.color, 0, 0, -1, -1, c));
    EXPECT_LT(std::fabs(zc), 4.0) << "channel " << c;
  }
}

TEST(RendererEffects, ForcingEveryStageOnChangesNothingBeyondNoise) {
  expect_forced_render_agrees(make_cornell_box(), small_settings(24, 8, 4));
  RenderSettings sky = small_settings(24, 8, 4);
  sky.environment = {0.6f, 0.8f, 1.f};
  expect_forced_render_agrees(sphere_under_sky(lambert(0.7f)), sky);
  expect_forced_render_agrees(lit_floor(), small_settings(24, 8, 3));
  // Nothing emits: the analysis traces one bounce, the forced render all six; both are black.
  expect_forced_render_agrees(sphere_under_sky(lambert(0.7f)), small_settings(16, 2, 6));
}

bool black(const Vec3f& v) { return !(v.x > 0.f || v.y > 0.f || v.z > 0.f); }

/// The render with the analysis, and with one stage switched off by hand: the stage must matter.
void expect_stage_matters(const RenderScene& scene, const RenderSettings& settings, bool EffectSet::*stage) {
  const RenderResult full = render(scene, settings);
  EffectSet fx = analyze_effects(scene, settings, !black(settings.environment));
  ASSERT_TRUE(fx.*stage);
  fx.*stage = false;
  const RenderResult without = render_with_effects(scene, settings, fx);
  const double z = z_score(region_mean(full.color), region_mean(without.color));
  EXPECT_GT(std::fabs(z), 6.0) << "with " << region_mean(full.color).mean << ", without "
                               << region_mean(without.color).mean;
  // And the forced render agrees with the analysed one, so the difference is the stage's.
  RenderSettings forced = settings;
  forced.force_all_effects = true;
  EXPECT_LT(std::fabs(z_score(region_mean(full.color), region_mean(render(scene, forced).color))), 4.0);
}

TEST(RendererEffects, SwitchingOffANeededStageIsDetected) {
  // Point lights are reached by next-event estimation only.
  expect_stage_matters(lit_floor(), small_settings(24, 4, 2), &EffectSet::direct_lighting);
  // A glass ball before an emitting wall shows the wall through it; without refraction its front, turned away
  // from the wall, is dark. (Under a uniform sky both would be invisible: the BSDF conserves energy either way.)
  Material glass;
  glass.metallic = 0.f;
  glass.roughness = 0.f;
  glass.transmission = 1.f;
  RenderScene lens = scene_of(quad({-4.f, -4.f, -3.f}, {4.f, -4.f, -3.f}, {4.f, 4.f, -3.f}, {-4.f, 4.f, -3.f}),
                              lambert(0.f, 1.f));
  add_part(lens, make_icosphere({0.f, 0.f, 0.f}, 1.f, 2), glass);
  lens.cameras = {look({0.f, 0.f, 4.f}, {0.f, 0.f, 0.f}, 20.f)};
  expect_stage_matters(lens, small_settings(24, 4, 8), &EffectSet::transmission);
  // A fully cut-away black quad in front of an emitting wall.
  RenderScene cut = scene_of(quad({-2.f, -2.f, -1.f}, {2.f, -2.f, -1.f}, {2.f, 2.f, -1.f}, {-2.f, 2.f, -1.f}),
                             lambert(0.f, 1.f));
  Material leaf = lambert(0.f);
  leaf.alpha_mode = AlphaMode::mask;
  leaf.base_color[3] = 0.2f;
  add_part(cut, quad({-1.f, -1.f, 0.f}, {1.f, -1.f, 0.f}, {1.f, 1.f, 0.f}, {-1.f, 1.f, 0.f}), leaf);
  cut.cameras = {look({0.f, 0.f, 2.f}, {0.f, 0.f, 0.f}, 40.f)};
  expect_stage_matters(cut, small_settings(16, 2, 1), &EffectSet::alpha_test);
}

}  // namespace
}  // namespace dacrt
