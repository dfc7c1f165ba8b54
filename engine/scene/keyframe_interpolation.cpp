#include "scene/keyframe_interpolation.h"

#include <algorithm>
#include <cmath>

namespace dacrt {
namespace {

void normalise(float* q, size_t n) {
  double len2 = 0;
  for (size_t c = 0; c < n; ++c) len2 += double(q[c]) * q[c];
  if (!(len2 > 0.0)) return;
  const double inv = 1.0 / std::sqrt(len2);
  for (size_t c = 0; c < n; ++c) q[c] = float(q[c] * inv);
}

}  // namespace

void slerp(const float* a, const float* b, double s, float* out) {
  double dot = 0;
  for (int c = 0; c < 4; ++c) dot += double(a[c]) * b[c];
  // q and -q are the same rotation: take the shorter way round (Appendix C's "shortest path").
  const double sign = dot < 0.0 ? -1.0 : 1.0;
  dot = std::fabs(dot);
  double wa = 1.0 - s, wb = s;
  if (dot < 0.9995) {
    const double angle = std::acos(std::min(1.0, dot));
    const double inv_sin = 1.0 / std::sin(angle);
    wa = std::sin((1.0 - s) * angle) * inv_sin;
    wb = std::sin(s * angle) * inv_sin;
  }
  for (int c = 0; c < 4; ++c) out[c] = float(wa * a[c] + sign * wb * b[c]);
  normalise(out, 4);
}

void sample_track(const KeyframeTrack& track, double t, float* out) {
  const size_t n = track.times.size(), m = track.components;
  const auto copy = [&](size_t k) { std::copy(track.value(k), track.value(k) + m, out); };
  if (n == 1 || t <= track.times.front()) return copy(0);
  if (t >= track.times.back()) return copy(n - 1);
  // The segment [t_k, t_(k+1)) that holds t.
  const size_t k = size_t(std::upper_bound(track.times.begin(), track.times.end(), float(t)) - track.times.begin()) - 1;
  const double t0 = track.times[k], t1 = track.times[k + 1];
  const double dt = t1 - t0;
  const double s = std::clamp((t - t0) / dt, 0.0, 1.0);
  switch (track.mode) {
    case Interpolation::step:
      return copy(k);
    case Interpolation::linear:
      if (track.rotation) return slerp(track.value(k), track.value(k + 1), s, out);
      for (size_t c = 0; c < m; ++c) out[c] = float((1.0 - s) * track.value(k)[c] + s * track.value(k + 1)[c]);
      return;
    case Interpolation::cubic_spline: {
      // Appendix C: p(s) = (2s^3 - 3s^2 + 1) v_k + (s^3 - 2s^2 + s) dt b_k + (-2s^3 + 3s^2) v_(k+1)
      //                   + (s^3 - s^2) dt a_(k+1), with b_k the out-tangent of k and a_(k+1) the in-tangent.
      const float* v0 = track.value(k);
      const float* b0 = v0 + m;                    // out-tangent of k
      const float* v1 = track.value(k + 1);
      const float* a1 = v1 - m;                    // in-tangent of k + 1
      const double s2 = s * s, s3 = s2 * s;
      const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
      for (size_t c = 0; c < m; ++c) out[c] = float(h00 * v0[c] + h10 * dt * b0[c] + h01 * v1[c] + h11 * dt * a1[c]);
      if (track.rotation) normalise(out, m);
      return;
    }
  }
}

}  // namespace dacrt
