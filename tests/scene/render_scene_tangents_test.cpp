// load_render_scene's TANGENT: read as stored, turned by the node's matrix, its handedness w flipped by a
// mirroring node, zero for primitives without it, refused naming the attribute when malformed.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "render_scene_test_support.h"
#include "scene/gltf_render_scene_loader.h"

namespace dacrt {
namespace {

using namespace render_scene_testing;  // json, GltfWriter, TempDir, st:: (scene_test_support.h)

/// triangle_with_material whose primitive has TANGENT (x, y, z, w) at each vertex, and whose node is `node`.
RenderScene load_with_tangent(const std::vector<float>& tangent, const json& node = json::object(),
                              const std::string& type = "VEC4", int component_type = st::kFloat) {
  TempDir dir;
  GltfWriter w = triangle_with_material(json::object());
  std::vector<float> values;
  for (int v = 0; v < 3; ++v) values.insert(values.end(), tangent.begin(), tangent.end());
  w.doc["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] =
      w.add_accessor(w.add_view(values.data(), values.size() * 4), component_type, 3, type);
  json n = node;
  n["mesh"] = 0;
  w.doc["nodes"][0] = n;
  return load_render_scene(w.write_embedded(dir, "tangents.gltf"));
}

TEST(RenderSceneTangents, ReadsTangentsAsStored) {
  const RenderScene s = load_with_tangent({0.f, 1.f, 0.f, -1.f});
  ASSERT_EQ(s.tangents.size(), 4 * s.mesh.positions.size());
  for (size_t v = 0; v < 3; ++v) {
    EXPECT_EQ(s.tangents[4 * v + 0], 0.f);
    EXPECT_EQ(s.tangents[4 * v + 1], 1.f);
    EXPECT_EQ(s.tangents[4 * v + 2], 0.f);
    EXPECT_EQ(s.tangents[4 * v + 3], -1.f);
  }
  TempDir dir;
  EXPECT_TRUE(load_render_scene(triangle_with_material(json::object()).write_embedded(dir, "none.gltf")).tangents.empty());
}

TEST(RenderSceneTangents, TurnWithTheNodeAndFlipTheirHandednessWhenItMirrors) {
  // 90 degrees about z: +x turns to +y; w stays.
  const RenderScene turned = load_with_tangent({1.f, 0.f, 0.f, 1.f}, {{"rotation", {0.0, 0.0, 0.7071068, 0.7071068}}});
  EXPECT_NEAR(turned.tangents[0], 0.f, 1e-6f);
  EXPECT_NEAR(turned.tangents[1], 1.f, 1e-6f);
  EXPECT_EQ(turned.tangents[3], 1.f);
  // A mirror in x, stretched 3x in y: the direction turns with the matrix, is renormalised, and w flips.
  const RenderScene mirrored = load_with_tangent({0.6f, 0.8f, 0.f, 1.f}, {{"scale", {-1.0, 3.0, 1.0}}});
  const float x = -0.6f, y = 2.4f, len = std::sqrt(x * x + y * y);
  EXPECT_NEAR(mirrored.tangents[0], x / len, 1e-6f);
  EXPECT_NEAR(mirrored.tangents[1], y / len, 1e-6f);
  EXPECT_EQ(mirrored.tangents[3], -1.f);
}

TEST(RenderSceneTangents, ZeroOrHandlessTangentsAreMarkedUnusable) {
  for (const std::vector<float>& bad : {std::vector<float>{0.f, 0.f, 0.f, 1.f}, std::vector<float>{1.f, 0.f, 0.f, 0.f}}) {
    const RenderScene s = load_with_tangent(bad);
    for (size_t v = 0; v < 3; ++v) EXPECT_EQ(s.tangents[4 * v + 3], 0.f) << "w = 0: the renderer uses the UVs' frame";
  }
}

TEST(RenderSceneTangents, PrimitivesWithoutTangentGetZeros) {
  TempDir dir;
  GltfWriter w = triangle_with_material(json::object());
  json plain = w.doc["meshes"][0]["primitives"][0];
  const std::vector<float> t = {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1};
  w.doc["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] =
      w.add_accessor(w.add_view(t.data(), t.size() * 4), st::kFloat, 3, "VEC4");
  w.doc["meshes"][0]["primitives"].push_back(plain);
  const RenderScene s = load_render_scene(w.write_embedded(dir, "mixed.gltf"));
  ASSERT_EQ(s.mesh.positions.size(), 6u);
  ASSERT_EQ(s.tangents.size(), 24u);
  for (size_t k = 0; k < 12; ++k) EXPECT_EQ(s.tangents[k], t[k]) << k;
  for (size_t k = 12; k < 24; ++k) EXPECT_EQ(s.tangents[k], 0.f) << k;
}

TEST(RenderSceneTangents, RefusesTangentsThatAreNotVec4OrNotFloat) {
  std::string error = scene_error([&] { load_with_tangent({1.f, 0.f, 0.f}, json::object(), "VEC3"); });
  EXPECT_NE(error.find("TANGENT must be VEC4, not VEC3"), std::string::npos) << error;
  error = scene_error([&] { load_with_tangent({1.f, 0.f, 0.f, 1.f}, json::object(), "VEC4", st::kUnsignedShort); });
  EXPECT_NE(error.find("TANGENT components must be FLOAT"), std::string::npos) << error;
}

}  // namespace
}  // namespace dacrt
