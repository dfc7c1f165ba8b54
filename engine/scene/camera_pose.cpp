#include "scene/camera_pose.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace dacrt {

std::optional<CameraPoseProblem> find_camera_pose_problem(const CameraPose& pose, const CameraPoseNames& names) {
  const auto problem = [](const std::string& field, const std::string& message) {
    return std::optional<CameraPoseProblem>(CameraPoseProblem{field, message});
  };
  if (!is_finite(pose.eye)) return problem(names.eye, "is not finite");
  if (!is_finite(pose.target)) return problem(names.target, "is not finite");
  if (!is_finite(pose.up)) return problem(names.up, "is not finite");
  if (!(pose.vertical_fov_degrees > 0.f && pose.vertical_fov_degrees < 180.f)) {
    std::ostringstream text;
    text << pose.vertical_fov_degrees << " is outside (0, 180) degrees";
    return problem(names.fov, text.str());
  }
  const Vec3f forward = pose.target - pose.eye;
  const float distance = length(forward);
  if (!(distance > 0.f) || !std::isfinite(distance)) {
    return problem(names.target, "must differ from " + names.eye + " (the camera looks from eye to target)");
  }
  const float up_length = length(pose.up);
  if (!(up_length > 0.f) || !std::isfinite(up_length)) return problem(names.up, "must not be zero");
  if (!(length(cross(normalize(forward), pose.up)) > 1e-6f * up_length)) {
    return problem(names.up, "must not be parallel to the viewing direction");
  }
  return std::nullopt;
}

CameraPose frame_bounds(const BBox3f& box, float vertical_fov_degrees) {
  if (!(vertical_fov_degrees > 0.f && vertical_fov_degrees < 180.f)) {
    std::ostringstream msg;
    msg << "frame_bounds: vertical field of view " << vertical_fov_degrees << " degrees is not in (0, 180)";
    throw std::invalid_argument(msg.str());
  }
  if (box.empty() || !is_finite(box.lo) || !is_finite(box.hi)) {
    throw std::invalid_argument("frame_bounds: the box is empty or not finite");
  }
  const Vec3f center = box.center();
  // A degenerate box (one point, or a huge offset from the origin) still needs a distance that float can
  // represent as a step away from the centre: at least a millionth of the centre's magnitude, and 1e-3 absolute.
  const float floor_radius = std::max(1e-3f, 1e-6f * max_abs_component(center));
  const float radius = std::max(0.5f * length(box.extent()), floor_radius);
  const float half_fov = 0.5f * vertical_fov_degrees * std::numbers::pi_v<float> / 180.f;
  // The sphere of radius r is tangent to the view cone at distance r / sin(half_fov); 10% margin around it.
  const float distance = 1.1f * radius / std::sin(half_fov);

  const float azimuth = 30.f * std::numbers::pi_v<float> / 180.f;
  const float elevation = 20.f * std::numbers::pi_v<float> / 180.f;
  const Vec3f direction{std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                        std::cos(azimuth) * std::cos(elevation)};
  CameraPose pose;
  pose.eye = center + direction * distance;
  pose.target = center;
  pose.vertical_fov_degrees = vertical_fov_degrees;
  return pose;
}

}  // namespace dacrt
