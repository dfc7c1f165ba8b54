// A job's files are dacrt-render's: the EXR's pixels equal a direct dacrt::render() of the same settings, its
// metadata names the method, the scene (by the uploaded file's name) and its hash, and stats.json is the
// renderer's report.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "image/image_io.h"
#include "render/renderer.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_render_scene_loader.h"
#include "tests/server/core/backend_fixture.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::testing {
namespace {

std::string metadata_string(const ImageMetadata& metadata, const std::string& key) {
  for (const auto& [name, value] : metadata.strings) {
    if (name == key) return value;
  }
  return "<missing " + key + ">";
}

int metadata_int(const ImageMetadata& metadata, const std::string& key) {
  for (const auto& [name, value] : metadata.ints) {
    if (name == key) return value;
  }
  return -1;
}

/// The settings dacrt-render would use for the job (threads do not change the image).
RenderSettings direct_settings(const v1::RenderJob& job) {
  RenderSettings s;
  s.width = job.width();
  s.height = job.height();
  s.spp = job.spp();
  s.bounces = job.bounces();
  s.method = job.has_method() ? job.method() : "ours";
  s.seed = job.has_seed() ? job.seed() : 1;
  s.aovs = job.aovs();
  if (job.camera().has_index()) s.camera = job.camera().index();
  s.threads = 1;
  return s;
}

void expect_same_pixels(const ImageRGBA& served, const ImageRGBA& direct) {
  ASSERT_EQ(served.width, direct.width);
  ASSERT_EQ(served.height, direct.height);
  ASSERT_EQ(served.pixels.size(), direct.pixels.size());
  size_t differing = 0;
  for (size_t i = 0; i < served.pixels.size(); ++i) {
    if (!(served.pixels[i] == direct.pixels[i])) ++differing;
  }
  EXPECT_EQ(differing, 0u);
}

TEST(BackendOutputs, CornellPixelsEqualADirectRender) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  for (const char* method : {"ours", "afra", "embree"}) {
    v1::RenderJob spec = tiny_job();
    spec.set_spp(2);
    spec.set_bounces(2);
    spec.set_method(method);
    spec.set_seed(5);
    const v1::Job job = wait_until_final(backend, backend.submit_job(spec).job.id());
    ASSERT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << job.error();
    const std::string exr = backend.output_file(job.id(), v1::OUTPUT_KIND_EXR).path.string();
    const RenderResult direct = render(make_cornell_box(), direct_settings(spec));
    expect_same_pixels(read_image(exr), direct.color);

    const ImageMetadata metadata = read_image_metadata(exr);
    EXPECT_EQ(metadata_string(metadata, "dacrt/method"), method);
    EXPECT_EQ(metadata_string(metadata, "dacrt/seed"), "5");
    EXPECT_EQ(metadata_string(metadata, "dacrt/scene"), "builtin:cornell");
    EXPECT_EQ(metadata_string(metadata, "dacrt/sceneHash").rfind("sha256:", 0), 0u);
    EXPECT_EQ(metadata_int(metadata, "dacrt/spp"), 2);
    EXPECT_EQ(metadata_int(metadata, "dacrt/bounces"), 2);
  }
}

TEST(BackendOutputs, UploadedScenePixelsAndMetadata) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::string glb = make_test_glb();
  const std::string id = backend.upload_scene({{"test.glb", glb}}).scene.id();
  v1::RenderJob spec = tiny_job(id);
  spec.set_width(40);
  spec.set_height(24);
  spec.set_spp(2);
  spec.set_bounces(2);
  spec.set_aovs(true);
  spec.mutable_camera()->set_index(0);
  const v1::Job job = wait_until_final(backend, backend.submit_job(spec).job.id());
  ASSERT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << job.error();

  TemporaryFolder files;
  const std::string path = files.path() + "/test.glb";
  { std::ofstream(path, std::ios::binary) << glb; }
  const RenderResult direct = render(load_render_scene(path), direct_settings(spec));
  const std::string exr = backend.output_file(job.id(), v1::OUTPUT_KIND_EXR).path.string();
  expect_same_pixels(read_image(exr), direct.color);
  const ImageMetadata metadata = read_image_metadata(exr);
  EXPECT_EQ(metadata_string(metadata, "dacrt/scene"), "test.glb");  // the client's name, not a server path
  EXPECT_EQ(metadata_string(metadata, "dacrt/sceneHash"), "sha256:" + id);

  const nlohmann::json report =
      nlohmann::json::parse(read_file_bytes(backend.output_file(job.id(), v1::OUTPUT_KIND_STATS_JSON).path));
  EXPECT_EQ(report.dump().find(data.path()), std::string::npos);  // no server path in the report either
  EXPECT_EQ(backend.statistics(job.id()).report_json(),
            read_file_bytes(backend.output_file(job.id(), v1::OUTPUT_KIND_STATS_JSON).path));
  EXPECT_EQ(job.statistics().rays(), direct.statistics.rays);
  EXPECT_EQ(uint64_t(job.statistics().max_depth()), uint64_t(direct.statistics.max_depth));
  ASSERT_EQ(size_t(job.statistics().effects_size()), direct.statistics.effects.size());
  for (size_t i = 0; i < direct.statistics.effects.size(); ++i) {
    EXPECT_EQ(job.statistics().effects(int(i)).name(), direct.statistics.effects[i].name);
    EXPECT_EQ(job.statistics().effects(int(i)).enabled(), direct.statistics.effects[i].enabled);
  }
}

TEST(BackendOutputs, JobCameraPoseIsRendered) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  v1::RenderJob spec = tiny_job();
  v1::CameraPose& pose = *spec.mutable_camera()->mutable_pose();
  pose.mutable_eye()->set_x(0.5);
  pose.mutable_eye()->set_y(1.2);
  pose.mutable_eye()->set_z(3.0);
  pose.mutable_target()->set_y(0.8);
  pose.set_fov_y_degrees(50);
  spec.mutable_environment()->mutable_radiance()->set_z(0.25);
  const v1::Job job = wait_until_final(backend, backend.submit_job(spec).job.id());
  ASSERT_EQ(job.state(), v1::JOB_STATE_SUCCEEDED) << job.error();
  RenderSettings s = direct_settings(spec);
  s.camera_pose = CameraPose{{0.5f, 1.2f, 3.f}, {0.f, 0.8f, 0.f}, {0.f, 1.f, 0.f}, 50.f};
  s.environment = Vec3f{0.f, 0.f, 0.25f};
  expect_same_pixels(read_image(backend.output_file(job.id(), v1::OUTPUT_KIND_EXR).path.string()),
                     render(make_cornell_box(), s).color);
}

}  // namespace
}  // namespace dacrt::server::testing
