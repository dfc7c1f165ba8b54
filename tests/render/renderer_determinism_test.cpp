// Same seed, same image bit for bit: across runs, thread counts, wave sizes and the tracing methods whose hits
// are identical (afra, ours, naive); Embree (whose hits differ on a few rays at shared edges) within noise.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "render/renderer.h"
#include "render_test_support.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_render_scene_loader.h"

namespace dacrt {
namespace {

using namespace render_testing;

RenderSettings cornell_settings(const std::string& method) {
  RenderSettings s = small_settings(32, 4, 4);
  s.method = method;
  s.seed = 11;
  return s;
}

TEST(RendererDeterminism, SameSeedGivesBitIdenticalImagesAndAnotherSeedDoesNot) {
  const RenderScene scene = make_cornell_box();
  const RenderResult a = render(scene, cornell_settings("ours"));
  const RenderResult b = render(scene, cornell_settings("ours"));
  EXPECT_TRUE(bit_identical(a.color, b.color));
  RenderSettings other = cornell_settings("ours");
  other.seed = 12;
  const RenderResult c = render(scene, other);
  EXPECT_FALSE(bit_identical(a.color, c.color));
  // ... but only by noise.
  EXPECT_LT(std::fabs(z_score(region_mean(a.color), region_mean(c.color))), 4.0);
}

TEST(RendererDeterminism, ThreadCountDoesNotChangeTheImage) {
  const RenderScene scene = make_cornell_box();
  RenderSettings one = cornell_settings("ours");
  RenderSettings two = one;
  two.threads = 2;
  RenderSettings three = one;
  three.threads = 3;
  const RenderResult a = render(scene, one);
  EXPECT_TRUE(bit_identical(a.color, render(scene, two).color));
  EXPECT_TRUE(bit_identical(a.color, render(scene, three).color));
}

TEST(RendererDeterminism, WaveSizeDoesNotChangeTheImage) {
  const RenderScene scene = make_cornell_box();
  RenderSettings whole = cornell_settings("afra");
  whole.aovs = true;
  RenderSettings pieces = whole;
  pieces.max_paths_per_wave = 1000;  // 32*32*4 paths in 5 waves, cutting through sample passes
  const RenderResult a = render(scene, whole);
  const RenderResult b = render(scene, pieces);
  EXPECT_EQ(a.statistics.waves, 1u);
  EXPECT_EQ(b.statistics.waves, 5u);
  EXPECT_TRUE(bit_identical(a.color, b.color));
  EXPECT_TRUE(bit_identical(a.albedo, b.albedo));
  EXPECT_TRUE(bit_identical(a.depth, b.depth));
  // Every kind of ray is counted once whatever the split.
  ASSERT_EQ(a.statistics.bounces.size(), b.statistics.bounces.size());
  for (size_t i = 0; i < a.statistics.bounces.size(); ++i) {
    EXPECT_EQ(a.statistics.bounces[i].secondary_rays, b.statistics.bounces[i].secondary_rays);
    EXPECT_EQ(a.statistics.bounces[i].shadow_rays, b.statistics.bounces[i].shadow_rays);
    EXPECT_EQ(a.statistics.bounces[i].closest.rays, b.statistics.bounces[i].closest.rays);
  }
}

TEST(RendererDeterminism, AfraOursAndNaiveGiveBitIdenticalImages) {
  const RenderScene scene = make_cornell_box();
  const RenderResult ours = render(scene, cornell_settings("ours"));
  const RenderResult afra = render(scene, cornell_settings("afra"));
  const RenderResult naive = render(scene, cornell_settings("naive"));
  EXPECT_TRUE(bit_identical(ours.color, afra.color));
  EXPECT_TRUE(bit_identical(ours.color, naive.color));
  EXPECT_EQ(ours.statistics.rays, afra.statistics.rays);
  EXPECT_GT(ours.statistics.rays, 32u * 32u * 4u);
}

TEST(RendererDeterminism, EmbreeAgreesWithinNoise) {
  const RenderScene scene = make_cornell_box();
  RenderSettings settings = cornell_settings("ours");
  settings.spp = 8;
  const RenderResult ours = render(scene, settings);
  settings.method = "embree";
  const RenderResult embree = render(scene, settings);
  EXPECT_LT(std::fabs(z_score(region_mean(ours.color), region_mean(embree.color))), 4.0);
  // Most camera rays hit exactly the same triangle at the same point, so most first bounces agree.
  size_t same = 0;
  for (size_t i = 0; i < ours.color.pixels.size(); i += 4) same += ours.color.pixels[i + 3] == embree.color.pixels[i + 3];
  EXPECT_GT(same, ours.color.pixel_count() * 95 / 100);
}

// A scene with every stage (refraction, alpha continuations in camera and shadow rays, textures, normal
// maps, punctual and area lights, a sky) through every parallel pass: threads, wave splits and the
// identical-hit methods must still agree bit for bit.
TEST(RendererDeterminism, EveryStageIsDeterministic) {
  const RenderScene scene = kitchen_sink_scene(make_cornell_box());
  RenderSettings settings = small_settings(32, 4, 6);
  settings.environment = {0.2f, 0.3f, 0.4f};
  settings.aovs = true;
  const RenderResult base = render(scene, settings);
  for (const EffectDecision& d : base.statistics.effects) {
    if (d.name != "aovs") {
      EXPECT_TRUE(d.enabled) << d.name << ": " << d.reason;
    }
  }
  uint64_t refracted = 0, continued = 0;
  for (const BounceStatistics& b : base.statistics.bounces) {
    refracted += b.refraction_rays;
    continued += b.continuation_rays;
  }
  EXPECT_GT(refracted, 0u);
  EXPECT_GT(continued, 0u);
  EXPECT_EQ(base.statistics.nonfinite_pixels, 0u);
  EXPECT_EQ(base.statistics.nonfinite_contributions, 0u);

  RenderSettings threads = settings;
  threads.threads = 2;
  RenderSettings waves = settings;
  waves.max_paths_per_wave = 777;
  RenderSettings afra = settings;
  afra.method = "afra";
  RenderSettings naive = settings;
  naive.method = "naive";
  for (const RenderSettings* other : {&threads, &waves, &afra, &naive}) {
    const RenderResult r = render(scene, *other);
    EXPECT_TRUE(bit_identical(base.color, r.color)) << other->method << " threads " << other->threads << " wave "
                                                    << other->max_paths_per_wave;
    EXPECT_TRUE(bit_identical(base.normal, r.normal));
    EXPECT_TRUE(bit_identical(base.depth, r.depth));
  }
}

// The real scanned bunny (69,630 triangles): afra and ours agree bit for bit, Embree within noise.
TEST(RendererDeterminism, BunnyImagesAgreeAcrossMethods) {
  const std::string dir = DACRT_SHARED_SCENES_DIR;
  const std::string path = dir + "/bunny.glb";
  if (!std::ifstream(path).good()) GTEST_SKIP() << path << " is absent";
  RenderScene scene = load_render_scene(path);
  PunctualLight sun;
  sun.type = PunctualLight::Type::directional;
  sun.direction = normalize(Vec3f{-0.4f, -1.f, -0.3f});
  sun.intensity = 3.f;
  scene.lights.push_back(sun);
  RenderSettings settings = small_settings(48, 4, 3);
  settings.environment = {0.5f, 0.6f, 0.8f};
  const RenderResult ours = render(scene, settings);
  settings.method = "afra";
  const RenderResult afra = render(scene, settings);
  EXPECT_TRUE(bit_identical(ours.color, afra.color));
  EXPECT_GT(region_mean(ours.color, 0, 0, -1, -1, 3).mean, 0.05);  // the bunny is in view
  EXPECT_EQ(ours.statistics.nonfinite_pixels, 0u);
  settings.method = "embree";
  const RenderResult embree = render(scene, settings);
  EXPECT_LT(std::fabs(z_score(region_mean(ours.color), region_mean(embree.color))), 4.0);
}

}  // namespace
}  // namespace dacrt
