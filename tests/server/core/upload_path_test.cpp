// The path rule of every name inside an upload (upload_path.h): exporters' sub-folders pass, everything that
// could leave the upload's folder or mean another file elsewhere is refused with its reason.

#include <gtest/gtest.h>

#include "server/core/message_text.h"
#include "server/core/upload_path.h"

namespace dacrt::server::testing {
namespace {

TEST(UploadPath, ExportersRelativePathsPass) {
  for (const std::string& good : std::vector<std::string>{"scene.gltf", "textures/a.png", "a/b/c/d.bin",
                                                          "scene data/t\xc3\xa9x.png", "a..b/c", "Model 1/x:y.png"}) {
    EXPECT_TRUE(is_upload_path(good)) << good << ": " << upload_path_problem(good);
  }
}

TEST(UploadPath, EscapesAndForeignFormsAreRefusedWithTheirReason) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "empty"},
      {"../x.png", "'..'"},
      {"a/../../x.png", "'..'"},
      {"./x.png", "'.'"},
      {"a/./x.png", "'.'"},
      {"/etc/passwd", "absolute"},
      {"textures\\a.png", "backslash"},
      {"C:/x.png", "drive letter"},
      {"C:x.png", "drive letter"},
      {"http://host/x.png", "URL scheme"},
      {"file:///etc/passwd", "URL scheme"},
      {"a//b.png", "empty folder name"},
      {"a/", "empty folder name"},
      {".git/config", "not a plain name"},
      {"a/.hidden", "not a plain name"},
      {"a/b\n.png", "not a plain name"},
      {"a\xff/b", "UTF-8"},
      {std::string(1025, 'a'), "longer than 1024"},
  };
  for (const auto& [path, reason] : cases) {
    const std::string problem = upload_path_problem(path);
    EXPECT_NE(problem.find(reason), std::string::npos) << quoted_for_message(path) << ": " << problem;
  }
  std::string deep;
  for (int i = 0; i <= kMaxUploadPathDepth; ++i) deep += "d/";
  EXPECT_NE(upload_path_problem(deep + "x.png").find("folders deep"), std::string::npos);
}

TEST(UploadPath, FoldersAndJoins) {
  EXPECT_EQ(upload_path_folder("textures/a.png"), "textures");
  EXPECT_EQ(upload_path_folder("a/b/c.png"), "a/b");
  EXPECT_EQ(upload_path_folder("a.png"), "");
  EXPECT_EQ(join_upload_path("", "a.png"), "a.png");
  EXPECT_EQ(join_upload_path("model", "textures/a.png"), "model/textures/a.png");
}

}  // namespace
}  // namespace dacrt::server::testing
