// The user story on a real scene: upload shared/scenes/bunny.glb, render it with ours and with afra,
// download both EXRs and statistics. Skipped when the shared scenes are absent.
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

TEST(HttpBunny, UploadedBunnyRendersWithOursAndAfra) {
  const std::string path = std::string(DACRT_SHARED_SCENES_DIR) + "/bunny.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (the shared scenes are not here)";
  TemporaryFolder folder;
  ServerProcess server(folder.path() + "/data");
  HttpTestClient http(server.http_port());
  const HttpReply upload = http.post("/v1/scenes?name=bunny.glb", read_file(path), "model/gltf-binary");
  ASSERT_EQ(upload.status, 201) << upload;
  const Json scene = upload.json();
  EXPECT_EQ(scene["name"], "bunny.glb");
  EXPECT_GT(std::stoll(scene["triangles"].get<std::string>()), 10000);

  for (const std::string method : {"ours", "afra"}) {
    SCOPED_TRACE(method);
    const Json job = submit_job(http, {{"sceneId", scene["id"]}, {"width", 32}, {"height", 32}, {"spp", 1},
                                       {"method", method}});
    ASSERT_TRUE(job.is_object());
    const std::string id = job["id"];
    const Json done = wait_until_final(http, id);
    ASSERT_EQ(done["state"], "JOB_STATE_SUCCEEDED") << done.dump();
    EXPECT_EQ(done["spec"]["method"], method);
    const HttpReply exr = http.get("/v1/jobs/" + id + "/image.exr");
    ASSERT_EQ(exr.status, 200) << exr;
    EXPECT_EQ(exr.body.substr(0, 4), std::string("\x76\x2f\x31\x01", 4));
    const HttpReply stats = http.get("/v1/jobs/" + id + "/stats.json");
    ASSERT_EQ(stats.status, 200) << stats;
    EXPECT_TRUE(stats.json().is_object());
    EXPECT_NE(stats.body.find("\"" + method + "\""), std::string::npos);
  }
}

}  // namespace
}  // namespace dacrt::server::http_testing
