// The renderer's contract around the image: bad settings and scenes are refused with the field named, progress
// is reported with a strictly increasing fraction and can cancel, the statistics add up, and the alpha
// channel and AOVs mean what renderer.h says.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "render/renderer.h"
#include "render_test_support.h"
#include "scene/builtin_scenes.h"

namespace dacrt {
namespace {

using namespace render_testing;

/// Runs render() and returns the std::invalid_argument message ("" when nothing was thrown).
std::string invalid_argument_message(const RenderScene& scene, const RenderSettings& settings) {
  try {
    render(scene, settings);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RendererSettings, BadSettingsAreRefusedNamingTheField) {
  const RenderScene scene = make_cornell_box();
  struct Bad {
    const char* field;
    void (*spoil)(RenderSettings&);
  };
  const std::vector<Bad> cases = {
      {"width", [](RenderSettings& s) { s.width = 0; }},
      {"width", [](RenderSettings& s) { s.width = 16385; }},
      {"height", [](RenderSettings& s) { s.height = -3; }},
      {"spp", [](RenderSettings& s) { s.spp = 0; }},
      {"spp", [](RenderSettings& s) { s.spp = 65537; }},
      {"bounces", [](RenderSettings& s) { s.bounces = -1; }},
      {"bounces", [](RenderSettings& s) { s.bounces = 65; }},
      {"threads", [](RenderSettings& s) { s.threads = 0; }},
      {"method", [](RenderSettings& s) { s.method = "bvh"; }},
      {"camera", [](RenderSettings& s) { s.camera = 5; }},
      {"camera", [](RenderSettings& s) { s.camera = -2; }},
      {"environment", [](RenderSettings& s) { s.environment = {NAN, 0.f, 0.f}; }},
      {"environment", [](RenderSettings& s) { s.environment = {-1.f, 0.f, 0.f}; }},
      {"environment_map", [](RenderSettings& s) { s.environment_map = "/nonexistent/sky.exr"; }},
      {"dacrt", [](RenderSettings& s) { s.dacrt.bin_count = 0; }},
  };
  for (const Bad& bad : cases) {
    RenderSettings settings = small_settings(8, 1, 1);
    bad.spoil(settings);
    const std::string message = invalid_argument_message(scene, settings);
    EXPECT_EQ(message.rfind(bad.field, 0), 0u) << "field " << bad.field << ": '" << message << "'";
  }
}

TEST(RendererSettings, UnusableScenesAreSceneErrors) {
  RenderScene scene = make_cornell_box();
  scene.triangle_material.pop_back();
  EXPECT_THROW(render(scene, small_settings(8, 1, 1)), SceneError);
  scene = make_cornell_box();
  scene.triangle_material[0] = 999;
  EXPECT_THROW(render(scene, small_settings(8, 1, 1)), SceneError);
  scene = make_cornell_box();
  scene.materials[0].base_color_texture.texture = 3;
  EXPECT_THROW(render(scene, small_settings(8, 1, 1)), SceneError);
  scene = make_cornell_box();
  scene.mesh.positions[0].x = NAN;
  EXPECT_THROW(render(scene, small_settings(8, 1, 1)), SceneError);
  scene = make_cornell_box();
  scene.mesh.indices[4] = 1000000;  // caught before the analysis reads positions through it
  EXPECT_THROW(render(scene, small_settings(8, 1, 1)), SceneError);
  scene = make_cornell_box();
  scene.mesh.indices.clear();
  scene.triangle_material.clear();
  EXPECT_THROW(render(scene, small_settings(8, 1, 1)), SceneError);
  scene = make_cornell_box();
  scene.materials[0].ior = 0.f;
  EXPECT_THROW(render(scene, small_settings(8, 1, 1)), SceneError);
  scene = make_cornell_box();
  scene.lights.push_back(PunctualLight{});
  scene.lights.back().intensity = NAN;
  EXPECT_THROW(render(scene, small_settings(8, 1, 1)), SceneError);
  scene = make_cornell_box();
  scene.normals.pop_back();
  EXPECT_THROW(render(scene, small_settings(8, 1, 1)), SceneError);
}

TEST(RendererSettings, ProgressIsStrictlyIncreasingAndEndsAtOne) {
  std::vector<RenderProgress> seen;
  const RenderResult r = render(make_cornell_box(), small_settings(16, 2, 3), [&](const RenderProgress& p) {
    seen.push_back(p);
    return true;
  });
  ASSERT_GE(seen.size(), 2u + 2u * 4u);  // build, trace + shade per bounce, done
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_GT(seen[i].fraction, seen[i - 1].fraction) << i;
  EXPECT_EQ(seen.front().fraction, 0.0);
  EXPECT_EQ(seen.back().fraction, 1.0);
  EXPECT_EQ(seen.back().phase, "done");
  int traces = 0, shades = 0;
  for (const RenderProgress& p : seen) {
    traces += p.phase == "trace";
    shades += p.phase == "shade";
  }
  EXPECT_EQ(traces, 4);
  EXPECT_EQ(shades, 4);
  EXPECT_EQ(r.statistics.nonfinite_pixels, 0u);
}

TEST(RendererSettings, ProgressReturningFalseCancels) {
  for (int stop_at : {1, 3, 6}) {
    int calls = 0;
    EXPECT_THROW(render(make_cornell_box(), small_settings(16, 2, 3),
                        [&](const RenderProgress&) { return ++calls < stop_at; }),
                 RenderCancelled);
    EXPECT_EQ(calls, stop_at);
  }
}

TEST(RendererSettings, StatisticsAddUp) {
  RenderSettings settings = small_settings(16, 4, 3);
  const RenderResult r = render(make_cornell_box(), settings);
  const RenderStatistics& s = r.statistics;
  ASSERT_EQ(s.bounces.size(), 4u);
  EXPECT_EQ(s.bounces[0].primary_rays, 16u * 16u * 4u);
  EXPECT_EQ(s.bounces[0].closest.rays, 16u * 16u * 4u);
  uint64_t rays = 0;
  double trace = 0;
  for (const BounceStatistics& b : s.bounces) {
    rays += b.primary_rays + b.secondary_rays + b.shadow_rays;
    trace += b.trace_ms;
    EXPECT_EQ(b.closest.rays, b.primary_rays + b.secondary_rays);
    EXPECT_EQ(b.shadow.rays, b.shadow_rays);
    if (b.bounce > 0) {
      EXPECT_EQ(b.primary_rays, 0u);
      EXPECT_LE(b.secondary_rays, s.bounces[b.bounce - 1].primary_rays + s.bounces[b.bounce - 1].secondary_rays);
    }
    if (b.bounce < 3) {
      EXPECT_GT(b.shadow_rays, 0u);
    }
  }
  EXPECT_EQ(s.bounces[3].shadow_rays, 0u);  // no next-event estimation at the last vertex
  EXPECT_EQ(s.rays, rays);
  EXPECT_DOUBLE_EQ(s.trace_ms, trace);
  EXPECT_GT(s.rays_per_second, 0.0);
  EXPECT_GT(s.peak_rss_bytes, 1u << 20);
  EXPECT_GE(s.total_ms, s.trace_ms);
  EXPECT_EQ(s.nonfinite_pixels, 0u);
  EXPECT_EQ(s.nonfinite_contributions, 0u);
  EXPECT_EQ(s.max_depth, 3);
  EXPECT_GE(s.effects.size(), 9u);
}

// A floor seen straight down from height 2 fills the view: alpha 1, depth 2 (at the centre), normal +y,
// albedo its base colour. A sphere in an empty sky covers only the middle of the image.
TEST(RendererSettings, AlphaAndAovsDescribeTheFirstHit) {
  const float r = 50.f;
  Material m = lambert(0.25f);
  m.base_color[1] = 0.5f;
  RenderScene floor = scene_of(quad({-r, 0.f, -r}, {-r, 0.f, r}, {r, 0.f, r}, {r, 0.f, -r}), m);
  floor.cameras = {look({0.f, 2.f, 0.f}, {0.f, 0.f, 0.f}, 2.f, {0.f, 0.f, -1.f})};
  RenderSettings settings = small_settings(8, 2, 1);
  settings.aovs = true;
  settings.environment = {1.f, 1.f, 1.f};
  const RenderResult out = render(floor, settings);
  ASSERT_EQ(out.depth.width, 8);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      EXPECT_EQ(out.color.at(x, y)[3], 1.f);
      EXPECT_NEAR(out.depth.at(x, y)[0], 2.f, 2e-3f);
      EXPECT_NEAR(out.normal.at(x, y)[1], 1.f, 1e-6f);
      EXPECT_NEAR(out.albedo.at(x, y)[0], 0.25f, 1e-6f);
      EXPECT_NEAR(out.albedo.at(x, y)[1], 0.5f, 1e-6f);
    }
  }
  RenderScene sphere = scene_of(make_icosphere({0.f, 0.f, 0.f}, 1.f, 2), lambert(0.5f));
  sphere.cameras = {look({0.f, 0.f, 5.f}, {0.f, 0.f, 0.f}, 45.f)};
  const RenderResult ball = render(sphere, small_settings(32, 4, 1));
  EXPECT_EQ(ball.color.at(16, 16)[3], 1.f);
  EXPECT_EQ(ball.color.at(0, 0)[3], 0.f);
  EXPECT_TRUE(ball.albedo.pixels.empty());  // AOVs only on request
}

TEST(RendererSettings, DefaultCameraFramesASceneWithoutCameras) {
  RenderScene scene = make_cornell_box();
  scene.cameras.clear();
  const RenderResult r = render(scene, small_settings(16, 1, 0));
  EXPECT_GT(region_mean(r.color, 0, 0, -1, -1, 3).mean, 0.3);  // the room is in view
}

}  // namespace
}  // namespace dacrt
