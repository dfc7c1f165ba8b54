#pragma once
// Sampling a glTF 2.0 animation sampler at a time (glTF 2.0 specification, "Animations" and Appendix C,
// "Animation Sampler Interpolation Modes"): STEP, LINEAR (spherical linear for rotation quaternions) and
// CUBICSPLINE (cubic Hermite with the file's in- and out-tangents, scaled by the keyframe interval). Outside
// the keyframes the first or last value holds, as the specification's viewers do.

#include <cstddef>
#include <vector>

namespace dacrt {

enum class Interpolation { step, linear, cubic_spline };

struct KeyframeTrack {
  std::vector<float> times;   ///< seconds, strictly increasing, at least one
  /// `components` floats per keyframe; for cubic_spline three groups per keyframe: in-tangent, value,
  /// out-tangent (the specification's layout).
  std::vector<float> values;
  size_t components = 1;
  Interpolation mode = Interpolation::linear;
  bool rotation = false;      ///< a unit quaternion (x, y, z, w): slerp for linear, renormalised after cubic

  /// The value of keyframe k (for cubic_spline, the value group, not a tangent).
  const float* value(size_t k) const {
    return values.data() + (mode == Interpolation::cubic_spline ? (3 * k + 1) : k) * components;
  }
};

/// Writes track.components floats of the track at time t into out. The track must be valid (see
/// gltf_animation.h, which checks files' tracks before any is sampled).
void sample_track(const KeyframeTrack& track, double t, float* out);

/// Spherical linear interpolation of unit quaternions a and b (x, y, z, w) at s in [0, 1], along the shorter
/// arc (b negated when a . b < 0); linear and renormalised when they are nearly parallel.
void slerp(const float* a, const float* b, double s, float* out);

}  // namespace dacrt
