// Every RenderJob field checked on submission: a bad value is refused with the right code and the JSON path of
// the field, before anything is stored; good values come back with the defaults filled in.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "server/core/job_validation.h"
#include "tests/server/core/backend_fixture.h"

namespace dacrt::server::testing {
namespace {

struct BadField {
  const char* name;
  std::function<void(v1::RenderJob&)> change;
  ErrorCode code;
  const char* field;
};

void set_pose(v1::RenderJob& job, double ex, double ey, double ez, double tx, double ty, double tz) {
  v1::CameraPose& pose = *job.mutable_camera()->mutable_pose();
  pose.mutable_eye()->set_x(ex);
  pose.mutable_eye()->set_y(ey);
  pose.mutable_eye()->set_z(ez);
  pose.mutable_target()->set_x(tx);
  pose.mutable_target()->set_y(ty);
  pose.mutable_target()->set_z(tz);
}

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

std::vector<BadField> bad_fields() {
  using E = ErrorCode;
  return {
      {"missing scene", [](v1::RenderJob& j) { j.clear_scene_id(); }, E::invalid_argument, "sceneId"},
      {"malformed scene", [](v1::RenderJob& j) { j.set_scene_id("../etc"); }, E::invalid_argument, "sceneId"},
      {"unknown scene", [](v1::RenderJob& j) { j.set_scene_id(std::string(64, 'a')); }, E::not_found, "sceneId"},
      {"width 0", [](v1::RenderJob& j) { j.set_width(0); }, E::invalid_argument, "width"},
      {"width negative", [](v1::RenderJob& j) { j.set_width(-5); }, E::invalid_argument, "width"},
      {"width huge", [](v1::RenderJob& j) { j.set_width(8193); }, E::invalid_argument, "width"},
      {"height 0", [](v1::RenderJob& j) { j.set_height(0); }, E::invalid_argument, "height"},
      {"height huge", [](v1::RenderJob& j) { j.set_height(std::numeric_limits<int>::max()); }, E::invalid_argument,
       "height"},
      {"spp 0", [](v1::RenderJob& j) { j.set_spp(0); }, E::invalid_argument, "spp"},
      {"spp huge", [](v1::RenderJob& j) { j.set_spp(65537); }, E::invalid_argument, "spp"},
      {"pixel samples", [](v1::RenderJob& j) { j.set_width(8192), j.set_height(8192), j.set_spp(16); },
       E::invalid_argument, "spp"},
      {"bounces negative", [](v1::RenderJob& j) { j.set_bounces(-1); }, E::invalid_argument, "bounces"},
      {"bounces huge", [](v1::RenderJob& j) { j.set_bounces(33); }, E::invalid_argument, "bounces"},
      {"method unknown", [](v1::RenderJob& j) { j.set_method("bvh"); }, E::invalid_argument, "method"},
      {"method naive", [](v1::RenderJob& j) { j.set_method("naive"); }, E::invalid_argument, "method"},
      {"method empty", [](v1::RenderJob& j) { j.set_method(""); }, E::invalid_argument, "method"},
      {"method case", [](v1::RenderJob& j) { j.set_method("OURS"); }, E::invalid_argument, "method"},
      {"threads negative", [](v1::RenderJob& j) { j.set_threads(-1); }, E::invalid_argument, "threads"},
      {"threads huge", [](v1::RenderJob& j) { j.set_threads(100000); }, E::invalid_argument, "threads"},
      {"camera index negative", [](v1::RenderJob& j) { j.mutable_camera()->set_index(-1); }, E::invalid_argument,
       "camera.index"},
      {"camera index absent", [](v1::RenderJob& j) { j.mutable_camera()->set_index(1); }, E::not_found,
       "camera.index"},
      {"eye nan", [](v1::RenderJob& j) { set_pose(j, kNan, 1, 3, 0, 1, 0); }, E::invalid_argument,
       "camera.pose.eye.x"},
      {"eye beyond float", [](v1::RenderJob& j) { set_pose(j, 0, 1e300, 3, 0, 1, 0); }, E::invalid_argument,
       "camera.pose.eye.y"},
      {"target inf", [](v1::RenderJob& j) { set_pose(j, 0, 1, 3, 0, 1, -kInf); }, E::invalid_argument,
       "camera.pose.target.z"},
      {"eye equals target", [](v1::RenderJob& j) { set_pose(j, 1, 2, 3, 1, 2, 3); }, E::invalid_argument,
       "camera.pose.target"},
      {"up parallel",
       [](v1::RenderJob& j) {
         set_pose(j, 0, 0, 0, 0, 5, 0);  // looking straight up with the default up
       },
       E::invalid_argument, "camera.pose.up"},
      {"up zero",
       [](v1::RenderJob& j) {
         set_pose(j, 0, 1, 3, 0, 1, 0);
         j.mutable_camera()->mutable_pose()->mutable_up()->Clear();
       },
       E::invalid_argument, "camera.pose.up"},
      {"up nan",
       [](v1::RenderJob& j) {
         set_pose(j, 0, 1, 3, 0, 1, 0);
         j.mutable_camera()->mutable_pose()->mutable_up()->set_z(kNan);
       },
       E::invalid_argument, "camera.pose.up.z"},
      {"fov 180",
       [](v1::RenderJob& j) {
         set_pose(j, 0, 1, 3, 0, 1, 0);
         j.mutable_camera()->mutable_pose()->set_fov_y_degrees(180);
       },
       E::invalid_argument, "camera.pose.fovYDegrees"},
      {"fov negative",
       [](v1::RenderJob& j) {
         set_pose(j, 0, 1, 3, 0, 1, 0);
         j.mutable_camera()->mutable_pose()->set_fov_y_degrees(-10);
       },
       E::invalid_argument, "camera.pose.fovYDegrees"},
      {"fov rounds to 180",
       [](v1::RenderJob& j) {
         set_pose(j, 0, 1, 3, 0, 1, 0);
         j.mutable_camera()->mutable_pose()->set_fov_y_degrees(179.999999999);
       },
       E::invalid_argument, "camera.pose.fovYDegrees"},
      {"radiance negative", [](v1::RenderJob& j) { j.mutable_environment()->mutable_radiance()->set_x(-1); },
       E::invalid_argument, "environment.radiance.x"},
      {"radiance nan", [](v1::RenderJob& j) { j.mutable_environment()->mutable_radiance()->set_y(kNan); },
       E::invalid_argument, "environment.radiance.y"},
      {"radiance huge", [](v1::RenderJob& j) { j.mutable_environment()->mutable_radiance()->set_z(2e6); },
       E::invalid_argument, "environment.radiance.z"},
      {"auto and radiance",
       [](v1::RenderJob& j) {
         j.mutable_environment()->set_auto_(true);
         j.mutable_environment()->mutable_radiance()->set_x(1);
       },
       E::invalid_argument, "environment.auto"},
      {"token long", [](v1::RenderJob& j) { j.set_client_token(std::string(129, 'k')); }, E::invalid_argument,
       "clientToken"},
      {"token control", [](v1::RenderJob& j) { j.set_client_token("a\nb"); }, E::invalid_argument, "clientToken"},
      {"token non-ascii", [](v1::RenderJob& j) { j.set_client_token("caf\xc3\xa9"); }, E::invalid_argument,
       "clientToken"},
      {"name long", [](v1::RenderJob& j) { j.set_name(std::string(129, 'n')); }, E::invalid_argument, "name"},
      {"name control", [](v1::RenderJob& j) { j.set_name("shot\t12"); }, E::invalid_argument, "name"},
      {"name non-ascii", [](v1::RenderJob& j) { j.set_name("caf\xc3\xa9"); }, E::invalid_argument, "name"},
      {"labels 17",
       [](v1::RenderJob& j) {
         for (int i = 0; i < 17; ++i) j.mutable_labels()->insert({std::string(1, char('a' + i)), std::string(1, 'v')});
       },
       E::invalid_argument, "labels"},
      {"label key upper case", [](v1::RenderJob& j) { (*j.mutable_labels())["Shot"] = "1"; }, E::invalid_argument,
       "labels"},
      {"label key digit first", [](v1::RenderJob& j) { (*j.mutable_labels())["1shot"] = "1"; }, E::invalid_argument,
       "labels"},
      {"label key empty", [](v1::RenderJob& j) { (*j.mutable_labels())[""] = "1"; }, E::invalid_argument, "labels"},
      {"label key 64", [](v1::RenderJob& j) { (*j.mutable_labels())[std::string(64, 'k')] = "1"; },
       E::invalid_argument, "labels"},
      {"label key dot", [](v1::RenderJob& j) { (*j.mutable_labels())["a.b"] = "1"; }, E::invalid_argument, "labels"},
      {"label value long", [](v1::RenderJob& j) { (*j.mutable_labels())["shot"] = std::string(64, 'v'); },
       E::invalid_argument, "labels.shot"},
      {"label value control", [](v1::RenderJob& j) { (*j.mutable_labels())["shot"] = "a\nb"; }, E::invalid_argument,
       "labels.shot"},
      {"priority 101", [](v1::RenderJob& j) { j.set_priority(101); }, E::invalid_argument, "priority"},
      {"priority -101", [](v1::RenderJob& j) { j.set_priority(-101); }, E::invalid_argument, "priority"},
  };
}

TEST(BackendValidation, EveryBadFieldIsRefusedAndNamed) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  for (const BadField& bad : bad_fields()) {
    v1::RenderJob spec = tiny_job();
    bad.change(spec);
    const ApiError error = api_error_of([&] { backend.submit_job(spec); });
    EXPECT_EQ(error.code(), bad.code) << bad.name << ": " << error.what();
    EXPECT_EQ(error.field(), bad.field) << bad.name << ": " << error.what();
    // The message starts with the field, as the HTTP error body shows it.
    EXPECT_EQ(std::string(error.what()).rfind(std::string(bad.field) + ": ", 0), 0u) << bad.name << ": " << error.what();
  }
  EXPECT_TRUE(backend.list_jobs().empty());  // nothing refused was stored
}

TEST(BackendValidation, GoodEdgeValuesAreAccepted) {
  TemporaryFolder data;
  Backend backend(test_config(data.path()));
  const std::vector<std::function<void(v1::RenderJob&)>> good = {
      [](v1::RenderJob& j) { j.set_width(1), j.set_height(1); },
      [](v1::RenderJob& j) { j.set_bounces(0); },
      [](v1::RenderJob& j) { j.set_bounces(32); },
      [](v1::RenderJob& j) { j.set_method("afra"); },
      [](v1::RenderJob& j) { j.set_method("embree"); },
      [](v1::RenderJob& j) { j.set_seed(std::numeric_limits<uint64_t>::max()); },
      [](v1::RenderJob& j) { j.set_threads(1); },
      [](v1::RenderJob& j) { j.mutable_camera()->set_index(0); },
      [](v1::RenderJob& j) { set_pose(j, 0, 1, 3.9, 0, 1, 0); },
      [](v1::RenderJob& j) { j.mutable_environment()->mutable_radiance()->set_y(1e6); },
      [](v1::RenderJob& j) { j.set_client_token(std::string(128, '~')); },
      [](v1::RenderJob& j) { j.set_name(std::string(128, ' ')); },
      [](v1::RenderJob& j) {
        for (int i = 0; i < 16; ++i) {
          (*j.mutable_labels())[std::string(1, char('a' + i))] = std::string(63, '~');
        }
      },
      [](v1::RenderJob& j) { (*j.mutable_labels())["z" + std::string(62, '-')] = ""; },
      [](v1::RenderJob& j) { (*j.mutable_labels())["a_1-b"] = "Shot 12 / take 3"; },
      [](v1::RenderJob& j) { j.set_priority(100); },
      [](v1::RenderJob& j) { j.set_priority(-100); },
  };
  for (size_t i = 0; i < good.size(); ++i) {
    v1::RenderJob spec = tiny_job();
    good[i](spec);
    EXPECT_NO_THROW(backend.submit_job(spec)) << "case " << i;
  }
}

TEST(JobValidation, PoseDefaultsAreFilled) {
  v1::RenderJob spec = tiny_job();
  set_pose(spec, 0, 1, 3, 0, 1, 0);
  const v1::RenderJob filled = validate_job(spec, JobBounds{ServiceLimits{}, 4});
  EXPECT_DOUBLE_EQ(filled.camera().pose().up().y(), 1.0);
  EXPECT_DOUBLE_EQ(filled.camera().pose().fov_y_degrees(), 45.0);
  const RenderSettings settings = render_settings_for(filled, 3);
  ASSERT_TRUE(settings.camera_pose.has_value());
  EXPECT_EQ(settings.camera, -1);
  EXPECT_FLOAT_EQ(settings.camera_pose->eye.z, 3.f);
  EXPECT_FLOAT_EQ(settings.camera_pose->vertical_fov_degrees, 45.f);
  EXPECT_EQ(settings.threads, 3);  // threads 0: the server's threads per job
}

TEST(JobValidation, SettingsFollowTheJob) {
  v1::RenderJob spec = tiny_job();
  spec.set_method("afra");
  spec.set_seed(77);
  spec.set_threads(2);
  spec.set_aovs(true);
  spec.mutable_camera()->set_index(0);
  spec.mutable_environment()->mutable_radiance()->set_x(0.5);
  const RenderSettings s = render_settings_for(validate_job(spec, JobBounds{ServiceLimits{}, 4}), 1);
  EXPECT_EQ(s.width, 32);
  EXPECT_EQ(s.height, 32);
  EXPECT_EQ(s.spp, 1);
  EXPECT_EQ(s.bounces, 1);
  EXPECT_EQ(s.method, "afra");
  EXPECT_EQ(s.seed, 77u);
  EXPECT_EQ(s.threads, 2);
  EXPECT_TRUE(s.aovs);
  EXPECT_EQ(s.camera, 0);
  EXPECT_FALSE(s.camera_pose.has_value());
  EXPECT_FLOAT_EQ(s.environment.x, 0.5f);
}

TEST(JobValidation, LimitsComeFromTheConfig) {
  ServiceLimits limits;
  limits.max_image_side = 64;
  limits.max_bounces = 2;
  limits.max_pixel_samples = 1000;
  v1::RenderJob spec = tiny_job();
  spec.set_width(65);
  EXPECT_EQ(api_error_of([&] { validate_job(spec, JobBounds{limits, 4}); }).field(), "width");
  spec = tiny_job();
  spec.set_width(16);
  spec.set_bounces(3);
  EXPECT_EQ(api_error_of([&] { validate_job(spec, JobBounds{limits, 4}); }).field(), "bounces");
  spec = tiny_job();  // 32 x 32 x 1 = 1024 > 1000
  const ApiError error = api_error_of([&] { validate_job(spec, JobBounds{limits, 4}); });
  EXPECT_EQ(error.field(), "spp");
  EXPECT_NE(std::string(error.what()).find("1000"), std::string::npos) << error.what();
  spec.set_threads(5);
  spec.set_width(16);
  EXPECT_EQ(api_error_of([&] { validate_job(spec, JobBounds{limits, 4}); }).field(), "threads");
}

// Issue 10's fuzzer finding: a field left out got a default above the server's own limit (bounces 4 on a server
// with --max-bounces 2). Every default now obeys the limits.
TEST(JobValidation, DefaultsObeyTheLimits) {
  ServiceLimits limits;
  limits.max_image_side = 64;
  limits.max_bounces = 2;
  limits.max_spp = 8;
  limits.max_pixel_samples = 64 * 64 * 3;
  v1::RenderJob spec;
  spec.set_scene_id("cornell");
  const v1::RenderJob filled = validate_job(spec, JobBounds{limits, 4});
  EXPECT_EQ(filled.width(), 64);
  EXPECT_EQ(filled.height(), 64);
  EXPECT_EQ(filled.bounces(), 2);
  EXPECT_EQ(filled.spp(), 3);  // min(16, max_spp 8) would be over max_pixel_samples at 64 x 64: as many as fit
  EXPECT_EQ(filled.priority(), 0);
  spec.set_width(8);
  spec.set_height(8);
  EXPECT_EQ(validate_job(spec, JobBounds{limits, 4}).spp(), 8);  // max_spp
  limits.max_bounces = 0;
  EXPECT_EQ(validate_job(spec, JobBounds{limits, 4}).bounces(), 0);
  // The defaults of an unlimited server are job_defaults.h's.
  const JobDefaults d = job_defaults(ServiceLimits{});
  EXPECT_EQ(d.width, 512);
  EXPECT_EQ(d.spp, 16);
  EXPECT_EQ(d.bounces, 4);
}

TEST(JobValidation, ServerWhoseDefaultImageIsOverItsSampleLimitDoesNotStart) {
  ServiceLimits limits;
  limits.max_pixel_samples = 1000;  // 512 x 512 at 1 spp is 262144
  EXPECT_NE(defaults_conflict(limits).find("--max-pixel-samples"), std::string::npos);
  limits.max_image_side = 16;  // 16 x 16: fits
  EXPECT_EQ(defaults_conflict(limits), "");
  TemporaryFolder data;
  ServiceConfig config = test_config(data.path());
  config.limits.max_pixel_samples = 1000;
  EXPECT_THROW({ Backend backend(config); }, std::invalid_argument);
}

TEST(JobValidation, MethodCatalogListsTheDefaultsThatApply) {
  TemporaryFolder data;
  ServiceConfig config = test_config(data.path());
  config.limits.max_bounces = 2;
  Backend backend(config);
  const v1::ListMethodsResponse methods = backend.methods();
  ASSERT_FALSE(methods.methods().empty());
  bool seen = false;
  for (const v1::MethodParameter& p : methods.methods(0).parameters()) {
    if (p.name() != "bounces") continue;
    seen = true;
    EXPECT_EQ(p.default_value(), "2");
    EXPECT_EQ(p.maximum(), "2");
  }
  EXPECT_TRUE(seen);
  v1::RenderJob spec;
  spec.set_scene_id("cornell");
  spec.set_width(8);
  spec.set_height(8);
  spec.set_spp(1);
  EXPECT_EQ(backend.submit_job(spec).job.spec().bounces(), 2);
}

}  // namespace
}  // namespace dacrt::server::testing
