#include "scene/scene_source.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "scene_test_support.h"

namespace dacrt {
namespace {

using scene_testing::GltfWriter;
using scene_testing::TempDir;

TEST(SceneSource, ProceduralNamesBuildTheirScenes) {
  const LoadedScene hall = load_scene("hall");
  EXPECT_EQ(hall.name, "hall");
  EXPECT_GT(hall.mesh.triangle_count(), 60000u);
  EXPECT_EQ(load_scene("hall", 0).mesh.triangle_count(), hall.mesh.triangle_count());
  EXPECT_THROW(load_scene("hall", 1), std::invalid_argument);
}

TEST(SceneSource, GltfPathsGoToTheLoaderWhateverTheirCase) {
  TempDir dir;
  GltfWriter w;
  w.set_scene({w.add_node({{"mesh", w.add_mesh(w.add_positions(scene_testing::unit_triangle()))}})});
  EXPECT_EQ(load_scene(w.write_embedded(dir, "a.gltf")).mesh.triangle_count(), 1u);
  EXPECT_EQ(load_scene(w.write_embedded(dir, "b.GlTf")).mesh.triangle_count(), 1u);
  EXPECT_EQ(load_scene(w.write_glb(dir, "c.GLB")).mesh.triangle_count(), 1u);
}

TEST(SceneSource, AMissingFileIsASceneError) {
  TempDir dir;
  try {
    load_scene(dir.file("nowhere.glb"));
    FAIL() << "no exception";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nowhere.glb"), std::string::npos) << e.what();
  }
}

TEST(SceneSource, AnythingElseIsAnInvalidArgumentListingTheChoices) {
  for (const char* bad : {"sponza", "scene.obj", "", "Hall", "hall.gltf.bak"}) {
    try {
      load_scene(bad);
      ADD_FAILURE() << "no exception for '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(".gltf"), std::string::npos) << message;
      EXPECT_NE(message.find("terrain"), std::string::npos) << message;
    }
  }
}

TEST(SceneSource, LoadsTheSharedBunny) {
  const std::string path = std::string(DACRT_SHARED_SCENES_DIR) + "/bunny.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  EXPECT_EQ(load_scene(path).mesh.triangle_count(), 69630u);
}

}  // namespace
}  // namespace dacrt
