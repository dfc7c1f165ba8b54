// load_render_scene's geometry: normals (from the file through the inverse transpose, or computed), uvs, the
// geometry loader's triangles with a material per primitive, and the geometry loader's errors.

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

#include "scene/gltf_geometry_loader.h"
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

// ---- Normals and uvs

/// Loads `positions` as one mesh (indexed by `indices`) under a node, with optional NORMAL.
RenderScene load_mesh_under(const json& node, const std::vector<Vec3f>& positions, const std::vector<uint16_t>& indices,
                            const std::vector<Vec3f>& normals, const TempDir& dir,
                            RenderSceneOptions options = {.smooth_missing_normals = true}) {
  GltfWriter w;
  json primitive = GltfWriter::primitive(w.add_positions(positions), w.add_indices(indices));
  if (!normals.empty()) primitive["attributes"]["NORMAL"] = w.add_positions(normals);
  w.doc["meshes"].push_back({{"primitives", {primitive}}});
  json n = node;
  n["mesh"] = 0;
  w.set_scene({w.add_node(n)});
  return load_render_scene(w.write_embedded(dir, "normals.gltf"), options);
}

Vec3f geometric_normal(const RenderScene& s, size_t t) {
  return normalize(cross(s.mesh.vertex(t, 1) - s.mesh.vertex(t, 0), s.mesh.vertex(t, 2) - s.mesh.vertex(t, 0)));
}

TEST(RenderSceneLoader, ComputesTheFaceNormalOfAFlatQuad) {
  TempDir dir;
  const std::vector<Vec3f> quad = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  const RenderScene s = load_mesh_under(json::object(), quad, {0, 1, 2, 0, 2, 3}, {}, dir);
  ASSERT_EQ(s.normals.size(), s.mesh.positions.size());
  ASSERT_EQ(s.normals.size(), 4u);
  for (const Vec3f& n : s.normals) expect_near(n, {0, 0, 1}, 1e-6f);
  EXPECT_EQ(s.uvs, std::vector<float>(8, 0.f)) << "no TEXCOORD_0: zeros";
  ASSERT_EQ(s.materials.size(), 1u) << "no material: the default one";
  EXPECT_EQ(s.materials[0].name, "default");
  EXPECT_EQ(s.triangle_material, (std::vector<uint32_t>{0, 0}));
}

TEST(RenderSceneLoader, ComputedNormalsAreAreaWeighted) {
  TempDir dir;
  // A vertex shared by a large triangle facing +z and a small one facing +x: the sum leans to +z by the
  // ratio of their areas (2 : 0.5).
  const std::vector<Vec3f> v = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, -1}, {0, 1, 0}};
  const RenderScene s = load_mesh_under(json::object(), v, {0, 1, 2, 0, 3, 4}, {}, dir);
  const Vec3f expected = normalize(Vec3f{0.5f, 0.f, 2.f});
  // Vertex 0 of the file is the first used, so it stays vertex 0.
  expect_near(s.normals[0], expected, 1e-6f);
}

TEST(RenderSceneLoader, PrimitivesWithoutNormalAreFlatShadedByDefault) {
  TempDir dir;
  // glTF 2.0 §3.7.2.1: without NORMAL, flat normals. Stored as zero, which SurfaceShader::interpolated_normal
  // answers with the triangle's own normal; the same file with smooth_missing_normals gets unit vertex normals.
  const std::vector<Vec3f> v = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, -1}, {0, 1, 0}};
  const RenderScene flat = load_mesh_under(json::object(), v, {0, 1, 2, 0, 3, 4}, {}, dir, RenderSceneOptions{});
  ASSERT_EQ(flat.normals.size(), flat.mesh.positions.size());
  for (const Vec3f& n : flat.normals) EXPECT_EQ(length(n), 0.f);
  EXPECT_TRUE(flat.warnings.empty()) << "flat shading is what the specification asks, not a repair";
  const RenderScene smooth = load_mesh_under(json::object(), v, {0, 1, 2, 0, 3, 4}, {}, dir);
  for (const Vec3f& n : smooth.normals) EXPECT_NEAR(length(n), 1.f, 1e-6f);
  // The file's normals, where it has them, are used whatever the option.
  const RenderScene given = load_mesh_under(json::object(), v, {0, 1, 2, 0, 3, 4},
                                            std::vector<Vec3f>(5, Vec3f{0, 1, 0}), dir, RenderSceneOptions{});
  for (const Vec3f& n : given.normals) expect_near(n, Vec3f{0, 1, 0}, 1e-6f);
}

TEST(RenderSceneLoader, TransformsFileNormalsByTheInverseTranspose) {
  TempDir dir;
  // A tilted triangle with its exact normal; a non-uniform scale shears the normal if transformed like a
  // vector, but the inverse transpose keeps it perpendicular to the transformed surface.
  const std::vector<Vec3f> tri = {{0, 0, 0}, {1, 0, 0}, {0, 1, 1}};
  const Vec3f n = normalize(Vec3f{0, -1, 1});
  for (const json& node : {json{{"scale", {1.0, 1.0, 4.0}}}, json{{"scale", {-3.0, 0.5, 2.0}}},
                           json{{"matrix", {1.0, 0.0, 0.0, 0.0, 0.8, 1.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0}}}}) {
    SCOPED_TRACE(node.dump());
    for (bool with_normals : {true, false}) {
      SCOPED_TRACE(with_normals ? "file normals" : "computed normals");
      const RenderScene s = load_mesh_under(node, tri, {0, 1, 2}, with_normals ? std::vector<Vec3f>(3, n)
                                                                               : std::vector<Vec3f>{}, dir);
      const Vec3f e1 = s.mesh.vertex(0, 1) - s.mesh.vertex(0, 0), e2 = s.mesh.vertex(0, 2) - s.mesh.vertex(0, 0);
      for (const Vec3f& world : s.normals) {
        EXPECT_NEAR(length(world), 1.f, 1e-6f);
        EXPECT_NEAR(dot(world, normalize(e1)), 0.f, 1e-6f);
        EXPECT_NEAR(dot(world, normalize(e2)), 0.f, 1e-6f);
        // The same side as the world winding's face normal (a mirror swaps the winding back).
        EXPECT_GT(dot(world, geometric_normal(s, 0)), 0.999f);
      }
    }
  }
}

TEST(RenderSceneLoader, RotatesFileNormalsWithTheirNode) {
  TempDir dir;
  // Normals need not be face normals: they are transformed, never recomputed. A quarter turn about +x maps
  // +y to +z.
  const double h = std::sqrt(0.5);
  const std::vector<Vec3f> normals = {{0, 1, 0}, {0, 1, 0}, {1, 0, 0}};
  const RenderScene s = load_mesh_under({{"rotation", {h, 0.0, 0.0, h}}}, unit_triangle(), {0, 1, 2}, normals, dir);
  expect_near(s.normals[0], {0, 0, 1}, 1e-6f);
  expect_near(s.normals[2], {1, 0, 0}, 1e-6f);
  EXPECT_TRUE(s.warnings.empty()) << all_warnings(s);
}

TEST(RenderSceneLoader, ReplacesUnusableFileNormalsWithComputedOnes) {
  TempDir dir;
  const std::vector<Vec3f> normals = {{0, 0, 0}, {0, 0, 1}, {0, 0, 1}};
  const RenderScene s = load_mesh_under(json::object(), unit_triangle(), {0, 1, 2}, normals, dir);
  expect_near(s.normals[0], {0, 0, 1}, 1e-6f);
  EXPECT_TRUE(any_warning_contains(s, "zero or not finite")) << all_warnings(s);
}

TEST(RenderSceneLoader, ReadsNormalizedU8AndU16TexCoords) {
  for (int component : {st::kUnsignedByte, st::kUnsignedShort}) {
    SCOPED_TRACE(component);
    TempDir dir;
    GltfWriter w;
    const int positions = w.add_positions(unit_triangle());
    std::vector<uint8_t> bytes;
    if (component == st::kUnsignedByte) {
      // VEC2 of u8 is 2 bytes; each element must start on a 4-byte boundary (glTF 2.0, "Data Alignment").
      const std::vector<uint8_t> u = {0, 255, 255, 0, 51, 204};
      for (size_t i = 0; i < u.size(); i += 2) bytes.insert(bytes.end(), {u[i], u[i + 1], 0, 0});
    } else {
      const std::vector<uint16_t> u = {0, 65535, 65535, 0, 13107, 52428};
      bytes.resize(u.size() * 2);
      std::memcpy(bytes.data(), u.data(), bytes.size());
    }
    const int view = w.add_view(bytes.data(), bytes.size(), component == st::kUnsignedByte ? 4 : 0);
    const int texcoords = w.add_accessor(view, component, 3, "VEC2");
    w.doc["accessors"][texcoords]["normalized"] = true;
    json primitive = GltfWriter::primitive(positions);
    primitive["attributes"]["TEXCOORD_0"] = texcoords;
    w.doc["meshes"].push_back({{"primitives", {primitive}}});
    w.set_scene({w.add_node({{"mesh", 0}})});
    const RenderScene s = load_render_scene(w.write_embedded(dir, "uv.gltf"));
    ASSERT_EQ(s.uvs.size(), 6u);
    const std::vector<float> expected = {0.f, 1.f, 1.f, 0.f, 0.2f, 0.8f};
    for (size_t i = 0; i < 6; ++i) EXPECT_NEAR(s.uvs[i], expected[i], 1e-7f) << i;
  }
}

// ---- Geometry: the geometry loader's triangles, materials per primitive, its errors

TEST(RenderSceneLoader, KeepsTheGeometryLoadersTrianglesAndGivesEachPrimitiveItsMaterial) {
  TempDir dir;
  GltfWriter w;
  // Two primitives over one POSITION accessor with different materials, a third without any; the mesh is
  // used by a plain node and by a mirrored one.
  const std::vector<Vec3f> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const int positions = w.add_positions(quad);
  json a = GltfWriter::primitive(positions, w.add_indices(std::vector<uint8_t>{0, 1, 2}));
  json b = GltfWriter::primitive(positions, w.add_indices(std::vector<uint8_t>{0, 2, 3}));
  json c = GltfWriter::primitive(positions, w.add_indices(std::vector<uint8_t>{1, 2, 3}));
  a["material"] = 1;
  b["material"] = 0;
  w.doc["meshes"].push_back({{"primitives", {a, b, c}}});
  w.doc["materials"] = {{{"name", "zero"}}, {{"name", "one"}}};
  w.set_scene({w.add_node({{"mesh", 0}}), w.add_node({{"mesh", 0}, {"scale", {-1.0, 1.0, 1.0}}})});
  const std::string path = w.write_embedded(dir, "materials.gltf");
  const RenderScene s = load_render_scene(path, {.smooth_missing_normals = true});
  const LoadedScene g = load_gltf_geometry(path);
  ASSERT_EQ(s.mesh.triangle_count(), g.mesh.triangle_count());
  for (size_t t = 0; t < g.mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(s.mesh.vertex(t, k), g.mesh.vertex(t, k)) << t << " " << k;
  ASSERT_EQ(s.materials.size(), 3u);
  EXPECT_EQ(s.materials[2].name, "default");
  EXPECT_EQ(s.triangle_material, (std::vector<uint32_t>{1, 0, 2, 1, 0, 2}));
  // Primitives of different materials share no vertex, although they share their POSITION accessor.
  for (size_t t = 0; t < 3; ++t)
    for (size_t u = t + 1; u < 3; ++u)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NE(s.mesh.indices[3 * t + i], s.mesh.indices[3 * u + j]);
  EXPECT_EQ(s.normals.size(), s.mesh.positions.size());
  EXPECT_EQ(s.uvs.size(), 2 * s.mesh.positions.size());
  // The mirrored instance faces -z after its winding is restored, and its normals agree.
  for (size_t t = 0; t < s.mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_GT(dot(s.normals[s.mesh.indices[3 * t + k]], geometric_normal(s, t)), 0.999f);
}

TEST(RenderSceneLoader, RefusesBadFilesWithTheGeometryLoadersMessages) {
  TempDir dir;
  std::vector<std::string> paths;
  {
    GltfWriter w;
    w.set_scene({w.add_node({{"mesh", w.add_mesh(w.add_positions(unit_triangle()), 7)}})});
    paths.push_back(w.write_embedded(dir, "accessor.gltf"));
  }
  {
    GltfWriter w;
    std::vector<Vec3f> v = unit_triangle();
    v[1].y = std::numeric_limits<float>::infinity();
    w.set_scene({w.add_node({{"mesh", w.add_mesh(w.add_positions(v))}})});
    paths.push_back(w.write_glb(dir, "nonfinite.glb"));
  }
  {
    GltfWriter w;
    w.set_scene({w.add_node({{"mesh", w.add_mesh(w.add_positions(unit_triangle()), -1, st::kLines)}})});
    paths.push_back(w.write_embedded(dir, "lines.gltf"));
  }
  st::write_text(dir.file("broken.gltf"), "{ not json");
  paths.push_back(dir.file("broken.gltf"));
  paths.push_back(dir.file("absent.glb"));
  st::write_text(dir.file("scene.obj"), "");
  paths.push_back(dir.file("scene.obj"));
  for (const std::string& path : paths) {
    SCOPED_TRACE(path);
    const std::string expected = scene_error([&] { load_gltf_geometry(path); });
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(scene_error([&] { load_render_scene(path); }), expected);
  }
}

TEST(RenderSceneLoader, RefusesBadMaterialReferencesAndAttributeCounts) {
  TempDir dir;
  {
    GltfWriter w = triangle_with_material(json::object());
    w.doc["meshes"][0]["primitives"][0]["material"] = 3;
    const std::string message = scene_error([&] { load_render_scene(w.write_embedded(dir, "material.gltf")); });
    EXPECT_NE(message.find("material 3 is out of range"), std::string::npos) << message;
    EXPECT_NE(message.find("mesh 0 primitive 0"), std::string::npos) << message;
  }
  {
    GltfWriter w = triangle_with_material(json::object());
    w.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = w.add_positions({{0, 0, 1}, {0, 0, 1}});
    const std::string message = scene_error([&] { load_render_scene(w.write_embedded(dir, "count.gltf")); });
    EXPECT_NE(message.find("NORMAL accessor"), std::string::npos) << message;
    EXPECT_NE(message.find("has 2 elements but POSITION has 3"), std::string::npos) << message;
  }
  {
    GltfWriter w = triangle_with_material(json::object());
    w.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 0;  // the VEC3 positions
    const std::string message = scene_error([&] { load_render_scene(w.write_embedded(dir, "uvtype.gltf")); });
    EXPECT_NE(message.find("TEXCOORD must be VEC2, not VEC3"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace dacrt
