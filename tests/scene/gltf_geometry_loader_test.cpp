#include "scene/gltf_geometry_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "scene_test_support.h"

namespace dacrt {
namespace {

using nlohmann::json;
using scene_testing::expect_near;
using scene_testing::GltfWriter;
using scene_testing::TempDir;
using scene_testing::unit_triangle;
namespace st = scene_testing;

/// One unit triangle (non-indexed) under a single node described by `node` (its transform).
LoadedScene load_triangle_under(json node, const std::string& name = "tri.gltf") {
  TempDir dir;
  GltfWriter w;
  node["mesh"] = w.add_mesh(w.add_positions(unit_triangle()));
  w.set_scene({w.add_node(node)});
  return load_gltf_geometry(w.write_embedded(dir, name));
}

TEST(GltfGeometryLoader, LoadsANonIndexedTriangleFromADataUri) {
  const LoadedScene scene = load_triangle_under(json::object(), "single.gltf");
  EXPECT_EQ(scene.name, "single");
  ASSERT_EQ(scene.mesh.triangle_count(), 1u);
  EXPECT_EQ(scene.mesh.vertex(0, 0), (Vec3f{0, 0, 0}));
  EXPECT_EQ(scene.mesh.vertex(0, 1), (Vec3f{1, 0, 0}));
  EXPECT_EQ(scene.mesh.vertex(0, 2), (Vec3f{0, 1, 0}));
  EXPECT_FALSE(scene.camera_from_file);
}

TEST(GltfGeometryLoader, AppliesTranslationRotationScaleAndMatrix) {
  {
    const LoadedScene s = load_triangle_under({{"translation", {1.0, 2.0, 3.0}}});
    expect_near(s.mesh.vertex(0, 1), {2, 2, 3});
  }
  {
    // A quarter turn about +z, quaternion (x, y, z, w) = (0, 0, sin 45, cos 45): x -> y.
    const double h = std::sqrt(0.5);
    const LoadedScene s = load_triangle_under({{"rotation", {0.0, 0.0, h, h}}});
    expect_near(s.mesh.vertex(0, 1), {0, 1, 0});
    expect_near(s.mesh.vertex(0, 2), {-1, 0, 0});
  }
  {
    const LoadedScene s = load_triangle_under({{"scale", {2.0, 3.0, 4.0}}});
    expect_near(s.mesh.vertex(0, 1), {2, 0, 0});
    expect_near(s.mesh.vertex(0, 2), {0, 3, 0});
  }
  {
    // T * R * S: scale, then rotate, then translate.
    const double h = std::sqrt(0.5);
    const LoadedScene s =
        load_triangle_under({{"translation", {10.0, 0.0, 0.0}}, {"rotation", {0.0, 0.0, h, h}}, {"scale", {2.0, 1.0, 1.0}}});
    expect_near(s.mesh.vertex(0, 1), {10, 2, 0});
  }
  {
    // Column-major: the translation sits in elements 12..14; element 4 (column 1, row 0) shears y into x.
    const LoadedScene s = load_triangle_under(
        {{"matrix", {1.0, 0.0, 0.0, 0.0, 0.5, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 5.0, 6.0, 7.0, 1.0}}});
    expect_near(s.mesh.vertex(0, 0), {5, 6, 7});
    expect_near(s.mesh.vertex(0, 2), {5.5f, 7, 7});
  }
}

TEST(GltfGeometryLoader, ComposesNestedNodesParentFirst) {
  TempDir dir;
  GltfWriter w;
  const int mesh = w.add_mesh(w.add_positions(unit_triangle()));
  const int grandchild = w.add_node({{"mesh", mesh}, {"translation", {0.0, 0.0, 1.0}}});
  const int child = w.add_node({{"scale", {2.0, 2.0, 2.0}}, {"children", {grandchild}}});
  const int root = w.add_node({{"translation", {100.0, 0.0, 0.0}}, {"children", {child}}});
  w.set_scene({root});
  const LoadedScene s = load_gltf_geometry(w.write_embedded(dir, "nested.gltf"));
  ASSERT_EQ(s.mesh.triangle_count(), 1u);
  // root * child * grandchild: (1, 0, 0) -> (1, 0, 1) -> (2, 0, 2) -> (102, 0, 2).
  expect_near(s.mesh.vertex(0, 1), {102, 0, 2});
}

TEST(GltfGeometryLoader, InstancesOneMeshPerNode) {
  TempDir dir;
  GltfWriter w;
  const int mesh = w.add_mesh(w.add_positions(unit_triangle()));
  w.set_scene({w.add_node({{"mesh", mesh}}), w.add_node({{"mesh", mesh}, {"translation", {0.0, 0.0, -5.0}}})});
  const LoadedScene s = load_gltf_geometry(w.write_embedded(dir, "instances.gltf"));
  ASSERT_EQ(s.mesh.triangle_count(), 2u);
  expect_near(s.mesh.vertex(0, 1), {1, 0, 0});
  expect_near(s.mesh.vertex(1, 1), {1, 0, -5});
}

TEST(GltfGeometryLoader, ReadsU8U16AndU32Indices) {
  const std::vector<Vec3f> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<uint32_t> expected = {0, 1, 2, 0, 2, 3};
  for (int bytes : {1, 2, 4}) {
    SCOPED_TRACE(bytes);
    TempDir dir;
    GltfWriter w;
    const int positions = w.add_positions(quad);
    int indices = -1;
    if (bytes == 1) indices = w.add_indices(std::vector<uint8_t>(expected.begin(), expected.end()));
    if (bytes == 2) indices = w.add_indices(std::vector<uint16_t>(expected.begin(), expected.end()));
    if (bytes == 4) indices = w.add_indices(expected);
    w.set_scene({w.add_node({{"mesh", w.add_mesh(positions, indices, st::kTriangles)}})});
    const LoadedScene s = load_gltf_geometry(w.write_embedded(dir, "quad.gltf"));
    ASSERT_EQ(s.mesh.triangle_count(), 2u);
    for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(s.mesh.vertex(i / 3, int(i % 3)), quad[expected[i]]);
  }
}

TEST(GltfGeometryLoader, SharesAccessorsAcrossPrimitivesAndDropsUnusedVertices) {
  TempDir dir;
  GltfWriter w;
  // Five vertices, the last one NaN and used by no triangle; two primitives index the first four.
  std::vector<Vec3f> vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}};
  vertices[4].x = std::numeric_limits<float>::quiet_NaN();
  const int positions = w.add_positions(vertices);
  const int first = w.add_indices(std::vector<uint8_t>{0, 1, 2});
  const int second = w.add_indices(std::vector<uint8_t>{0, 2, 3});
  w.doc["meshes"].push_back(
      {{"primitives", {GltfWriter::primitive(positions, first), GltfWriter::primitive(positions, second)}}});
  w.set_scene({w.add_node({{"mesh", 0}})});
  const LoadedScene s = load_gltf_geometry(w.write_embedded(dir, "shared.gltf"));
  ASSERT_EQ(s.mesh.triangle_count(), 2u);
  EXPECT_EQ(s.mesh.positions.size(), 4u) << "the shared accessor is read once; the unused vertex is dropped";
  EXPECT_EQ(s.mesh.vertex(1, 0), vertices[0]);
  EXPECT_EQ(s.mesh.vertex(1, 1), vertices[2]);
  EXPECT_EQ(s.mesh.vertex(1, 2), vertices[3]);
}

TEST(GltfGeometryLoader, HonoursByteStrideAndByteOffsets) {
  // Interleaved (position, another vec3) pairs: a 24-byte stride; the accessor starts 12 bytes into the view.
  std::vector<float> interleaved;
  for (int v = 0; v < 3; ++v) {
    const Vec3f p = unit_triangle()[size_t(v)];
    interleaved.insert(interleaved.end(), {-9.f, -9.f, -9.f, p.x + 3.f, p.y, p.z});
  }
  TempDir dir;
  GltfWriter w;
  const int filler = 7;  // bytes before the view, so the view's own byteOffset is non-zero
  w.add_view(std::vector<uint8_t>(filler, 0xEE).data(), filler);
  const int view = w.add_view(interleaved.data(), interleaved.size() * 4, 24);
  const int positions = w.add_accessor(view, st::kFloat, 3, "VEC3", 12);
  w.set_scene({w.add_node({{"mesh", w.add_mesh(positions)}})});
  const LoadedScene s = load_gltf_geometry(w.write_embedded(dir, "strided.gltf"));
  ASSERT_EQ(s.mesh.triangle_count(), 1u);
  EXPECT_EQ(s.mesh.vertex(0, 0), (Vec3f{3, 0, 0}));
  EXPECT_EQ(s.mesh.vertex(0, 1), (Vec3f{4, 0, 0}));
  EXPECT_EQ(s.mesh.vertex(0, 2), (Vec3f{3, 1, 0}));
}

TEST(GltfGeometryLoader, ConvertsStripsAndFansWithTheSpecWinding) {
  const std::vector<Vec3f> strip = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}};
  for (int mode : {st::kStrip, st::kFan}) {
    SCOPED_TRACE(mode);
    TempDir dir;
    GltfWriter w;
    w.set_scene({w.add_node({{"mesh", w.add_mesh(w.add_positions(strip), -1, mode)}})});
    const LoadedScene s = load_gltf_geometry(w.write_embedded(dir, "strip.gltf"));
    ASSERT_EQ(s.mesh.triangle_count(), 3u);
    for (size_t t = 0; t < 3; ++t) {
      // Both layouts above are planar and laid out counter-clockwise seen from +z: every triangle faces +z.
      const Vec3f n = cross(s.mesh.vertex(t, 1) - s.mesh.vertex(t, 0), s.mesh.vertex(t, 2) - s.mesh.vertex(t, 0));
      if (mode == st::kStrip) EXPECT_GT(n.z, 0.f) << "strip triangle " << t;
      else EXPECT_NE(n.z, 0.f) << "fan triangle " << t;
    }
    if (mode == st::kStrip) {
      // Triangle 1 is {p1, p3, p2} (glTF 2.0 specification, "Meshes").
      EXPECT_EQ(s.mesh.vertex(1, 0), strip[1]);
      EXPECT_EQ(s.mesh.vertex(1, 1), strip[3]);
      EXPECT_EQ(s.mesh.vertex(1, 2), strip[2]);
    } else {
      // Triangle i of a fan is {p_(i+1), p_(i+2), p_0}.
      EXPECT_EQ(s.mesh.vertex(2, 0), strip[3]);
      EXPECT_EQ(s.mesh.vertex(2, 1), strip[4]);
      EXPECT_EQ(s.mesh.vertex(2, 2), strip[0]);
    }
  }
}

TEST(GltfGeometryLoader, SkipsPointsAndLinesButKeepsTrianglesWithoutMode) {
  TempDir dir;
  GltfWriter w;
  const int positions = w.add_positions(unit_triangle());
  w.doc["meshes"].push_back({{"primitives", {GltfWriter::primitive(positions, -1, st::kPoints),
                                             GltfWriter::primitive(positions, -1, st::kLines),
                                             GltfWriter::primitive(positions)}}});
  w.set_scene({w.add_node({{"mesh", 0}})});
  EXPECT_EQ(load_gltf_geometry(w.write_embedded(dir, "mixed.gltf")).mesh.triangle_count(), 1u);
}

TEST(GltfGeometryLoader, MirroringNodesKeepTheWinding) {
  const LoadedScene s = load_triangle_under({{"scale", {-1.0, 1.0, 1.0}}});
  const Vec3f n = cross(s.mesh.vertex(0, 1) - s.mesh.vertex(0, 0), s.mesh.vertex(0, 2) - s.mesh.vertex(0, 0));
  EXPECT_GT(n.z, 0.f) << "a mirrored counter-clockwise triangle must be re-wound to stay front-facing";
  EXPECT_FLOAT_EQ(s.mesh.bounds().lo.x, -1.f);
}

TEST(GltfGeometryLoader, LoadsExternalBuffersAndGlb) {
  TempDir dir;
  GltfWriter w;
  w.set_scene({w.add_node({{"mesh", w.add_mesh(w.add_positions(unit_triangle()))}})});
  const LoadedScene external = load_gltf_geometry(w.write_external(dir, "external.gltf", "external data.bin"));
  EXPECT_EQ(external.mesh.triangle_count(), 1u);
  const LoadedScene glb = load_gltf_geometry(w.write_glb(dir, "binary.glb"));
  ASSERT_EQ(glb.mesh.triangle_count(), 1u);
  EXPECT_EQ(glb.mesh.vertex(0, 2), (Vec3f{0, 1, 0}));
  EXPECT_EQ(glb.name, "binary");
  // The extension test ignores case.
  EXPECT_EQ(load_gltf_geometry(w.write_glb(dir, "UPPER.GLB")).mesh.triangle_count(), 1u);
}

TEST(GltfGeometryLoader, UsesTheDefaultSceneOrAllRootsWithoutScenes) {
  TempDir dir;
  GltfWriter w;
  const int mesh = w.add_mesh(w.add_positions(unit_triangle()));
  const int a = w.add_node({{"mesh", mesh}});
  const int b = w.add_node({{"mesh", mesh}, {"translation", {0.0, 7.0, 0.0}}});
  const int parent = w.add_node({{"children", {b}}, {"translation", {1.0, 0.0, 0.0}}});
  w.doc["scenes"] = json::array({{{"nodes", {a}}}, {{"nodes", {parent}}}});
  w.doc["scene"] = 1;
  const LoadedScene chosen = load_gltf_geometry(w.write_embedded(dir, "scenes.gltf"));
  ASSERT_EQ(chosen.mesh.triangle_count(), 1u);
  expect_near(chosen.mesh.vertex(0, 0), {1, 7, 0});

  w.doc.erase("scene");  // no default: scene 0
  const LoadedScene first = load_gltf_geometry(w.write_embedded(dir, "scene0.gltf"));
  ASSERT_EQ(first.mesh.triangle_count(), 1u);
  expect_near(first.mesh.vertex(0, 0), {0, 0, 0});

  w.doc.erase("scenes");  // no scenes at all: every root node (a and parent, not b twice)
  EXPECT_EQ(load_gltf_geometry(w.write_embedded(dir, "roots.gltf")).mesh.triangle_count(), 2u);
}

TEST(GltfGeometryLoader, ReadsQuantizedAndSparsePositions) {
  TempDir dir;
  GltfWriter w;
  // KHR_mesh_quantization: normalized unsigned shorts, 65535 -> 1.
  const std::vector<uint16_t> quantized = {0, 0, 0, 65535, 0, 0, 0, 65535, 0};
  const int view = w.add_view(quantized.data(), quantized.size() * 2);
  const int positions = w.add_accessor(view, st::kUnsignedShort, 3, "VEC3");
  w.doc["accessors"][positions]["normalized"] = true;
  // A sparse float accessor over no bufferView (zeros): vertices 1 and 2 replaced.
  const std::vector<uint8_t> sparse_indices = {1, 2, 0, 0};
  const std::vector<float> sparse_values = {0, 0, 2, 0, 3, 0};
  const int index_view = w.add_view(sparse_indices.data(), 2);
  const int value_view = w.add_view(sparse_values.data(), sparse_values.size() * 4);
  const int sparse = w.add_accessor(-1, st::kFloat, 3, "VEC3");
  w.doc["accessors"][sparse]["sparse"] = {{"count", 2},
                                          {"indices", {{"bufferView", index_view}, {"componentType", st::kUnsignedByte}}},
                                          {"values", {{"bufferView", value_view}}}};
  w.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
  w.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
  w.set_scene({w.add_node({{"mesh", w.add_mesh(positions)}}), w.add_node({{"mesh", w.add_mesh(sparse)}})});
  const LoadedScene s = load_gltf_geometry(w.write_embedded(dir, "quantized.gltf"));
  ASSERT_EQ(s.mesh.triangle_count(), 2u);
  EXPECT_EQ(s.mesh.vertex(0, 1), (Vec3f{1, 0, 0}));
  EXPECT_EQ(s.mesh.vertex(0, 2), (Vec3f{0, 1, 0}));
  EXPECT_EQ(s.mesh.vertex(1, 0), (Vec3f{0, 0, 0}));
  EXPECT_EQ(s.mesh.vertex(1, 1), (Vec3f{0, 0, 2}));
  EXPECT_EQ(s.mesh.vertex(1, 2), (Vec3f{0, 3, 0}));
}

TEST(GltfGeometryLoader, IgnoresMissingTextures) {
  TempDir dir;
  GltfWriter w;
  w.set_scene({w.add_node({{"mesh", w.add_mesh(w.add_positions(unit_triangle()))}})});
  w.doc["images"] = json::array({{{"uri", "does_not_exist.png"}}, {{"uri", "data:image/png;base64,AAAA"}}});
  EXPECT_EQ(load_gltf_geometry(w.write_embedded(dir, "textured.gltf")).mesh.triangle_count(), 1u);
}

/// A triangle at the origin plus two perspective camera nodes: the first under a translated parent and turned
/// a quarter about +y (so it looks down -x), the second looking down -z from (0, 0, 10).
GltfWriter two_camera_file() {
  GltfWriter w;
  const int mesh = w.add_mesh(w.add_positions(unit_triangle()));
  w.doc["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}},
                                  {{"type", "orthographic"},
                                   {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.1}, {"zfar", 10.0}}}},
                                  {{"type", "perspective"}, {"perspective", {{"yfov", 1.2}, {"znear", 0.1}}}}});
  const double h = std::sqrt(0.5);
  const int turned = w.add_node({{"camera", 0}, {"rotation", {0.0, h, 0.0, h}}, {"translation", {0.0, 0.0, 3.0}}});
  const int parent = w.add_node({{"translation", {1.0, 2.0, 0.0}}, {"children", {turned}}});
  const int ortho = w.add_node({{"camera", 1}});
  const int straight = w.add_node({{"camera", 2}, {"translation", {0.0, 0.0, 10.0}}});
  w.set_scene({w.add_node({{"mesh", mesh}}), parent, ortho, straight});
  return w;
}

TEST(GltfGeometryLoader, TakesTheCameraFromPerspectiveCameraNodes) {
  TempDir dir;
  const std::string path = two_camera_file().write_embedded(dir, "cameras.gltf");
  const LoadedScene first = load_gltf_geometry(path);
  EXPECT_TRUE(first.camera_from_file);
  expect_near(first.camera.eye, {1, 2, 3});
  const Vec3f forward = normalize(first.camera.target - first.camera.eye);
  expect_near(forward, {-1, 0, 0});  // -z turned a quarter about +y
  expect_near(first.camera.up, {0, 1, 0});
  EXPECT_NEAR(first.camera.vertical_fov_degrees, 0.8 * 180.0 / std::numbers::pi, 1e-4);

  EXPECT_EQ(load_gltf_geometry(path, 0).camera.eye, first.camera.eye);
  // Index 1 is the second *perspective* camera node: the orthographic one is not counted.
  const LoadedScene second = load_gltf_geometry(path, 1);
  expect_near(second.camera.eye, {0, 0, 10});
  expect_near(normalize(second.camera.target - second.camera.eye), {0, 0, -1});
  EXPECT_NEAR(second.camera.vertical_fov_degrees, 1.2 * 180.0 / std::numbers::pi, 1e-4);

  EXPECT_THROW(load_gltf_geometry(path, 2), std::invalid_argument);
  EXPECT_THROW(load_gltf_geometry(path, -2), std::invalid_argument);
}

TEST(GltfGeometryLoader, FramesTheMeshWithoutACamera) {
  const LoadedScene s = load_triangle_under({{"translation", {50.0, 0.0, 0.0}}});
  EXPECT_FALSE(s.camera_from_file);
  EXPECT_FALSE(s.mesh.bounds().contains(s.camera.eye));
  expect_near(s.camera.target, s.mesh.bounds().center());
}

TEST(GltfGeometryLoader, LoadsTheSharedBunny) {
  const std::string path = std::string(DACRT_SHARED_SCENES_DIR) + "/bunny.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const LoadedScene bunny = load_gltf_geometry(path);
  EXPECT_EQ(bunny.mesh.triangle_count(), 69630u);
  EXPECT_EQ(bunny.mesh.positions.size(), 34817u);
  EXPECT_EQ(bunny.name, "bunny");
  EXPECT_FALSE(bunny.mesh.bounds().contains(bunny.camera.eye));
}

}  // namespace
}  // namespace dacrt
