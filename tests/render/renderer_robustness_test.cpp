// No NaN or Inf pixel on hard scenes: grazing and coincident lights, scenes scaled to 1e-4 and 1e4 (radiance
// does not depend on scale, so the image must not either), degenerate and needle triangles, broken vertex
// normals, extreme materials and emission.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "math/affine3.h"
#include "render/renderer.h"
#include "render_test_support.h"
#include "scene/builtin_scenes.h"
#include "scene/mesh_builders.h"

namespace dacrt {
namespace {

using namespace render_testing;

void expect_clean(const RenderResult& r, const char* what) {
  EXPECT_EQ(r.statistics.nonfinite_pixels, 0u) << what;
  EXPECT_EQ(r.statistics.nonfinite_contributions, 0u) << what;
  EXPECT_EQ(nonfinite_values(r.color), 0u) << what;
  for (float v : r.color.pixels) ASSERT_GE(v, 0.f) << what;
}

RenderScene scaled(RenderScene s, float scale) {
  s.mesh = transformed(s.mesh, Affine3f::scaling(scale));
  for (CameraPose& c : s.cameras) {
    c.eye = c.eye * scale;
    c.target = c.target * scale;
  }
  for (PunctualLight& l : s.lights) l.position = l.position * scale;
  return s;
}

// An area-lit room looks the same at every scale: the origin offsets must neither leak light through the
// corners of a 1e-4 room nor re-hit the surface (acne) in a 1e4 one.
TEST(RendererRobustness, CornellBoxLooksTheSameAtTinyAndHugeScales) {
  const RenderScene base = make_cornell_box();
  RenderSettings settings = small_settings(32, 8, 4);
  const RenderResult reference = render(base, settings);
  expect_clean(reference, "scale 1");
  for (float scale : {1e-4f, 1e4f}) {
    const RenderResult r = render(scaled(base, scale), settings);
    expect_clean(r, "scaled");
    for (int c = 0; c < 3; ++c) {
      const double z = z_score(region_mean(reference.color, 0, 0, -1, -1, c), region_mean(r.color, 0, 0, -1, -1, c));
      EXPECT_LT(std::fabs(z), 5.0) << "scale " << scale << ", channel " << c << ": "
                                   << region_mean(reference.color, 0, 0, -1, -1, c).mean << " vs "
                                   << region_mean(r.color, 0, 0, -1, -1, c).mean;
    }
  }
}

TEST(RendererRobustness, GrazingAndCoincidentLights) {
  const float r = 10.f;
  RenderScene s = scene_of(quad({-r, 0.f, -r}, {-r, 0.f, r}, {r, 0.f, r}, {r, 0.f, -r}), lambert(0.7f));
  add_part(s, make_box({{-1.f, 0.f, -1.f}, {1.f, 1.f, 1.f}}), lambert(0.5f));
  PunctualLight parallel_sun;
  parallel_sun.type = PunctualLight::Type::directional;
  parallel_sun.direction = {1.f, 0.f, 0.f};  // exactly in the floor's plane
  PunctualLight grazing_sun = parallel_sun;
  grazing_sun.direction = {1.f, -1e-7f, 0.f};
  PunctualLight on_floor;  // a point light lying on the floor
  on_floor.position = {3.f, 0.f, 0.f};
  on_floor.intensity = 5.f;
  PunctualLight spot_in_wall;  // a spot inside the box's face, pointing along it
  spot_in_wall.type = PunctualLight::Type::spot;
  spot_in_wall.position = {1.f, 0.5f, 0.f};
  spot_in_wall.direction = {0.f, 0.f, 1.f};
  spot_in_wall.inner_cone_angle = 0.3f;
  spot_in_wall.outer_cone_angle = 0.3f;  // equal angles: the falloff's divisor is guarded
  spot_in_wall.intensity = 4.f;
  s.lights = {parallel_sun, grazing_sun, on_floor, spot_in_wall};
  // A camera skimming the floor, and one looking straight down at it.
  s.cameras = {look({-9.f, 1e-3f, 0.f}, {9.f, 0.f, 0.f}, 30.f), look({0.f, 5.f, 0.01f}, {0.f, 0.f, 0.f}, 60.f)};
  for (int camera : {0, 1}) {
    RenderSettings settings = small_settings(32, 4, 3);
    settings.camera = camera;
    const RenderResult out = render(s, settings);
    expect_clean(out, "grazing");
    EXPECT_GT(region_mean(out.color).mean, 0.0);
  }
}

TEST(RendererRobustness, DegenerateAndNeedleTriangles) {
  RenderScene s = make_cornell_box();
  TriangleMesh junk;
  junk.add_triangle({0.f, 1.f, 0.f}, {0.f, 1.f, 0.f}, {0.f, 1.f, 0.f});       // a point
  junk.add_triangle({-0.5f, 1.f, 0.f}, {0.f, 1.f, 0.f}, {0.5f, 1.f, 0.f});    // collinear
  junk.add_triangle({-0.9f, 0.5f, 0.f}, {0.9f, 0.5f, 0.f}, {0.9f, 0.5f + 1e-7f, 1e-7f});  // a needle
  junk.add_triangle({0.f, 1e-30f, 0.f}, {1e-30f, 0.f, 0.f}, {0.f, 0.f, 1e-30f});  // denormal-sized
  Material glowing = lambert(0.5f, 5.f);
  add_part(s, junk, glowing);  // degenerate emitters must not enter light sampling with zero area
  s.normals.resize(s.mesh.positions.size(), Vec3f{0.f, 1.f, 0.f});
  const RenderResult out = render(s, small_settings(32, 4, 4));
  expect_clean(out, "degenerate");
}

TEST(RendererRobustness, BrokenVertexNormals) {
  RenderScene s = make_cornell_box();
  for (size_t i = 0; i < s.normals.size(); ++i) {
    switch (i % 4) {
      case 0: s.normals[i] = {0.f, 0.f, 0.f}; break;                        // zero
      case 1: s.normals[i] = -s.normals[i]; break;                          // flipped
      case 2: s.normals[i] = {std::numeric_limits<float>::quiet_NaN(), 0.f, 0.f}; break;
      default: s.normals[i] = normalize(s.normals[i] + Vec3f{3.f, 0.f, 0.f}); break;  // strongly tilted
    }
  }
  expect_clean(render(s, small_settings(32, 4, 4)), "normals");
}

TEST(RendererRobustness, ExtremeMaterialsAndEmission) {
  RenderScene s = make_cornell_box();
  ASSERT_GE(s.materials.size(), 4u);
  s.materials[0].metallic = 1.f;
  s.materials[0].roughness = 0.0317f;  // alpha just above the mirror threshold: a huge but finite D
  s.materials[1].transmission = 1.f;
  s.materials[1].ior = 1000.f;
  s.materials[1].roughness = 0.f;
  s.materials[2].transmission = 1.f;
  s.materials[2].ior = 1e-3f;
  s.materials[3].base_color[0] = 7.f;  // out of glTF's range: held at 1
  for (Material& m : s.materials) {
    if (m.is_emissive()) m.emissive_strength = 1e20f;
  }
  const RenderResult out = render(s, small_settings(32, 4, 6));
  expect_clean(out, "extreme");
  EXPECT_GT(region_mean(out.color).mean, 1e10);
}

TEST(RendererRobustness, CameraInsideAClosedGlassObject) {
  Material glass;
  glass.metallic = 0.f;
  glass.roughness = 0.2f;
  glass.transmission = 1.f;
  RenderScene s = scene_of(make_icosphere({0.f, 0.f, 0.f}, 1.f, 2), glass, true);
  s.cameras = {look({0.f, 0.f, 0.f}, {0.f, 0.f, -1.f}, 90.f)};
  RenderSettings settings = small_settings(24, 4, 12);
  settings.environment = {1.f, 0.5f, 0.25f};
  const RenderResult out = render(s, settings);
  expect_clean(out, "inside glass");
  EXPECT_GT(region_mean(out.color).mean, 0.05);
}

}  // namespace
}  // namespace dacrt
