#pragma once
// The pinhole camera of a render, with the same conventions as make_primary_rays (engine/rays): scanlines from
// the top-left, vertical field of view, aspect width/height, samples jittered uniformly inside their pixel.
// The renderer generates camera rays wave by wave (a range of (sample, pixel) pairs), so it has its own.

#include <cstdint>

#include "math/vec3.h"
#include "scene/camera_pose.h"

namespace dacrt {

class PinholeCamera {
 public:
  /// Throws std::invalid_argument ("camera: ...") for a non-finite or degenerate pose or a field of view
  /// outside (0, 180) degrees.
  PinholeCamera(const CameraPose& pose, int width, int height);

  const Vec3f& eye() const { return eye_; }
  /// The unit direction through the film point (x, y) in pixels from the top-left corner.
  Vec3f direction(float x, float y) const {
    const float sx = 2.f * x * inv_width_ - 1.f;
    const float sy = 1.f - 2.f * y * inv_height_;
    return normalize(forward_ + right_ * (sx * half_width_) + up_ * (sy * half_height_));
  }

 private:
  Vec3f eye_, forward_, right_, up_;
  float half_width_ = 0.f, half_height_ = 0.f, inv_width_ = 0.f, inv_height_ = 0.f;
};

}  // namespace dacrt
