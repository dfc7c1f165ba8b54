#pragma once
// The isotropic GGX (Trowbridge-Reitz) microfacet distribution in the shading frame (normal = +z), with the
// Smith height-correlated masking-shadowing term and sampling of the visible normals.
// Walter et al., "Microfacet Models for Refraction through Rough Surfaces", EGSR 2007 (D, Lambda);
// Heitz, "Understanding the Masking-Shadowing Function", JCGT 3(2), 2014 (G2 = 1 / (1 + L(o) + L(i)));
// Heitz, "Sampling the GGX Distribution of Visible Normals", JCGT 7(4), 2018 (sample_visible_normal).

#include <algorithm>
#include <cmath>

#include "math/vec3.h"
#include "render/sampling.h"

namespace dacrt {

class GgxDistribution {
 public:
  /// glTF: alpha = roughness^2 (glTF 2.0 spec, Appendix B).
  explicit GgxDistribution(float alpha) : alpha_(alpha), alpha2_(alpha * alpha) {}

  float alpha() const { return alpha_; }

  /// D(h) for a unit half vector h in the shading frame; 0 below the surface.
  float d(const Vec3f& h) const {
    if (h.z <= 0.f) return 0.f;
    const float k = h.z * h.z * (alpha2_ - 1.f) + 1.f;
    return alpha2_ / (kPi * k * k);
  }

  /// Smith's Lambda(w): (-1 + sqrt(1 + alpha^2 tan^2 theta)) / 2, written without tan so that w.z -> 0 stays
  /// finite (Lambda -> inf gives G -> 0, which is the right limit).
  float lambda(const Vec3f& w) const {
    const float z2 = w.z * w.z;
    if (z2 == 0.f) return INFINITY;
    const float tan2 = std::max(0.f, w.x * w.x + w.y * w.y) / z2;
    return 0.5f * (-1.f + std::sqrt(1.f + alpha2_ * tan2));
  }
  float g1(const Vec3f& w) const { return 1.f / (1.f + lambda(w)); }
  float g2(const Vec3f& wo, const Vec3f& wi) const { return 1.f / (1.f + lambda(wo) + lambda(wi)); }

  /// A microfacet normal distributed as D_wo(h) = G1(wo) max(0, wo.h) D(h) / wo.z, for wo.z > 0.
  Vec3f sample_visible_normal(const Vec3f& wo, float u1, float u2) const {
    // Stretch the view direction to the hemisphere configuration (alpha = 1).
    const Vec3f vh = normalize(Vec3f{alpha_ * wo.x, alpha_ * wo.y, wo.z});
    const float lensq = vh.x * vh.x + vh.y * vh.y;
    const Vec3f t1 = lensq > 0.f ? Vec3f{-vh.y, vh.x, 0.f} * (1.f / std::sqrt(lensq)) : Vec3f{1.f, 0.f, 0.f};
    const Vec3f t2 = cross(vh, t1);
    // A uniform point of the disk, warped onto the visible half of the projected hemisphere.
    const float r = std::sqrt(u1);
    const float phi = 2.f * kPi * u2;
    const float p1 = r * std::cos(phi);
    const float s = 0.5f * (1.f + vh.z);
    const float p2 = (1.f - s) * std::sqrt(std::max(0.f, 1.f - p1 * p1)) + s * r * std::sin(phi);
    const Vec3f nh = t1 * p1 + t2 * p2 + vh * std::sqrt(std::max(0.f, 1.f - p1 * p1 - p2 * p2));
    // Unstretch back to the ellipsoid configuration.
    return normalize(Vec3f{alpha_ * nh.x, alpha_ * nh.y, std::max(0.f, nh.z)});
  }

  /// Density of wi = reflect(wo, h) for h from sample_visible_normal: D_wo(h) / (4 wo.h) = G1(wo) D(h) / (4 wo.z).
  float reflection_pdf(const Vec3f& wo, const Vec3f& h) const {
    if (wo.z <= 0.f) return 0.f;
    return g1(wo) * d(h) / (4.f * wo.z);
  }

 private:
  float alpha_, alpha2_;
};

}  // namespace dacrt
