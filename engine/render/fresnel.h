#pragma once
// Fresnel reflectance: the exact unpolarised dielectric equations (used for the dielectric layer, which also
// needs total internal reflection for refraction) and Schlick's approximation (used for metals, as glTF does).

#include <algorithm>
#include <cmath>

#include "math/vec3.h"

namespace dacrt {

/// Reflectance of a smooth dielectric interface for light arriving at cos_i (> 0: on the side the normal points
/// to) with eta = n_transmitted / n_incident. 1 beyond the critical angle. eta = 1 (index matched: no
/// interface) reflects nothing at any angle, which Schlick's formula with F0 = 0 would not give.
inline float fresnel_dielectric(float cos_i, float eta) {
  if (eta == 1.f) return 0.f;
  cos_i = std::clamp(cos_i, -1.f, 1.f);
  if (cos_i < 0.f) {
    eta = 1.f / eta;
    cos_i = -cos_i;
  }
  const float sin2_t = (1.f - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1.f) return 1.f;
  const float cos_t = std::sqrt(std::max(0.f, 1.f - sin2_t));
  const float r_parallel = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  const float r_perpendicular = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  return 0.5f * (r_parallel * r_parallel + r_perpendicular * r_perpendicular);
}

/// Schlick, "An Inexpensive BRDF Model for Physically-based Rendering", 1994: F0 + (1 - F0)(1 - cos)^5 per
/// channel. glTF 2.0 Appendix B uses it with F0 = baseColor for metals.
inline Vec3f fresnel_schlick(const Vec3f& f0, float cos_theta) {
  const float m = std::clamp(1.f - cos_theta, 0.f, 1.f);
  const float m5 = (m * m) * (m * m) * m;
  return {f0.x + (1.f - f0.x) * m5, f0.y + (1.f - f0.y) * m5, f0.z + (1.f - f0.z) * m5};
}

/// Refracts the unit wo (pointing away from the surface, on the side of n) through the interface with
/// eta = n_transmitted / n_incident; false on total internal reflection. wt points away on the other side.
inline bool refract(const Vec3f& wo, const Vec3f& n, float eta, Vec3f& wt) {
  const float cos_i = dot(n, wo);
  const float sin2_t = std::max(0.f, 1.f - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1.f) return false;
  const float cos_t = std::sqrt(1.f - sin2_t);
  wt = (-wo) * (1.f / eta) + n * (cos_i / eta - cos_t);
  return true;
}

}  // namespace dacrt
