// preview.png?layer=albedo|normal|depth: a job rendered with aovs: true previews its AOV layers (the viewer's
// layer control); a job without them, or an unknown layer, is refused naming the layer.
#include <gtest/gtest.h>

#include <cmath>

#include "image/image_io.h"
#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

ImageRGBA png_of(const HttpReply& reply) {
  EXPECT_EQ(reply.status, 200) << reply;
  EXPECT_EQ(reply.header("Content-Type"), "image/png");
  return read_image_from_memory(reply.body.data(), reply.body.size(), "preview.png");
}

TEST(HttpPreviewLayers, AlbedoNormalAndDepthOfAJobWithAovs) {
  TemporaryFolder folder;
  ServerProcess server(folder.path() + "/data");
  HttpTestClient http(server.http_port());
  Json spec = tiny_job();
  spec["aovs"] = true;
  const std::string id = submit_job(http, spec)["id"];
  ASSERT_EQ(wait_until_final(http, id)["state"], "JOB_STATE_SUCCEEDED");
  const std::string path = "/v1/jobs/" + id + "/preview.png";

  const ImageRGBA color = png_of(http.get(path));
  const ImageRGBA albedo = png_of(http.get(path + "?layer=albedo"));
  const ImageRGBA normal = png_of(http.get(path + "?layer=normal"));
  const ImageRGBA depth = png_of(http.get(path + "?layer=depth"));
  EXPECT_EQ(png_of(http.get(path + "?layer=color")).pixels, color.pixels);
  for (const ImageRGBA* image : {&albedo, &normal, &depth}) {
    ASSERT_EQ(image->width, 32);
    ASSERT_EQ(image->height, 32);
    EXPECT_NE(image->pixels, color.pixels);
  }
  // Every pixel that hits the box shows a unit normal as (n + 1) / 2 (8 bits: within 4 %), and the back wall,
  // facing the camera (+z), is among them as (0.5, 0.5, 1); the red left wall has a red albedo.
  int hits = 0, facing = 0;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      if (depth.at(x, y)[0] == 0.f) continue;  // no hit: black (the farthest hit is 0.1)
      ++hits;
      const float* v = normal.at(x, y);
      const float nx = 2.f * v[0] - 1.f, ny = 2.f * v[1] - 1.f, nz = 2.f * v[2] - 1.f;
      EXPECT_NEAR(std::sqrt(nx * nx + ny * ny + nz * nz), 1.f, 0.04f) << x << "," << y;
      if (nz > 0.97f && std::fabs(nx) < 0.03f && std::fabs(ny) < 0.03f) ++facing;
    }
  }
  EXPECT_GT(hits, 32 * 32 / 2);
  EXPECT_GT(facing, 0);
  const float* left = albedo.at(4, 16);
  EXPECT_GT(left[0], 2.f * left[1]) << left[0] << " " << left[1];
  // Depth: nearer is brighter; the back wall is the farthest thing the camera sees of the box.
  EXPECT_LT(depth.at(16, 16)[0], depth.at(1, 30)[0] + 1e-6f);
}

TEST(HttpPreviewLayers, AJobWithoutAovsOrAnUnknownLayerIsRefusedNamingTheLayer) {
  TemporaryFolder folder;
  ServerProcess server(folder.path() + "/data");
  HttpTestClient http(server.http_port());
  const std::string id = submit_job(http, tiny_job())["id"];
  ASSERT_EQ(wait_until_final(http, id)["state"], "JOB_STATE_SUCCEEDED");
  const std::string path = "/v1/jobs/" + id + "/preview.png";
  const HttpReply missing = http.get(path + "?layer=albedo");
  EXPECT_TRUE(is_error(missing, 400, "invalid_argument", "layer")) << missing;
  EXPECT_NE(missing.body.find("aovs: true"), std::string::npos) << missing;
  EXPECT_TRUE(is_error(http.get(path + "?layer=beauty"), 400, "invalid_argument", "layer"));
  EXPECT_TRUE(is_error(http.get(path + "?layer="), 400, "invalid_argument", "layer"));
  EXPECT_EQ(http.get(path + "?layer=color&exposure=1").status, 200);
}

}  // namespace
}  // namespace dacrt::server::http_testing
