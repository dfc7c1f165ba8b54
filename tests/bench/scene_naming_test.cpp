// dacrt-bench's scene names (bench/scene_naming.h): every scene of a run gets its own name, so two files called
// scene.gltf no longer merge into one "scene" row; files carry their path, procedural scenes none.

#include <gtest/gtest.h>

#include <stdexcept>

#include "bench_options.h"
#include "scene_naming.h"

namespace dacrt::bench {
namespace {

std::vector<std::string> names(const std::vector<std::string>& scenes) {
  std::vector<std::string> out;
  for (const SceneLabel& l : label_scenes(scenes)) out.push_back(l.name);
  return out;
}

using Names = std::vector<std::string>;

TEST(SceneNaming, AFileIsNamedByItsStem) {
  EXPECT_EQ(names({"../shared/scenes/bunny.glb"}), Names{"bunny"});
  EXPECT_EQ(names({"/work/shared/scenes/conference.glb", "sponza.gltf"}), (Names{"conference", "sponza"}));
}

TEST(SceneNaming, TwoSceneGltfInDifferentFoldersAreNamedByTheirFolders) {
  EXPECT_EQ(names({"khronos/Sponza/glTF/scene.gltf"}), Names{"glTF"});
  EXPECT_EQ(names({"a/scene.gltf", "b/scene.gltf"}), (Names{"a", "b"}));
  EXPECT_EQ(names({"x/A/Scene.GLB", "y/b/scene.glb"}), (Names{"A", "b"}));  // any case
  // The folders collide too: the next folder out is added.
  EXPECT_EQ(names({"x/a/scene.gltf", "y/a/scene.gltf"}), (Names{"x/a", "y/a"}));
  // A scene.gltf with no folder has nothing better than its stem.
  EXPECT_EQ(names({"scene.gltf"}), Names{"scene"});
}

TEST(SceneNaming, OnlyCollidingNamesGrow) {
  EXPECT_EQ(names({"a/bunny.glb", "b/bunny.glb", "c/dragon.glb"}), (Names{"a/bunny", "b/bunny", "dragon"}));
  EXPECT_EQ(names({"p/x/bunny.glb", "q/x/bunny.glb", "c/bunny.glb"}), (Names{"p/x/bunny", "q/x/bunny", "c/bunny"}));
  // "a" (the folder of a/scene.gltf) against the stem of b/a.glb: both grow by one component.
  EXPECT_EQ(names({"r/a/scene.gltf", "b/a.glb"}), (Names{"r/a", "b/a"}));
}

TEST(SceneNaming, AGlbBesideAGltfOfTheSameStemKeepsTheExtension) {
  EXPECT_EQ(names({"/long/path/m/foo.glb", "/long/path/m/foo.gltf"}), (Names{"foo.glb", "foo.gltf"}));
  EXPECT_EQ(names({"foo.glb", "foo.gltf"}), (Names{"foo.glb", "foo.gltf"}));
  EXPECT_EQ(names({"p/m/scene.glb", "p/m/scene.gltf"}), (Names{"m/scene.glb", "m/scene.gltf"}));
  // A file with no folder to add takes its extension instead.
  EXPECT_EQ(names({"p/./foo.glb", "foo.glb", "q/foo.glb"}), (Names{"p/foo", "foo.glb", "q/foo"}));
}

TEST(SceneNaming, ProceduralScenesKeepTheirNamesAndHaveNoFile) {
  const std::vector<SceneLabel> labels = label_scenes({"hall", "atrium", "scenes/bunny.glb"});
  ASSERT_EQ(labels.size(), 3u);
  EXPECT_EQ(labels[0].name, "hall");
  EXPECT_FALSE(labels[0].file.has_value());
  EXPECT_EQ(labels[1].name, "atrium");
  EXPECT_FALSE(labels[1].file.has_value());
  EXPECT_EQ(labels[2].name, "bunny");
  ASSERT_TRUE(labels[2].file.has_value());
  EXPECT_EQ(*labels[2].file, "scenes/bunny.glb");  // as given
  // A file named like a procedural scene grows; the procedural name cannot.
  EXPECT_EQ(names({"hall", "scenes/hall.glb"}), (Names{"hall", "scenes/hall"}));
  EXPECT_EQ(names({"hall", "hall.glb"}), (Names{"hall", "hall.glb"}));
}

TEST(SceneNaming, TheSameSceneTwiceIsRefused) {
  EXPECT_THROW(label_scenes({"a/b.glb", "a/b.glb"}), std::invalid_argument);
  EXPECT_THROW(label_scenes({"a/b.glb", "a/./b.glb"}), std::invalid_argument);
  EXPECT_THROW(label_scenes({"a/x/../b.glb", "a/b.glb"}), std::invalid_argument);
  EXPECT_THROW(label_scenes({"hall", "hall"}), std::invalid_argument);
  try {
    label_scenes({"a/b.glb", "a/./b.glb"});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'a/./b.glb' is given twice (as 'a/b.glb')"), std::string::npos) << e.what();
  }
  // The command line refuses them before anything is loaded.
  EXPECT_THROW(parse_bench_options({"--scene", "hall", "--scene", "hall"}), std::invalid_argument);
  EXPECT_NO_THROW(parse_bench_options({"--scene", "a/scene.gltf", "--scene", "b/scene.gltf"}));
}

}  // namespace
}  // namespace dacrt::bench
