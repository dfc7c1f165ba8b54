// The glTF files the service tests upload are real scenes: the renderer's loader reads them, with the geometry,
// light and camera test_gltf.h promises, and the same bytes on every call.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "image/image_io.h"
#include "scene/gltf_render_scene_loader.h"
#include "tests/server/support/server_process.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::testing {
namespace {

void write(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

void expect_test_scene(const RenderScene& scene) {
  EXPECT_EQ(scene.mesh.triangle_count(), 14u);  // a quad floor and a box
  EXPECT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.cameras.size(), 1u);
  EXPECT_EQ(scene.materials.size(), 2u);
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
  const BBox3f bounds = scene.mesh.bounds();
  EXPECT_FLOAT_EQ(bounds.lo.x, -2.f);
  EXPECT_FLOAT_EQ(bounds.hi.x, 2.f);
  EXPECT_FLOAT_EQ(bounds.lo.y, 0.f);
  EXPECT_FLOAT_EQ(bounds.hi.y, 1.f);
  // The camera looks down at the box from above the floor, in front of it.
  const CameraPose& camera = scene.cameras[0];
  EXPECT_GT(camera.eye.y, 1.f);
  EXPECT_GT(camera.eye.z, 2.f);
  EXPECT_LT(camera.target.y, camera.eye.y);
}

TEST(TestGltf, GlbLoads) {
  TemporaryFolder folder;
  write(folder.path() + "/test.glb", make_test_glb());
  expect_test_scene(load_render_scene(folder.path() + "/test.glb"));
  EXPECT_EQ(make_test_glb(), make_test_glb());
}

TEST(TestGltf, GltfWithExternalBufferLoads) {
  TemporaryFolder folder;
  std::string bin;
  write(folder.path() + "/test.gltf", make_test_gltf("test.bin", &bin));
  write(folder.path() + "/test.bin", bin);
  expect_test_scene(load_render_scene(folder.path() + "/test.gltf"));
  std::string again;
  EXPECT_EQ(make_test_gltf("test.bin", &again), make_test_gltf("test.bin", &bin));
  EXPECT_EQ(again, bin);
}

TEST(TestGltf, ExporterFolderLoadsWithItsTextures) {
  TemporaryFolder folder;
  std::filesystem::create_directories(folder.path() + "/textures");
  const std::vector<FolderFile> files = make_exporter_folder({"textures/a.png", "textures/b.png"});
  ASSERT_EQ(files.size(), 4u);
  for (const auto& [path, bytes] : files) write(folder.path() + "/" + path, bytes);
  const RenderScene scene = load_render_scene(folder.path() + "/scene.gltf");
  EXPECT_EQ(scene.mesh.triangle_count(), 14u);
  EXPECT_EQ(scene.textures.size(), 2u);
  EXPECT_TRUE(scene.warnings.empty()) << scene.warnings.front();
  EXPECT_EQ(make_exporter_folder({"textures/a.png"}, {"textures/a.png"}).size(), 2u);  // the missing one left out
}

TEST(TestGltf, PngDeclaringAnotherSizeHasThatHeader) {
  const std::string png = png_declaring(make_test_png(4, 4), 12000, 9000);
  const ImageHeader header = read_image_header_from_memory(png.data(), png.size(), "declared.png");
  EXPECT_EQ(header.width, 12000);
  EXPECT_EQ(header.height, 9000);
}

}  // namespace
}  // namespace dacrt::server::testing
