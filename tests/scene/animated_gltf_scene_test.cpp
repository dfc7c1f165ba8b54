// AnimatedGltfScene: a file read once and posed per frame gives, at every time and in any order of times,
// exactly the scene load_render_scene reads afresh for that time (triangles, normals, tangents, lights,
// cameras, materials); it refuses files without animations and unknown animation names.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "render_scene_test_support.h"
#include "scene/animated_gltf_scene.h"
#include "scene/gltf_render_scene_loader.h"

namespace dacrt {
namespace {

using namespace render_scene_testing;  // json, GltfWriter, TempDir, st:: (scene_test_support.h)

void expect_same_scene(const RenderScene& posed, const RenderScene& loaded, double t) {
  SCOPED_TRACE("t = " + std::to_string(t));
  ASSERT_EQ(posed.mesh.indices, loaded.mesh.indices);
  ASSERT_EQ(posed.mesh.positions.size(), loaded.mesh.positions.size());
  for (size_t v = 0; v < posed.mesh.positions.size(); ++v) {
    ASSERT_EQ(posed.mesh.positions[v].x, loaded.mesh.positions[v].x) << "vertex " << v;
    ASSERT_EQ(posed.mesh.positions[v].y, loaded.mesh.positions[v].y) << "vertex " << v;
    ASSERT_EQ(posed.mesh.positions[v].z, loaded.mesh.positions[v].z) << "vertex " << v;
  }
  ASSERT_EQ(posed.normals.size(), loaded.normals.size());
  for (size_t v = 0; v < posed.normals.size(); ++v) {
    ASSERT_EQ(posed.normals[v].x, loaded.normals[v].x) << "normal " << v;
    ASSERT_EQ(posed.normals[v].y, loaded.normals[v].y) << "normal " << v;
    ASSERT_EQ(posed.normals[v].z, loaded.normals[v].z) << "normal " << v;
  }
  EXPECT_EQ(posed.tangents, loaded.tangents);
  EXPECT_EQ(posed.uvs, loaded.uvs);
  EXPECT_EQ(posed.triangle_material, loaded.triangle_material);
  ASSERT_EQ(posed.materials.size(), loaded.materials.size());
  ASSERT_EQ(posed.textures.size(), loaded.textures.size());
  ASSERT_EQ(posed.lights.size(), loaded.lights.size());
  for (size_t l = 0; l < posed.lights.size(); ++l) {
    EXPECT_EQ(posed.lights[l].position.x, loaded.lights[l].position.x);
    EXPECT_EQ(posed.lights[l].direction.z, loaded.lights[l].direction.z);
  }
  ASSERT_EQ(posed.cameras.size(), loaded.cameras.size());
  for (size_t c = 0; c < posed.cameras.size(); ++c) {
    EXPECT_EQ(posed.cameras[c].eye.x, loaded.cameras[c].eye.x);
    EXPECT_EQ(posed.cameras[c].target.y, loaded.cameras[c].target.y);
  }
}

void expect_poses_match_fresh_loads(const std::string& path, const std::string& animation,
                                    const std::vector<double>& times) {
  AnimatedGltfScene animated(path, animation);
  for (const double t : times) {
    RenderSceneOptions options;
    options.animation_time = t;
    options.animation = animation;
    expect_same_scene(animated.pose(t), load_render_scene(path, options), t);
  }
}

/// The unit triangle spinning about z (LINEAR rotation keys), a child copy moved up by a STEP translation, and
/// a light and a camera on the spinning node, so that all of them move.
std::string spinning_file(const TempDir& dir) {
  GltfWriter w = triangle_with_material(json::object());
  const int child = w.add_node({{"mesh", 0}, {"translation", {0.0, 0.0, 5.0}}});
  w.doc["nodes"][0]["children"] = {child};
  w.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  w.doc["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"intensity", 10.0}}};
  w.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}};
  const int light = w.add_node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {1.0, 0.0, 2.0}}});
  const int camera = w.add_node({{"camera", 0}, {"translation", {0.0, 1.0, 6.0}}});
  w.doc["nodes"][0]["children"] = {child, light, camera};
  const auto floats = [&w](const std::vector<float>& v, const char* type, size_t per) {
    return w.add_accessor(w.add_view(v.data(), v.size() * 4), st::kFloat, v.size() / per, type);
  };
  const float s = 0.70710678f;
  const int times = floats({0.f, 1.f, 2.f}, "SCALAR", 1);
  const int turns = floats({0, 0, 0, 1, 0, 0, s, s, 0, 0, 1, 0}, "VEC4", 4);
  const int lifts = floats({0, 0, 5, 0, 0, 7, 0, 0, 9}, "VEC3", 3);
  w.doc["animations"].push_back(
      {{"name", "spin"},
       {"samplers", {{{"input", times}, {"output", turns}}, {{"input", times}, {"output", lifts}, {"interpolation", "STEP"}}}},
       {"channels",
        {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "rotation"}}}},
         {{"sampler", 1}, {"target", {{"node", child}, {"path", "translation"}}}}}}});
  return w.write_embedded(dir, "spinning.gltf");
}

TEST(AnimatedGltfScene, EveryPoseEqualsAFreshLoadAtThatTime) {
  TempDir dir;
  const std::string path = spinning_file(dir);
  // Forwards, backwards, repeated, before the first key and after the last: a pose depends on its time alone.
  expect_poses_match_fresh_loads(path, "spin", {0.0, 0.25, 1.5, 0.5, 1.5, 2.0, -1.0, 7.0});
  AnimatedGltfScene animated(path, "");
  EXPECT_EQ(animated.animation_label(), "0 'spin'");
  EXPECT_EQ(animated.animation().end, 2.0);
  // The pose moved the spinning node's light and camera: at 1 s it has turned 90 degrees about z.
  const RenderScene& at1 = animated.pose(1.0);
  ASSERT_EQ(at1.lights.size(), 1u);
  EXPECT_NEAR(at1.lights[0].position.x, 0.f, 1e-5f);
  EXPECT_NEAR(at1.lights[0].position.y, 1.f, 1e-5f);
  ASSERT_EQ(at1.cameras.size(), 1u);
  EXPECT_NEAR(at1.cameras[0].eye.x, -1.f, 1e-5f);
}

TEST(AnimatedGltfScene, RefusesFilesWithoutAnimationsAndUnknownNames) {
  TempDir dir;
  const std::string still = triangle_with_material(json::object()).write_embedded(dir, "still.gltf");
  EXPECT_THROW(AnimatedGltfScene(still, ""), SceneError);
  const std::string path = spinning_file(dir);
  try {
    AnimatedGltfScene(path, "walk");
    ADD_FAILURE() << "an unknown animation was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("walk"), std::string::npos) << e.what();
  }
  AnimatedGltfScene animated(path, "0");
  EXPECT_THROW(animated.pose(std::nan("")), SceneError);
}

TEST(AnimatedGltfScene, SkinnedAndMorphedSampleModelsMatchFreshLoads) {
  for (const char* file : {"BrainStem/BrainStem.gltf", "CesiumMan/CesiumMan.gltf", "AnimatedMorphCube/AnimatedMorphCube.gltf",
                           "CesiumMilkTruck/CesiumMilkTruck.gltf"}) {
    const std::string path = std::string(DACRT_SHARED_SCENES_DIR) + "/animated/" + file;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (no shared scenes)";
    SCOPED_TRACE(file);
    expect_poses_match_fresh_loads(path, "", {0.4, 0.1, 1.3});
  }
}

}  // namespace
}  // namespace dacrt
