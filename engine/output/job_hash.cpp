#include "output/job_hash.h"

#include <nlohmann/json.hpp>

#include "output/sha256.h"

namespace dacrt::output {

std::string job_hash(const RenderSettings& s, const std::string& scene_hash) {
  // nlohmann::json keeps object keys sorted and prints floats so that they read back exactly: one text per job.
  nlohmann::json pose = nullptr;
  if (s.camera_pose) {
    const CameraPose& p = *s.camera_pose;
    pose = {{"eye", {p.eye.x, p.eye.y, p.eye.z}},
            {"target", {p.target.x, p.target.y, p.target.z}},
            {"up", {p.up.x, p.up.y, p.up.z}},
            {"vertical_fov_degrees", p.vertical_fov_degrees}};
  }
  const nlohmann::json job = {
      {"scene_hash", scene_hash},
      {"width", s.width},
      {"height", s.height},
      {"spp", s.spp},
      {"bounces", s.bounces},
      {"method", s.method},
      {"seed", s.seed},
      {"camera", s.camera},
      {"camera_pose", pose},
      {"environment", {s.environment.x, s.environment.y, s.environment.z}},
      {"environment_map", s.environment_map},
      {"environment_auto", s.environment_auto},
      {"aovs", s.aovs},
  };
  const std::string text = job.dump();
  return "sha256:" + sha256_hex(text.data(), text.size());
}

}  // namespace dacrt::output
