// scene/keyframe_interpolation.h against the glTF 2.0 formulas: exact at key frames, closed forms between
// them (a line for LINEAR, a held value for STEP, the Hermite cubic for CUBICSPLINE, a constant angular rate
// for slerp), the first and last values held outside the keys.

#include "scene/keyframe_interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dacrt {
namespace {

KeyframeTrack scalar_track(Interpolation mode, std::vector<float> times, std::vector<float> values) {
  KeyframeTrack t;
  t.times = std::move(times);
  t.values = std::move(values);
  t.components = 1;
  t.mode = mode;
  return t;
}

float at(const KeyframeTrack& track, double time) {
  float v = 0;
  sample_track(track, time, &v);
  return v;
}

TEST(KeyframeInterpolation, StepHoldsEachValueUntilTheNextKey) {
  const KeyframeTrack t = scalar_track(Interpolation::step, {0.f, 1.f, 3.f}, {5.f, -2.f, 7.f});
  EXPECT_EQ(at(t, 0.0), 5.f);
  EXPECT_EQ(at(t, 0.999), 5.f);
  EXPECT_EQ(at(t, 1.0), -2.f);
  EXPECT_EQ(at(t, 2.9), -2.f);
  EXPECT_EQ(at(t, 3.0), 7.f);
  EXPECT_EQ(at(t, -1.0), 5.f) << "before the first key: the first value";
  EXPECT_EQ(at(t, 10.0), 7.f) << "after the last key: the last value";
}

TEST(KeyframeInterpolation, LinearIsExactAtKeysAndAStraightLineBetween) {
  const KeyframeTrack t = scalar_track(Interpolation::linear, {0.5f, 1.5f, 4.f}, {1.f, 3.f, -2.f});
  EXPECT_EQ(at(t, 0.5), 1.f);
  EXPECT_EQ(at(t, 1.5), 3.f);
  EXPECT_EQ(at(t, 4.0), -2.f);
  EXPECT_FLOAT_EQ(at(t, 1.0), 2.f);
  EXPECT_FLOAT_EQ(at(t, 1.75), 3.f + (-5.f) * 0.1f);
  EXPECT_EQ(at(t, 0.0), 1.f);
}

TEST(KeyframeInterpolation, CubicSplineIsTheHermiteCubicWithTangentsScaledByTheInterval) {
  // Keys at 0 and 2 with values 1 and 3, out-tangent 4 at the first, in-tangent -1 at the second.
  KeyframeTrack t = scalar_track(Interpolation::cubic_spline, {0.f, 2.f}, {9.f, 1.f, 4.f, -1.f, 3.f, 9.f});
  EXPECT_EQ(at(t, 0.0), 1.f);
  EXPECT_EQ(at(t, 2.0), 3.f);
  for (double time : {0.3, 1.0, 1.7}) {
    const double s = time / 2.0, dt = 2.0;
    const double want = (2 * s * s * s - 3 * s * s + 1) * 1 + (s * s * s - 2 * s * s + s) * dt * 4 +
                        (-2 * s * s * s + 3 * s * s) * 3 + (s * s * s - s * s) * dt * -1;
    EXPECT_NEAR(at(t, time), want, 1e-5) << time;
  }
  // Its derivative at a key is the tangent: (p(h) - p(0)) / h -> out-tangent 4.
  EXPECT_NEAR((at(t, 1e-3) - at(t, 0.0)) / 1e-3, 4.0, 1e-2);
}

TEST(KeyframeInterpolation, SlerpTurnsAtAConstantRateAlongTheShorterArc) {
  // Rotations about z by 0 and 120 degrees: at s the angle is 120 s degrees.
  const double half = 60.0 * M_PI / 180.0;
  KeyframeTrack t;
  t.times = {0.f, 1.f};
  t.values = {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, float(std::sin(half)), float(std::cos(half))};
  t.components = 4;
  t.rotation = true;
  for (double s : {0.0, 0.25, 0.5, 0.9, 1.0}) {
    float q[4];
    sample_track(t, s, q);
    const double angle = 2.0 * std::atan2(q[2], q[3]);
    EXPECT_NEAR(angle, s * 120.0 * M_PI / 180.0, 1e-5) << s;
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-6);
  }
  // The second key given as -q (the same rotation): still the 120-degree arc, not the 240-degree one.
  for (size_t c = 4; c < 8; ++c) t.values[c] = -t.values[c];
  float q[4];
  sample_track(t, 0.5, q);
  EXPECT_NEAR(std::fabs(2.0 * std::atan2(q[2], q[3])), 60.0 * M_PI / 180.0, 1e-5);
}

TEST(KeyframeInterpolation, VectorsInterpolatePerComponent) {
  KeyframeTrack t;
  t.times = {0.f, 2.f};
  t.values = {0.f, 10.f, -4.f, 2.f, 20.f, 4.f};
  t.components = 3;
  float v[3];
  sample_track(t, 0.5, v);
  EXPECT_FLOAT_EQ(v[0], 0.5f);
  EXPECT_FLOAT_EQ(v[1], 12.5f);
  EXPECT_FLOAT_EQ(v[2], -2.f);
}

}  // namespace
}  // namespace dacrt
