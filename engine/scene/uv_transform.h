#pragma once
// KHR_texture_transform: an affine map of a texture's UVs (offset, rotation, scale), applied before sampling.

#include <cmath>

namespace dacrt {

/// The transform as a 2x3 matrix: (u', v') = (m[0] u + m[1] v + m[2], m[3] u + m[4] v + m[5]). Identity
/// without the extension.
struct UvTransform {
  float m[6] = {1.f, 0.f, 0.f, 0.f, 1.f, 0.f};
  bool is_identity() const {
    return m[0] == 1.f && m[1] == 0.f && m[2] == 0.f && m[3] == 0.f && m[4] == 1.f && m[5] == 0.f;
  }
  void apply(float& u, float& v) const {
    const float tu = m[0] * u + m[1] * v + m[2];
    const float tv = m[3] * u + m[4] * v + m[5];
    u = tu;
    v = tv;
  }
  /// A UV difference (a derivative) through the linear part only.
  void apply_to_difference(float& du, float& dv) const {
    const float tu = m[0] * du + m[1] * dv;
    const float tv = m[3] * du + m[4] * dv;
    du = tu;
    dv = tv;
  }
};

/// The extension's matrix, translation(offset) * rotation(rotation) * scale(scale), with the rotation as glTF
/// viewers apply it, the GLSL mat3(cos r, -sin r, 0, sin r, cos r, 0, 0, 0, 1) (column-major), so
/// R = [cos r, sin r; -sin r, cos r] acting on (u, v): TextureTransformTest's arrow then points at its green
/// "correct" marker, the opposite sign at the red "rotated the wrong way" one.
inline UvTransform make_uv_transform(float offset_u, float offset_v, float rotation, float scale_u, float scale_v) {
  const float c = std::cos(rotation), s = std::sin(rotation);
  UvTransform t;
  t.m[0] = c * scale_u;
  t.m[1] = s * scale_v;
  t.m[2] = offset_u;
  t.m[3] = -s * scale_u;
  t.m[4] = c * scale_v;
  t.m[5] = offset_v;
  return t;
}

}  // namespace dacrt
