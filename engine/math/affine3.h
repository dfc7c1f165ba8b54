#pragma once
// A 3x4 affine transform (3x3 linear part plus translation), enough to place procedural parts in a scene.
// Points are column vectors: apply(p) = L p + t, and (a * b) applies b first, then a (like matrix products).

#include <cmath>

#include "math/vec3.h"

namespace dacrt {

struct Affine3f {
  /// Row-major linear part, m[row][col]; the identity by default.
  float m[3][3] = {{1.f, 0.f, 0.f}, {0.f, 1.f, 0.f}, {0.f, 0.f, 1.f}};
  Vec3f t{0.f, 0.f, 0.f};

  static Affine3f identity() { return {}; }
  static Affine3f translation(const Vec3f& offset) {
    Affine3f a;
    a.t = offset;
    return a;
  }
  static Affine3f scaling(const Vec3f& s) {
    Affine3f a;
    a.m[0][0] = s.x;
    a.m[1][1] = s.y;
    a.m[2][2] = s.z;
    return a;
  }
  static Affine3f scaling(float s) { return scaling({s, s, s}); }
  /// Right-handed rotation by `radians` about `axis` (need not be unit length; Rodrigues' formula).
  static Affine3f rotation(const Vec3f& axis, float radians) {
    const Vec3f u = normalize(axis);
    const float c = std::cos(radians), s = std::sin(radians), k = 1.f - c;
    Affine3f a;
    a.m[0][0] = c + u.x * u.x * k;       a.m[0][1] = u.x * u.y * k - u.z * s; a.m[0][2] = u.x * u.z * k + u.y * s;
    a.m[1][0] = u.y * u.x * k + u.z * s; a.m[1][1] = c + u.y * u.y * k;       a.m[1][2] = u.y * u.z * k - u.x * s;
    a.m[2][0] = u.z * u.x * k - u.y * s; a.m[2][1] = u.z * u.y * k + u.x * s; a.m[2][2] = c + u.z * u.z * k;
    return a;
  }

  Vec3f apply_vector(const Vec3f& v) const {
    return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
  }
  Vec3f apply_point(const Vec3f& p) const { return apply_vector(p) + t; }

  /// Determinant of the linear part: negative when the transform mirrors (and so flips triangle winding).
  float determinant() const {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }

  Affine3f operator*(const Affine3f& b) const {
    Affine3f r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m[i][0] * b.m[0][j] + m[i][1] * b.m[1][j] + m[i][2] * b.m[2][j];
    r.t = apply_point(b.t);
    return r;
  }
};

}  // namespace dacrt
