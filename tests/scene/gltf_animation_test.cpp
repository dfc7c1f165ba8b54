// Node animation in load_render_scene (RenderSceneOptions::animation_time): translation, rotation and scale
// channels pose the nodes at a time, children move with their parents, the first animation is the default
// and others are named or numbered; malformed animations are refused naming the file, animation and channel.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "render_scene_test_support.h"
#include "scene/gltf_render_scene_loader.h"

namespace dacrt {
namespace {

using namespace render_scene_testing;  // json, GltfWriter, TempDir, st:: (scene_test_support.h)

/// The unit triangle in a node animated by one channel (`path`, keyframes `times` -> `values`), plus a child
/// node with a second copy of the mesh translated by (0, 0, 5) under it.
struct AnimatedFile {
  GltfWriter w = triangle_with_material(json::object());
  int add_float_accessor(const std::vector<float>& values, const std::string& type, size_t per_element) {
    return w.add_accessor(w.add_view(values.data(), values.size() * 4), st::kFloat, values.size() / per_element, type);
  }
  void animate(const std::string& path, const std::vector<float>& times, const std::vector<float>& values,
               const std::string& interpolation = "LINEAR", const std::string& name = "move", int node = 0) {
    const size_t per = path == "rotation" ? 4 : 3;
    json sampler = {{"input", add_float_accessor(times, "SCALAR", 1)},
                    {"output", add_float_accessor(values, per == 4 ? "VEC4" : "VEC3", per)},
                    {"interpolation", interpolation}};
    w.doc["animations"].push_back({{"name", name},
                                   {"samplers", {sampler}},
                                   {"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", path}}}}}}});
  }
  RenderScene load(std::optional<double> time, const std::string& animation = "") {
    TempDir dir;
    RenderSceneOptions options;
    options.animation_time = time;
    options.animation = animation;
    return load_render_scene(w.write_embedded(dir, "animated.gltf"), options);
  }
  AnimatedFile() {
    const int child = w.add_node({{"mesh", 0}, {"translation", {0.0, 0.0, 5.0}}});
    w.doc["nodes"][0]["children"] = {child};
  }
};

TEST(GltfAnimation, TranslationChannelMovesTheNodeAndItsChildren) {
  AnimatedFile f;
  f.animate("translation", {0.f, 2.f}, {0.f, 0.f, 0.f, 4.f, 0.f, 0.f});
  const RenderScene still = f.load(std::nullopt);
  EXPECT_TRUE(any_warning_contains(still, "shows the nodes at their static transforms")) << all_warnings(still);
  for (const auto& [time, x] : std::vector<std::pair<double, float>>{{0.0, 0.f}, {0.5, 1.f}, {2.0, 4.f}, {9.0, 4.f}}) {
    const RenderScene s = f.load(time);
    ASSERT_EQ(s.mesh.triangle_count(), 2u);
    EXPECT_FLOAT_EQ(s.mesh.vertex(0, 0).x, x) << "t = " << time;
    EXPECT_FLOAT_EQ(s.mesh.vertex(1, 0).x, x) << "the child follows, t = " << time;
    EXPECT_FLOAT_EQ(s.mesh.vertex(1, 0).z, 5.f);
    EXPECT_FALSE(any_warning_contains(s, "static transforms")) << all_warnings(s);
  }
}

TEST(GltfAnimation, RotationChannelSlerpsAndStepHoldsScale) {
  AnimatedFile f;
  // 0 to 90 degrees about z: at t = 0.5, 45 degrees, so (1, 0, 0) goes to (cos 45, sin 45, 0).
  const float s = float(std::sin(M_PI / 4)), c = float(std::cos(M_PI / 4));
  f.animate("rotation", {0.f, 1.f}, {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, s, c});
  RenderScene r = f.load(0.5);
  EXPECT_NEAR(r.mesh.vertex(0, 1).x, std::cos(M_PI / 4), 1e-6);
  EXPECT_NEAR(r.mesh.vertex(0, 1).y, std::sin(M_PI / 4), 1e-6);
  AnimatedFile g;
  g.animate("scale", {0.f, 1.f}, {1.f, 1.f, 1.f, 3.f, 3.f, 3.f}, "STEP");
  EXPECT_FLOAT_EQ(g.load(0.99).mesh.vertex(0, 1).x, 1.f);
  EXPECT_FLOAT_EQ(g.load(1.0).mesh.vertex(0, 1).x, 3.f);
}

TEST(GltfAnimation, AnimationsAreChosenByIndexOrName) {
  AnimatedFile f;
  f.animate("translation", {0.f, 1.f}, {0.f, 0.f, 0.f, 1.f, 0.f, 0.f}, "LINEAR", "walk");
  f.animate("translation", {0.f, 1.f}, {0.f, 0.f, 0.f, 0.f, 2.f, 0.f}, "LINEAR", "jump");
  EXPECT_FLOAT_EQ(f.load(1.0).mesh.vertex(0, 0).x, 1.f);
  EXPECT_FLOAT_EQ(f.load(1.0, "jump").mesh.vertex(0, 0).y, 2.f);
  EXPECT_FLOAT_EQ(f.load(1.0, "1").mesh.vertex(0, 0).y, 2.f);
  const std::string error = scene_error([&] { f.load(1.0, "run"); });
  EXPECT_NE(error.find("no animation 'run' (the file has 0 'walk', 1 'jump')"), std::string::npos) << error;
}

TEST(GltfAnimation, MalformedAnimationsAreRefusedNamingTheChannel) {
  {
    AnimatedFile f;
    f.animate("translation", {0.f, 1.f}, {0, 0, 0, 1, 0, 0}, "LINEAR", "move", 7);
    const std::string e = scene_error([&] { f.load(0.0); });
    EXPECT_NE(e.find("animation 0 ('move') channel 0 targets node 7, out of range (the file has 2 nodes)"),
              std::string::npos) << e;
  }
  {
    AnimatedFile f;
    f.animate("translation", {0.f, 1.f, 1.f}, {0, 0, 0, 1, 0, 0, 2, 0, 0});
    const std::string e = scene_error([&] { f.load(0.0); });
    EXPECT_NE(e.find("keyframe times do not increase: 1.000000 then 1.000000 (keys 1 and 2)"), std::string::npos) << e;
  }
  {
    AnimatedFile f;
    f.animate("translation", {0.f, 1.f}, {0, 0, 0, 1, 0, 0}, "CUBICSPLINE");
    const std::string e = scene_error([&] { f.load(0.0); });
    EXPECT_NE(e.find("2 output values for 2 keyframes (CUBICSPLINE needs 3 per key)"), std::string::npos) << e;
  }
  {
    AnimatedFile f;
    f.animate("translation", {0.f, 1.f}, {0, 0, 0, 1, 0, 0}, "SMOOTH");
    EXPECT_NE(scene_error([&] { f.load(0.0); }).find("unknown interpolation 'SMOOTH'"), std::string::npos);
  }
  {
    AnimatedFile f;
    f.w.doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    f.animate("translation", {0.f, 1.f}, {0, 0, 0, 1, 0, 0});
    EXPECT_NE(scene_error([&] { f.load(0.0); }).find("whose transform is a matrix"), std::string::npos);
  }
  {
    AnimatedFile f;
    f.animate("rotation", {0.f}, {0, 0, 0, 0});
    EXPECT_NE(scene_error([&] { f.load(0.0); }).find("keyframe 0 is a zero rotation quaternion"), std::string::npos);
  }
  {
    AnimatedFile f;  // a file without animations, asked for a time
    EXPECT_NE(scene_error([&] { f.load(0.0); }).find("no animation '0' (the file has none)"), std::string::npos);
  }
}

}  // namespace
}  // namespace dacrt

namespace dacrt {
namespace {

// CesiumMilkTruck (../shared/scenes/animated/): one animation turning the two wheel nodes about their axles.
// Between two times the wheels' vertices move and keep their centre and their distances to it (a rotation);
// the body does not move.
TEST(GltfAnimation, CesiumMilkTruckTurnsItsWheelsAboutTheirAxles) {
  const std::string path = std::string(DACRT_SHARED_SCENES_DIR) + "/animated/CesiumMilkTruck/CesiumMilkTruck.gltf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (no shared scenes)";
  RenderSceneOptions at0, at1;
  at0.animation_time = 0.0;
  at1.animation_time = 0.5;
  const RenderScene a = load_render_scene(path, at0), b = load_render_scene(path, at1);
  ASSERT_EQ(a.mesh.positions.size(), b.mesh.positions.size());
  int wheels = -1;
  for (size_t m = 0; m < a.materials.size(); ++m) {
    if (a.materials[m].name == "wheels") wheels = int(m);
  }
  ASSERT_GE(wheels, 0);
  std::vector<char> on_wheel(a.mesh.positions.size(), 0);
  for (size_t t = 0; t < a.mesh.triangle_count(); ++t) {
    if (int(a.triangle_material[t]) != wheels) continue;
    for (int k = 0; k < 3; ++k) on_wheel[a.mesh.indices[3 * t + size_t(k)]] = 1;
  }
  size_t moved = 0;
  for (size_t v = 0; v < a.mesh.positions.size(); ++v) {
    const float d = length(a.mesh.positions[v] - b.mesh.positions[v]);
    if (!on_wheel[v]) {
      ASSERT_EQ(d, 0.f) << "body vertex " << v << " moved";
      continue;
    }
    moved += d > 1e-3f;
  }
  EXPECT_GT(moved, 100u) << "the wheels turn";
  // A turn about the axles keeps round wheels where they are: their bounds stay (within the tread's bevels),
  // which a translation or a turn about any other axis would not.
  BBox3f box_a, box_b;
  for (size_t v = 0; v < a.mesh.positions.size(); ++v) {
    if (!on_wheel[v]) continue;
    box_a.extend(a.mesh.positions[v]);
    box_b.extend(b.mesh.positions[v]);
  }
  const float size = length(box_a.hi - box_a.lo);
  EXPECT_LT(length(box_a.lo - box_b.lo), 0.02f * size);
  EXPECT_LT(length(box_a.hi - box_b.hi), 0.02f * size);
}

}  // namespace
}  // namespace dacrt
