// Materials beyond plain factors: alpha cut-outs (MASK by cutoff, BLEND stochastically) for camera, bounce and
// shadow rays; base colour, emissive and normal textures with known answers; the bilinear sampler.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/effects.h"
#include "render/render_with_effects.h"
#include "render/renderer.h"
#include "render/texture_sampler.h"
#include "render_test_support.h"

namespace dacrt {
namespace {

using namespace render_testing;

constexpr double kPi = std::numbers::pi;

ImageRGBA constant_texture(float r, float g, float b, float a = 1.f) {
  ImageRGBA t(1, 1);
  t.pixels = {r, g, b, a};
  return t;
}

/// A floor quad [-R, R]^2 at y = 0 facing up with UVs across it, seen straight down from height 0.5.
RenderScene textured_floor(const Material& m) {
  const float r = 10.f;
  RenderScene s = scene_of(quad({-r, 0.f, -r}, {-r, 0.f, r}, {r, 0.f, r}, {r, 0.f, -r}), m);
  s.uvs = {0.f, 0.f, 0.f, 1.f, 1.f, 1.f, 1.f, 0.f};
  s.cameras = {look({0.f, 0.5f, 0.f}, {0.f, 0.f, 0.f}, 2.f, {0.f, 0.f, -1.f})};
  return s;
}

PunctualLight sun_from_above(float lux) {
  PunctualLight sun;
  sun.type = PunctualLight::Type::directional;
  sun.direction = {0.f, -1.f, 0.f};
  sun.intensity = lux;
  return sun;
}

/// An emitting wall (Le = 1) at z = -1 behind a black quad at z = 0 with `leaf`'s alpha, seen from z = 2.
RenderScene leaf_before_light(const Material& leaf) {
  RenderScene s = scene_of(quad({-4.f, -4.f, -1.f}, {4.f, -4.f, -1.f}, {4.f, 4.f, -1.f}, {-4.f, 4.f, -1.f}),
                           lambert(0.f, 1.f));
  add_part(s, quad({-2.f, -2.f, 0.f}, {2.f, -2.f, 0.f}, {2.f, 2.f, 0.f}, {-2.f, 2.f, 0.f}), leaf);
  s.cameras = {look({0.f, 0.f, 2.f}, {0.f, 0.f, 0.f}, 30.f)};
  return s;
}

TEST(RendererAlpha, MaskCutsBelowTheCutoffOnly) {
  Material leaf = lambert(0.f);
  leaf.alpha_mode = AlphaMode::mask;
  leaf.alpha_cutoff = 0.5f;
  leaf.base_color[3] = 0.4f;  // below the cutoff: cut away, the light shows through
  const RenderResult cut = render(leaf_before_light(leaf), small_settings(16, 2, 1));
  EXPECT_NEAR(region_mean(cut.color).mean, 1.0, 1e-6);
  EXPECT_GT(cut.statistics.bounces[0].continuation_rays, 0u);
  leaf.base_color[3] = 0.6f;  // at or above: opaque black, and no alpha stage is needed
  const RenderResult kept = render(leaf_before_light(leaf), small_settings(16, 2, 1));
  EXPECT_EQ(region_mean(kept.color).mean, 0.0);
  EXPECT_EQ(kept.statistics.bounces[0].continuation_rays, 0u);
}

TEST(RendererAlpha, MaskTextureCutsPerTexel) {
  Material leaf = lambert(0.f);
  leaf.alpha_mode = AlphaMode::mask;
  leaf.base_color_texture.texture = 0;
  RenderScene s = leaf_before_light(leaf);
  // Left texel transparent, right texel opaque; U runs along +x over the leaf (uv 0..1).
  ImageRGBA tex(2, 1);
  tex.pixels = {1.f, 1.f, 1.f, 0.f, 1.f, 1.f, 1.f, 1.f};
  s.textures = {tex};
  s.uvs.assign(2 * s.mesh.positions.size(), 0.f);
  const float leaf_uv[8] = {0.f, 0.f, 1.f, 0.f, 1.f, 1.f, 0.f, 1.f};
  for (int k = 0; k < 8; ++k) s.uvs[8 + k] = leaf_uv[k];
  const RenderResult r = render(s, small_settings(32, 2, 1));
  // Bilinear alpha crosses the cutoff at u = 0.5: left of the leaf's middle the light shows through.
  EXPECT_NEAR(r.color.at(11, 16)[0], 1.f, 1e-6f);
  EXPECT_EQ(r.color.at(20, 16)[0], 0.f);
}

TEST(RendererAlpha, BlendIsStochasticTransparency) {
  Material leaf = lambert(0.f);
  leaf.alpha_mode = AlphaMode::blend;
  leaf.base_color[3] = 0.25f;
  const RenderResult r = render(leaf_before_light(leaf), small_settings(32, 8, 1));
  const RegionMean m = region_mean(r.color, 8, 8, 24, 24);
  EXPECT_NEAR(m.mean, 0.75, 5.0 * m.standard_error) << m.standard_error;
  EXPECT_GT(m.standard_error, 0.0);
}

// A half-transparent BLEND sheet between a point light and the floor lets half the light through (shadow
// rays continue through cut-away hits), while the camera below the sheet sees the floor directly.
TEST(RendererAlpha, ShadowRaysPassThroughCutAwaySurfaces) {
  const float r = 20.f;
  RenderScene s = scene_of(quad({-r, 0.f, -r}, {-r, 0.f, r}, {r, 0.f, r}, {r, 0.f, -r}), lambert(0.6f));
  Material sheet = lambert(0.f);
  sheet.alpha_mode = AlphaMode::blend;
  sheet.base_color[3] = 0.5f;
  add_part(s, quad({-r, 1.f, -r}, {-r, 1.f, r}, {r, 1.f, r}, {r, 1.f, -r}), sheet);
  PunctualLight light;
  light.position = {0.f, 2.f, 0.f};
  light.intensity = 10.f;
  s.lights = {light};
  s.cameras = {look({0.f, 0.5f, 0.f}, {0.f, 0.f, 0.f}, 1.f, {0.f, 0.f, -1.f})};
  const RenderResult out = render(s, small_settings(32, 8, 1));
  const RegionMean m = region_mean(out.color);
  const double unshadowed = 0.6 / kPi * 10.0 / 4.0;
  EXPECT_NEAR(m.mean, 0.5 * unshadowed, 5.0 * m.standard_error) << m.standard_error;
  // Every shadow ray is blocked for the any-hit trace and traced again (at least once) through the sheet.
  EXPECT_GE(out.statistics.bounces[0].shadow_rays, 2 * out.statistics.bounces[0].primary_rays);
}

TEST(RendererTextures, BaseColourTextureMultipliesTheFactor) {
  Material m = lambert(1.f);
  m.base_color[1] = 0.5f;
  m.base_color_texture.texture = 0;
  RenderScene s = textured_floor(m);
  s.textures = {constant_texture(0.5f, 0.5f, 1.f)};
  s.lights = {sun_from_above(2.f)};
  const RenderSettings settings = small_settings(8, 1, 1);
  const RenderResult r = render(s, settings);
  EXPECT_NEAR(region_mean(r.color, 0, 0, -1, -1, 0).mean, 0.5 / kPi * 2.0, 1e-5);
  EXPECT_NEAR(region_mean(r.color, 0, 0, -1, -1, 1).mean, 0.25 / kPi * 2.0, 1e-5);
  EXPECT_NEAR(region_mean(r.color, 0, 0, -1, -1, 2).mean, 1.0 / kPi * 2.0, 1e-5);
  // Without the texture stage only the factor is left: the analysis keeps the stage because it matters.
  EffectSet fx = analyze_effects(s, settings, false);
  ASSERT_TRUE(fx.textures);
  fx.textures = false;
  const RenderResult plain = render_with_effects(s, settings, fx);
  EXPECT_NEAR(region_mean(plain.color, 0, 0, -1, -1, 0).mean, 1.0 / kPi * 2.0, 1e-5);
}

TEST(RendererTextures, EmissiveTextureScalesEmission) {
  Material m = lambert(0.f, 1.f);
  m.emissive_strength = 3.f;
  m.emissive_texture.texture = 0;
  RenderScene s = textured_floor(m);
  s.textures = {constant_texture(0.5f, 0.25f, 0.f)};
  const RenderResult r = render(s, small_settings(8, 1, 0));
  EXPECT_NEAR(region_mean(r.color, 0, 0, -1, -1, 0).mean, 1.5, 1e-6);
  EXPECT_NEAR(region_mean(r.color, 0, 0, -1, -1, 1).mean, 0.75, 1e-6);
  EXPECT_EQ(region_mean(r.color, 0, 0, -1, -1, 2).mean, 0.0);
}

// A constant normal map tilting the normal by theta: a Lambertian floor lit from straight above then reflects
// a E cos(theta) / pi; a normal scale of 0 leaves the geometric normal.
TEST(RendererTextures, NormalMapTiltsTheShadingNormal) {
  const float theta = 0.5f;
  Material m = lambert(0.8f);
  m.normal_texture.texture = 0;
  RenderScene s = textured_floor(m);
  s.textures = {constant_texture(0.5f + 0.5f * std::sin(theta), 0.5f, 0.5f + 0.5f * std::cos(theta))};
  s.lights = {sun_from_above(3.f)};
  const RenderSettings settings = small_settings(8, 1, 1);
  const RenderResult r = render(s, settings);
  EXPECT_TRUE(r.statistics.effects.size() > 0);
  EXPECT_NEAR(region_mean(r.color).mean, 0.8 / kPi * 3.0 * std::cos(theta), 1e-4);
  s.materials[0].normal_scale = 0.f;
  EXPECT_FALSE(analyze_effects(s, settings, false).normal_mapping);
  const RenderResult flat = render(s, settings);
  EXPECT_NEAR(region_mean(flat.color).mean, 0.8 / kPi * 3.0, 1e-4);
}

TEST(TextureSampler, BilinearWithRepeatWrapping) {
  ImageRGBA t(2, 2);
  // Texels (x, y): (0,0) = 0, (1,0) = 1, (0,1) = 2, (1,1) = 3 in every channel.
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 4; ++c) t.pixels[4 * i + c] = float(i);
  EXPECT_FLOAT_EQ(sample_bilinear(t, 0.25f, 0.25f)[0], 0.f);  // texel centres are exact
  EXPECT_FLOAT_EQ(sample_bilinear(t, 0.75f, 0.25f)[0], 1.f);
  EXPECT_FLOAT_EQ(sample_bilinear(t, 0.25f, 0.75f)[0], 2.f);
  EXPECT_FLOAT_EQ(sample_bilinear(t, 0.5f, 0.25f)[0], 0.5f);  // halfway between two texels
  EXPECT_FLOAT_EQ(sample_bilinear(t, 1.25f, -0.75f)[0], 0.f);  // repeat in both directions
  EXPECT_FLOAT_EQ(sample_bilinear(t, 0.f, 0.25f)[0], 0.5f);    // the left border blends with the right column
  EXPECT_FLOAT_EQ(sample_bilinear(t, 0.f, 0.25f, true)[0], 0.5f);
  EXPECT_FLOAT_EQ(sample_bilinear(t, 0.25f, 0.f, true)[0], 0.f);  // clamped vertically: no wrap to row 1
  EXPECT_TRUE(std::isfinite(sample_bilinear(t, NAN, 1e30f)[0]));
}

}  // namespace
}  // namespace dacrt
