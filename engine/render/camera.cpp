#include "render/camera.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace dacrt {

PinholeCamera::PinholeCamera(const CameraPose& pose, int width, int height) : eye_(pose.eye) {
  if (const auto problem = find_camera_pose_problem(pose)) {
    throw std::invalid_argument("camera: " + problem->field + " " + problem->message);
  }
  const Vec3f view = pose.target - pose.eye;
  forward_ = normalize(view);
  const Vec3f side = cross(forward_, pose.up);
  right_ = normalize(side);
  up_ = cross(right_, forward_);
  half_height_ = std::tan(pose.vertical_fov_degrees * (std::numbers::pi_v<float> / 360.f));
  half_width_ = half_height_ * float(width) / float(height);
  inv_width_ = 1.f / float(width);
  inv_height_ = 1.f / float(height);
}

}  // namespace dacrt
