// Scene names (scene_name.h): which a client may give, and what a scene is called when it gives none.

#include <gtest/gtest.h>

#include "server/core/scene_name.h"

namespace dacrt::server::testing {
namespace {

TEST(SceneName, PrintableNamesUpTo128CharactersAreValid) {
  std::string accents;
  for (int i = 0; i < 128; ++i) accents += "\xc3\xa9";  // 128 characters, 256 bytes
  for (const std::string& good : std::vector<std::string>{"helmet", "Damaged Helmet (v2)", "../x.glb",
                                                          "caf\xc3\xa9", std::string(128, 'n'), accents}) {
    EXPECT_EQ(scene_name_problem(good), "") << good;
  }
  EXPECT_NE(scene_name_problem("").find("empty"), std::string::npos);
  EXPECT_NE(scene_name_problem(std::string(129, 'n')).find("at most 128"), std::string::npos);
  EXPECT_NE(scene_name_problem(accents + "\xc3\xa9").find("129 characters"), std::string::npos);
  EXPECT_NE(scene_name_problem("a\tb").find("control character"), std::string::npos);
  EXPECT_NE(scene_name_problem("a\x7f").find("control character"), std::string::npos);
  EXPECT_NE(scene_name_problem("a\xc2\x85").find("control character"), std::string::npos);  // NEL, a C1 control
  EXPECT_NE(scene_name_problem("a\xff").find("UTF-8"), std::string::npos);
  EXPECT_NE(scene_name_problem(" a").find("space"), std::string::npos);
  EXPECT_NE(scene_name_problem("a ").find("space"), std::string::npos);
}

TEST(SceneName, DefaultIsTheFileOrTheFolderOfAGenericSceneGltf) {
  EXPECT_EQ(default_scene_name("", "helmet.gltf"), "helmet.gltf");
  EXPECT_EQ(default_scene_name("", "scene.gltf"), "scene.gltf");  // no folder to say more
  EXPECT_EQ(default_scene_name("", "DamagedHelmet/scene.gltf"), "DamagedHelmet");
  EXPECT_EQ(default_scene_name("", "models/Lantern/Scene.GLB"), "Lantern");
  EXPECT_EQ(default_scene_name("", "models/lantern.glb"), "lantern.glb");
  EXPECT_EQ(default_scene_name("lantern.zip", "scene.gltf"), "lantern.zip");
  EXPECT_EQ(default_scene_name("scene.zip", "Lantern/scene.gltf"), "Lantern");  // a generic archive name too
  const std::string cut = default_scene_name("", std::string(126, 'n') + "\xc3\xa9\xc3\xa9.glb");
  EXPECT_EQ(cut, std::string(126, 'n') + "\xc3\xa9\xc3\xa9");  // 128 characters, whole ones
  EXPECT_EQ(scene_name_problem(cut), "");
}

}  // namespace
}  // namespace dacrt::server::testing
