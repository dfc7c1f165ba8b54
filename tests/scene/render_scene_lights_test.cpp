// load_render_scene's KHR_lights_punctual lights and perspective cameras, placed by their nodes.

#include "scene/gltf_render_scene_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "render_scene_test_support.h"

namespace dacrt {
namespace {

using nlohmann::json;
using scene_testing::expect_near;
using scene_testing::GltfWriter;
using scene_testing::TempDir;
using scene_testing::unit_triangle;
namespace st = scene_testing;
using namespace render_scene_testing;

// ---- Lights and cameras

TEST(RenderSceneLoader, PlacesPunctualLightsByTheirNodes) {
  TempDir dir;
  GltfWriter w;
  const int mesh = w.add_mesh(w.add_positions(unit_triangle()));
  w.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  w.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "point"}, {"name", "bulb"}, {"color", {1.0, 0.5, 0.25}}, {"intensity", 20.0}, {"range", 8.0}},
      {{"type", "spot"}, {"intensity", 3.0}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}},
      {{"type", "directional"}, {"intensity", 2.5}}};
  const double h = std::sqrt(0.5);
  auto light = [](int index) { return json{{"KHR_lights_punctual", {{"light", index}}}}; };
  // The spot is a child of a translated, scaled parent; a quarter turn about -x points its -z down to -y.
  const int spot = w.add_node({{"extensions", light(1)}, {"rotation", {-h, 0.0, 0.0, h}}, {"translation", {0.0, 1.0, 0.0}}});
  const int parent = w.add_node({{"translation", {5.0, 0.0, 0.0}}, {"scale", {2.0, 2.0, 2.0}}, {"children", {spot}}});
  // A quarter turn about +y sends -z to -x.
  const int sun = w.add_node({{"extensions", light(2)}, {"rotation", {0.0, h, 0.0, h}}});
  const int bulb = w.add_node({{"extensions", light(0)}, {"translation", {1.0, 2.0, 3.0}}});
  w.set_scene({w.add_node({{"mesh", mesh}}), bulb, parent, sun});
  const RenderScene s = load_render_scene(w.write_embedded(dir, "lights.gltf"));
  EXPECT_TRUE(s.warnings.empty()) << all_warnings(s);
  ASSERT_EQ(s.lights.size(), 3u);
  const PunctualLight& p = s.lights[0];
  EXPECT_EQ(p.type, PunctualLight::Type::point);
  EXPECT_EQ(p.name, "bulb");
  expect_near(p.position, {1, 2, 3});
  expect_near(p.color, {1, 0.5f, 0.25f});
  EXPECT_FLOAT_EQ(p.intensity, 20.f);
  EXPECT_FLOAT_EQ(p.range, 8.f);
  const PunctualLight& spot_light = s.lights[1];
  EXPECT_EQ(spot_light.type, PunctualLight::Type::spot);
  expect_near(spot_light.position, {5, 2, 0});
  expect_near(spot_light.direction, {0, -1, 0});
  EXPECT_FLOAT_EQ(spot_light.inner_cone_angle, 0.2f);
  EXPECT_FLOAT_EQ(spot_light.outer_cone_angle, 0.6f);
  EXPECT_FLOAT_EQ(spot_light.intensity, 3.f) << "the node's scale does not change the light";
  EXPECT_EQ(spot_light.range, 0.f) << "no range: infinite";
  const PunctualLight& d = s.lights[2];
  EXPECT_EQ(d.type, PunctualLight::Type::directional);
  expect_near(d.direction, {-1, 0, 0});
  EXPECT_NEAR(length(d.direction), 1.f, 1e-6f);
}

TEST(RenderSceneLoader, RepairsOrRefusesBadLights) {
  TempDir dir;
  GltfWriter w;
  const int mesh = w.add_mesh(w.add_positions(unit_triangle()));
  w.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "spot"}, {"spot", {{"innerConeAngle", 0.9}, {"outerConeAngle", 0.5}}}},
      {{"type", "area"}}};
  auto light = [](int index) { return json{{"extensions", {{"KHR_lights_punctual", {{"light", index}}}}}}; };
  w.set_scene({w.add_node({{"mesh", mesh}}), w.add_node(light(0)), w.add_node(light(1))});
  const RenderScene s = load_render_scene(w.write_embedded(dir, "repair.gltf"));
  ASSERT_EQ(s.lights.size(), 1u) << "the unknown type is skipped";
  EXPECT_LT(s.lights[0].inner_cone_angle, s.lights[0].outer_cone_angle);
  EXPECT_FLOAT_EQ(s.lights[0].outer_cone_angle, 0.5f);
  EXPECT_TRUE(any_warning_contains(s, "innerConeAngle")) << all_warnings(s);
  EXPECT_TRUE(any_warning_contains(s, "'area'")) << all_warnings(s);

  w.doc["nodes"][1]["extensions"]["KHR_lights_punctual"]["light"] = 5;
  const std::string message = scene_error([&] { load_render_scene(w.write_embedded(dir, "range.gltf")); });
  EXPECT_NE(message.find("node 1 uses light 5, out of range"), std::string::npos) << message;
}

TEST(RenderSceneLoader, ReadsPerspectiveCamerasInNodeOrder) {
  TempDir dir;
  GltfWriter w;
  const int mesh = w.add_mesh(w.add_positions(unit_triangle()));
  w.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}},
                      {{"type", "orthographic"}, {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.1}, {"zfar", 10.0}}}},
                      {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.1}}}}};
  const double h = std::sqrt(0.5);
  w.set_scene({w.add_node({{"mesh", mesh}}), w.add_node({{"camera", 2}, {"translation", {0.0, 0.0, 5.0}}}),
               w.add_node({{"camera", 1}}),
               w.add_node({{"camera", 0}, {"translation", {3.0, 0.0, 0.0}}, {"rotation", {0.0, h, 0.0, h}}})});
  const RenderScene s = load_render_scene(w.write_embedded(dir, "cameras.gltf"));
  ASSERT_EQ(s.cameras.size(), 2u) << "the orthographic camera is not collected";
  expect_near(s.cameras[0].eye, {0, 0, 5});
  expect_near(normalize(s.cameras[0].target - s.cameras[0].eye), {0, 0, -1});
  EXPECT_NEAR(s.cameras[0].vertical_fov_degrees, 180.0 / std::numbers::pi, 1e-4);
  expect_near(s.cameras[1].eye, {3, 0, 0});
  expect_near(normalize(s.cameras[1].target - s.cameras[1].eye), {-1, 0, 0});
  EXPECT_NEAR(s.cameras[1].vertical_fov_degrees, 0.5 * 180.0 / std::numbers::pi, 1e-4);
}

}  // namespace
}  // namespace dacrt
