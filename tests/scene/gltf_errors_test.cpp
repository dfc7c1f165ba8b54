// Every bad glTF input must give a SceneError whose message names the file and the problem, never a crash, an
// out-of-bounds read or a silently wrong mesh.

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "scene/gltf_geometry_loader.h"
#include "scene/procedural_random.h"
#include "scene_test_support.h"

namespace dacrt {
namespace {

using nlohmann::json;
using scene_testing::GltfWriter;
using scene_testing::TempDir;
using scene_testing::unit_triangle;
using scene_testing::write_text;
namespace st = scene_testing;

/// Loads `path`, expecting a SceneError whose message contains the file's path and every one of `parts`.
void expect_scene_error(const std::string& path, const std::vector<std::string>& parts) {
  try {
    load_gltf_geometry(path);
    ADD_FAILURE() << "no SceneError for " << path;
  } catch (const SceneError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << "the message must name the file: " << message;
    for (const std::string& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
  }
}

/// A valid file: one mesh with one indexed primitive over the unit triangle, used by one node.
GltfWriter valid_file() {
  GltfWriter w;
  const int positions = w.add_positions(unit_triangle());
  w.set_scene({w.add_node({{"mesh", w.add_mesh(positions, w.add_indices(std::vector<uint16_t>{0, 1, 2}))}})});
  return w;
}

TEST(GltfErrors, TheValidBaselineLoads) {
  TempDir dir;
  EXPECT_EQ(load_gltf_geometry(valid_file().write_embedded(dir, "ok.gltf")).mesh.triangle_count(), 1u);
}

TEST(GltfErrors, MissingOrUnreadableFiles) {
  TempDir dir;
  expect_scene_error(dir.file("absent.gltf"), {"cannot open"});
  expect_scene_error(dir.file("absent.glb"), {"cannot open"});
  std::filesystem::create_directories(dir.file("folder.gltf"));
  expect_scene_error(dir.file("folder.gltf"), {"cannot open", "directory"});
  write_text(dir.file("empty.glb"), "");
  expect_scene_error(dir.file("empty.glb"), {"empty"});
}

TEST(GltfErrors, UnknownExtension) {
  TempDir dir;
  const std::string path = valid_file().write_embedded(dir, "mesh.obj");
  expect_scene_error(path, {"unsupported file extension", ".obj"});
}

TEST(GltfErrors, MalformedJsonAndGlb) {
  TempDir dir;
  write_text(dir.file("broken.gltf"), "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [ {");
  expect_scene_error(dir.file("broken.gltf"), {"invalid glTF", "parse"});
  write_text(dir.file("noasset.gltf"), "{\"meshes\": []}");
  expect_scene_error(dir.file("noasset.gltf"), {"invalid glTF", "asset"});
  write_text(dir.file("text.glb"), "{\"asset\": {\"version\": \"2.0\"}}");
  expect_scene_error(dir.file("text.glb"), {"not a GLB file"});
  // A GLB cut short: its header promises more bytes than the file has.
  TempDir other;
  const std::string glb = valid_file().write_glb(other, "whole.glb");
  std::ifstream in(glb, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  write_text(dir.file("cut.glb"), bytes.substr(0, bytes.size() - 10));
  expect_scene_error(dir.file("cut.glb"), {"declares", "truncated"});
  // tinygltf reads but does not check the header's version: a version-1 header is refused by name.
  std::string version1 = bytes;
  version1[4] = 1;
  write_text(dir.file("version1.glb"), version1);
  expect_scene_error(dir.file("version1.glb"), {"GLB version 1"});
  write_text(dir.file("header.glb"), bytes.substr(0, 8));
  expect_scene_error(dir.file("header.glb"), {"truncated GLB header"});
}

TEST(GltfErrors, MissingBufferFile) {
  TempDir dir;
  GltfWriter w = valid_file();
  const std::string path = w.write_external(dir, "external.gltf", "geometry.bin");
  std::filesystem::remove(dir.file("geometry.bin"));
  expect_scene_error(path, {"geometry.bin"});
}

TEST(GltfErrors, AccessorOutOfRange) {
  TempDir dir;
  GltfWriter w = valid_file();
  w.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 7;
  expect_scene_error(w.write_embedded(dir, "bad_accessor.gltf"), {"mesh 0", "primitive 0", "accessor 7", "out of range"});
}

TEST(GltfErrors, AccessorRunsPastItsBufferView) {
  TempDir dir;
  GltfWriter w = valid_file();
  w.doc["accessors"][0]["count"] = 4;  // 48 bytes from a 36-byte view
  expect_scene_error(w.write_embedded(dir, "long.gltf"), {"mesh 0", "primitive 0", "accessor 0", "run past the end"});
  GltfWriter huge = valid_file();
  huge.doc["accessors"][0]["count"] = std::numeric_limits<uint64_t>::max() / 2;  // must not wrap the size check
  expect_scene_error(huge.write_embedded(dir, "huge.gltf"), {"accessor 0"});
  GltfWriter offset = valid_file();
  offset.doc["accessors"][0]["byteOffset"] = 4;
  expect_scene_error(offset.write_embedded(dir, "offset.gltf"), {"run past the end"});
}

TEST(GltfErrors, BufferViewOutOfRange) {
  TempDir dir;
  GltfWriter w = valid_file();
  w.doc["accessors"][0]["bufferView"] = 3;
  expect_scene_error(w.write_embedded(dir, "bad_view.gltf"), {"mesh 0", "primitive 0", "bufferView 3", "out of range"});
  GltfWriter past = valid_file();
  past.doc["bufferViews"][0]["byteLength"] = 4096;
  expect_scene_error(past.write_embedded(dir, "view_past_buffer.gltf"), {"bufferView 0", "end of buffer 0"});
  GltfWriter stride = valid_file();
  stride.doc["bufferViews"][0]["byteStride"] = 8;  // smaller than a 12-byte VEC3
  expect_scene_error(stride.write_embedded(dir, "stride.gltf"), {"byteStride 8"});
}

TEST(GltfErrors, IndexOutOfRange) {
  TempDir dir;
  GltfWriter w;
  const int positions = w.add_positions(unit_triangle());
  w.set_scene({w.add_node({{"mesh", w.add_mesh(positions, w.add_indices(std::vector<uint8_t>{0, 1, 9}))}})});
  expect_scene_error(w.write_embedded(dir, "bad_index.gltf"), {"mesh 0", "primitive 0", "index 9", "3 vertices"});
}

TEST(GltfErrors, NonFinitePosition) {
  TempDir dir;
  GltfWriter w;
  std::vector<Vec3f> positions = unit_triangle();
  positions[1].y = std::numeric_limits<float>::quiet_NaN();
  w.set_scene({w.add_node({{"mesh", w.add_mesh(w.add_positions(positions))}})});
  expect_scene_error(w.write_embedded(dir, "nan.gltf"), {"mesh 0", "primitive 0", "vertex 1", "non-finite"});
  // Huge but finite positions that a node's scale pushes past float range are caught after the transform.
  GltfWriter overflow = valid_file();
  overflow.doc["nodes"][0]["scale"] = {1e300, 1.0, 1.0};
  expect_scene_error(overflow.write_embedded(dir, "overflow.gltf"), {"non-finite"});
}

TEST(GltfErrors, NoTriangles) {
  TempDir dir;
  GltfWriter lines;
  lines.set_scene({lines.add_node({{"mesh", lines.add_mesh(lines.add_positions(unit_triangle()), -1, st::kLines)}})});
  expect_scene_error(lines.write_embedded(dir, "lines.gltf"), {"no triangles"});
  GltfWriter unused;  // a mesh that no node of the scene uses
  unused.add_mesh(unused.add_positions(unit_triangle()));
  unused.set_scene({unused.add_node(json::object())});
  expect_scene_error(unused.write_embedded(dir, "unused.gltf"), {"no triangles"});
}

TEST(GltfErrors, BadPrimitiveData) {
  TempDir dir;
  GltfWriter vec2 = valid_file();
  vec2.doc["accessors"][0]["type"] = "VEC2";
  expect_scene_error(vec2.write_embedded(dir, "vec2.gltf"), {"POSITION must be VEC3"});
  GltfWriter ints = valid_file();
  ints.doc["accessors"][0]["componentType"] = st::kUnsignedInt;
  expect_scene_error(ints.write_embedded(dir, "ints.gltf"), {"POSITION components", "UNSIGNED_INT"});
  GltfWriter float_indices = valid_file();
  float_indices.doc["accessors"][1]["componentType"] = st::kFloat;
  expect_scene_error(float_indices.write_embedded(dir, "float_indices.gltf"), {"indices must be", "FLOAT"});
  GltfWriter partial = valid_file();
  partial.doc["accessors"][1]["count"] = 2;
  expect_scene_error(partial.write_embedded(dir, "partial.gltf"), {"not a multiple of 3"});
  GltfWriter mode = valid_file();
  mode.doc["meshes"][0]["primitives"][0]["mode"] = 9;
  expect_scene_error(mode.write_embedded(dir, "mode.gltf"), {"unknown primitive mode 9"});
  GltfWriter sparse = valid_file();
  sparse.doc["accessors"][0]["sparse"] = {{"count", 1},
                                          {"indices", {{"bufferView", 1}, {"componentType", st::kUnsignedShort}}},
                                          {"values", {{"bufferView", 0}}}};
  // bufferView 1 holds the indices 0, 1, 2 as shorts; 2 < 3 vertices, so make the target out of range instead.
  sparse.doc["accessors"][0]["sparse"]["indices"]["byteOffset"] = 4;
  sparse.doc["accessors"][0]["count"] = 2;
  expect_scene_error(sparse.write_embedded(dir, "sparse.gltf"), {"sparse", "index 2", "out of range"});
}

TEST(GltfErrors, BadNodesAndScenes) {
  TempDir dir;
  GltfWriter mesh_index = valid_file();
  mesh_index.doc["nodes"][0]["mesh"] = 5;
  expect_scene_error(mesh_index.write_embedded(dir, "mesh_index.gltf"), {"node 0", "mesh 5", "out of range"});
  GltfWriter child = valid_file();
  child.doc["nodes"][0]["children"] = {4};
  expect_scene_error(child.write_embedded(dir, "child.gltf"), {"node 0", "child 4", "out of range"});
  GltfWriter cycle = valid_file();
  cycle.doc["nodes"].push_back({{"children", {0}}});
  cycle.doc["nodes"][0]["children"] = {1};
  expect_scene_error(cycle.write_embedded(dir, "cycle.gltf"), {"node 0", "reached twice"});
  GltfWriter self = valid_file();
  self.doc["nodes"][0]["children"] = {0};
  expect_scene_error(self.write_embedded(dir, "self.gltf"), {"node 0", "own child"});
  GltfWriter two_parents = valid_file();
  two_parents.doc["nodes"].push_back({{"children", {0}}});
  two_parents.doc["nodes"].push_back({{"children", {0}}});
  expect_scene_error(two_parents.write_embedded(dir, "two_parents.gltf"), {"node 0 has two parents", "1 and 2"});
  GltfWriter scene = valid_file();
  scene.doc["scene"] = 3;
  expect_scene_error(scene.write_embedded(dir, "scene.gltf"), {"default scene 3", "out of range"});
  GltfWriter root = valid_file();
  root.doc["scenes"][0]["nodes"] = {2};
  expect_scene_error(root.write_embedded(dir, "root.gltf"), {"lists node 2", "out of range"});
  GltfWriter quaternion = valid_file();
  quaternion.doc["nodes"][0]["rotation"] = {0.0, 0.0, 0.0, 0.0};
  expect_scene_error(quaternion.write_embedded(dir, "quaternion.gltf"), {"node 0", "zero quaternion"});
  GltfWriter matrix = valid_file();
  matrix.doc["nodes"][0]["matrix"] = {1.0, 0.0, 0.0};
  expect_scene_error(matrix.write_embedded(dir, "matrix.gltf"), {"node 0", "matrix has 3 numbers"});
}

TEST(GltfErrors, BadCameras) {
  TempDir dir;
  GltfWriter camera_index = valid_file();
  camera_index.doc["nodes"][0]["camera"] = 0;  // the file has no cameras
  expect_scene_error(camera_index.write_embedded(dir, "camera_index.gltf"), {"camera 0", "out of range"});
  GltfWriter degenerate = valid_file();
  degenerate.doc["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}}});
  degenerate.doc["nodes"].push_back({{"camera", 0}, {"scale", {0.0, 0.0, 0.0}}});
  degenerate.doc["scenes"][0]["nodes"].push_back(1);
  expect_scene_error(degenerate.write_embedded(dir, "degenerate.gltf"), {"camera 0", "view direction"});
}

TEST(GltfErrors, RequiredCompressionExtensions) {
  TempDir dir;
  GltfWriter w = valid_file();
  w.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  w.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  expect_scene_error(w.write_embedded(dir, "draco.gltf"), {"KHR_draco_mesh_compression", "not supported"});
}

TEST(GltfErrors, CorruptedFilesLoadOrThrowSceneErrorNeverAnythingElse) {
  // A file with most features (indices, nested nodes, rotation, a camera), then random byte damage: each
  // damaged file must either load into a valid mesh or give a SceneError (run under ASan this also checks
  // that no damage reads out of bounds).
  GltfWriter w = valid_file();
  w.doc["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}});
  w.doc["nodes"][0]["children"] = {w.add_node({{"mesh", 0}, {"rotation", {0.0, 0.3, 0.0, 0.95}}})};
  w.doc["scenes"][0]["nodes"].push_back(w.add_node({{"camera", 0}, {"translation", {0.0, 0.0, 4.0}}}));
  TempDir dir;
  SplitMix64 rng(2024);
  for (const bool glb : {true, false}) {
    const std::string original = glb ? w.write_glb(dir, "original.glb") : w.write_embedded(dir, "original.gltf");
    const std::string bytes = scene_testing::read_bytes(original);
    int loaded = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const std::string path = dir.file(glb ? "damaged.glb" : "damaged.gltf");
      write_text(path, scene_testing::damaged_copy(bytes, glb, rng));
      try {
        const LoadedScene s = load_gltf_geometry(path);
        EXPECT_NO_THROW(validate_mesh(s.mesh, path));
        ++loaded;
      } catch (const SceneError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << "trial " << trial << ": not a SceneError: " << e.what();
      }
    }
    EXPECT_LT(loaded, 200) << "damage that never fails means the damage is not reaching the loader";
  }
}

}  // namespace
}  // namespace dacrt
