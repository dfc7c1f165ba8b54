#include "render/camera.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace dacrt {

PinholeCamera::PinholeCamera(const CameraPose& pose, int width, int height) : eye_(pose.eye) {
  if (!is_finite(pose.eye) || !is_finite(pose.target) || !is_finite(pose.up)) {
    throw std::invalid_argument("camera: non-finite eye, target or up vector");
  }
  const Vec3f view = pose.target - pose.eye;
  if (!(length(view) > 0.f)) throw std::invalid_argument("camera: the eye equals the target");
  if (!(pose.vertical_fov_degrees > 0.f && pose.vertical_fov_degrees < 180.f)) {
    throw std::invalid_argument("camera: vertical field of view " + std::to_string(pose.vertical_fov_degrees) +
                                " is not in (0, 180) degrees");
  }
  forward_ = normalize(view);
  const Vec3f side = cross(forward_, pose.up);
  if (!(length(side) > 1e-6f * length(pose.up))) {
    throw std::invalid_argument("camera: the up vector is zero or parallel to the view direction");
  }
  right_ = normalize(side);
  up_ = cross(right_, forward_);
  half_height_ = std::tan(pose.vertical_fov_degrees * (std::numbers::pi_v<float> / 360.f));
  half_width_ = half_height_ * float(width) / float(height);
  inv_width_ = 1.f / float(width);
  inv_height_ = 1.f / float(height);
}

}  // namespace dacrt
