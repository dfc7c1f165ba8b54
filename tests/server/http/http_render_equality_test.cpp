// The images a job serves over HTTP equal, pixel for pixel, what dacrt-render writes for the same job: the same
// scene (built-in, or the uploaded file), size, spp, bounces, method, seed and threads.
#include <cstdlib>
#include <cstring>

#include <gtest/gtest.h>

#include "image/image_io.h"
#include "tests/server/http/http_test_client.h"
#include "tests/server/support/server_process.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::http_testing {
namespace {

using testing::ServerProcess;
using testing::TemporaryFolder;

struct RenderCase {
  bool uploaded_scene;  ///< false: the built-in Cornell box
  std::string method;
};

::testing::AssertionResult same_pixels(const ImageRGBA& served, const ImageRGBA& reference) {
  if (served.width != reference.width || served.height != reference.height) {
    return ::testing::AssertionFailure() << "sizes differ: " << served.width << "x" << served.height << " vs "
                                         << reference.width << "x" << reference.height;
  }
  for (size_t i = 0; i < served.pixels.size(); ++i) {
    // Bit for bit, NaN included: the same render, not a similar one.
    if (std::memcmp(&served.pixels[i], &reference.pixels[i], sizeof(float)) != 0) {
      return ::testing::AssertionFailure() << "pixel " << i / 4 << " channel " << i % 4 << ": " << served.pixels[i]
                                           << " vs " << reference.pixels[i];
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(HttpRenderEquality, ServedImagesEqualThoseOfDacrtRender) {
  TemporaryFolder folder;
  ServerProcess server(folder.path() + "/data");
  HttpTestClient http(server.http_port());
  const std::string glb_path = folder.path() + "/test_scene.glb";
  write_file(glb_path, testing::make_test_glb());
  const HttpReply upload = http.post("/v1/scenes?name=test_scene.glb", read_file(glb_path), "model/gltf-binary");
  ASSERT_EQ(upload.status, 201) << upload;
  const std::string scene_id = upload.json()["id"];

  for (const RenderCase& c : {RenderCase{false, "ours"}, RenderCase{false, "afra"}, RenderCase{true, "ours"},
                              RenderCase{true, "embree"}}) {
    SCOPED_TRACE((c.uploaded_scene ? "test_scene.glb " : "cornell ") + c.method);
    const Json spec = {{"sceneId", c.uploaded_scene ? scene_id : "cornell"},
                       {"width", 40}, {"height", 30}, {"spp", 4}, {"bounces", 3}, {"method", c.method},
                       {"seed", 7}, {"threads", 1}};
    const Json job = submit_job(http, spec);
    ASSERT_TRUE(job.is_object());
    const std::string id = job["id"];
    ASSERT_EQ(wait_until_final(http, id)["state"], "JOB_STATE_SUCCEEDED");
    const std::string prefix = folder.path() + "/" + id;
    write_file(prefix + "-served.exr", http.get("/v1/jobs/" + id + "/image.exr").body);
    write_file(prefix + "-served.png", http.get("/v1/jobs/" + id + "/preview.png").body);

    const std::string command = std::string(DACRT_RENDER_EXE) + (c.uploaded_scene ? " '" + glb_path + "'" : "") +
                                " --width 40 --height 30 --spp 4 --bounces 3 --method " + c.method +
                                " --seed 7 --threads 1 --out '" + prefix + "-cli.exr' --preview '" + prefix +
                                "-cli.png' > '" + prefix + "-cli.log' 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command << "\n" << read_file(prefix + "-cli.log");
    EXPECT_TRUE(same_pixels(read_image(prefix + "-served.exr"), read_image(prefix + "-cli.exr")));
    EXPECT_TRUE(same_pixels(read_image(prefix + "-served.png"), read_image(prefix + "-cli.png")));
  }
}

}  // namespace
}  // namespace dacrt::server::http_testing
