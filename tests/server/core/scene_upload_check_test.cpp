// The upload sandbox's pieces on their own: which names are plain file names, which data: URIs a loader
// decodes, how user text is quoted in messages, and what the plan of a good upload lists.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "server/core/message_text.h"
#include "server/core/scene_upload_check.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::testing {
namespace {

TEST(SceneUploadCheck, PlainFileNames) {
  for (const std::string& good : std::vector<std::string>{"a.glb", "scene data.bin", "x", "t\xc3\xa9st.png", "a..b", "data:x"}) {
    EXPECT_TRUE(is_plain_file_name(good)) << good;
  }
  for (const std::string& bad : std::vector<std::string>{"", ".", "..", ".hidden", "a/b", "/a", "a\\b", "a\tb", std::string("a\0b", 3),
                                "\x7f", "\xc3", "\xed\xa0\x80", "\xc0\xaf", std::string(256, 'n')}) {
    EXPECT_FALSE(is_plain_file_name(bad)) << quoted_for_message(bad);
  }
  EXPECT_TRUE(is_plain_file_name(std::string(255, 'n')));
}

TEST(SceneUploadCheck, SupportedDataUris) {
  EXPECT_TRUE(is_supported_data_uri("data:application/octet-stream;base64,AAAA"));
  EXPECT_TRUE(is_supported_data_uri("data:application/gltf-buffer;base64,AAAA"));
  EXPECT_TRUE(is_supported_data_uri("data:image/png;base64,AAAA"));
  EXPECT_FALSE(is_supported_data_uri("data:text/html,<b>"));
  EXPECT_FALSE(is_supported_data_uri("data:image/webp;base64,AAAA"));
  EXPECT_FALSE(is_supported_data_uri("x.bin"));
}

TEST(MessageText, InvalidUtf8IsReplaced) {
  EXPECT_TRUE(is_valid_utf8("plain \xc3\xa9 \xf0\x9f\x99\x82"));
  EXPECT_FALSE(is_valid_utf8("\xff"));
  EXPECT_EQ(as_valid_utf8("a\xff" "b\xc3\xa9\xc3"), "a?b\xc3\xa9?");
  EXPECT_EQ(as_valid_utf8("\xed\xa0\x80"), "???");  // a surrogate
}

TEST(MessageText, QuotedTextIsPrintableAndShort) {
  EXPECT_EQ(quoted_for_message("a.bin"), "'a.bin'");
  EXPECT_EQ(quoted_for_message("a\nb'"), "'a\\x0ab\\x27'");
  const std::string quoted = quoted_for_message(std::string(500, 'z'));
  EXPECT_LT(quoted.size(), 130u);
  EXPECT_EQ(quoted.substr(quoted.size() - 4), "...'");
}

TEST(SceneUploadCheck, PlanNamesTheSceneFileAndItsBuffers) {
  std::string bin;
  nlohmann::json doc = nlohmann::json::parse(make_test_gltf("b.bin", &bin));
  doc["buffers"].push_back({{"byteLength", 4}, {"uri", "b.bin"}});  // named twice: listed once
  doc["images"] = {{{"uri", "t%20x.png"}}};
  const UploadPlan plan = check_upload({{"b.bin", bin}, {"s.gltf", doc.dump()}, {"t x.png", "png"}});
  EXPECT_EQ(plan.scene_file, 1u);
  EXPECT_TRUE(plan.json_readable);
  EXPECT_EQ(plan.referenced, (std::vector<std::string>{"b.bin", "t x.png"}));
}

TEST(SceneUploadCheck, UnreadableJsonIsLeftToTheLoader) {
  const UploadPlan plan = check_upload({{"s.glb", "glTF-truncated"}});
  EXPECT_FALSE(plan.json_readable);
  EXPECT_EQ(plan.scene_file, 0u);
}

}  // namespace
}  // namespace dacrt::server::testing
