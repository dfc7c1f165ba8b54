#pragma once
// The glTF 2.0 metal/rough BSDF (glTF 2.0 spec, Appendix B) with KHR_materials_transmission and
// KHR_materials_ior, in the shading frame (normal = +z, wo.z > 0):
//
//   f = (1 - metallic) * [ F_d * spec + (1 - E_s(wo)) * ((1 - transmission) * diffuse + transmission * btdf) ]
//       + metallic * F_schlick(baseColor) * spec
//
// spec: GGX with Smith height-correlated G2, alpha = roughness^2; diffuse: Lambert baseColor / pi; btdf: smooth
// refraction through the shading normal tinted by baseColor. F_d is the dielectric layer's Fresnel reflectance
// for the material's IOR (the exact equations, not Schlick: they give F_d = 0 for ior 1, so an index-matched
// dielectric is exactly Lambertian, and total internal reflection for rays leaving a denser medium).
// E_s(wo) is what the dielectric's specular lobe reflects in all (specular_albedo.h): where glTF's reference
// weights the base by 1 - F_d(VdotH), which adds up to 60% energy at grazing angles, this conserves it.
//
// Approximations, stated: rough transmission is traced as smooth refraction (the roughness blurs reflection
// only); GGX below alpha = kSmoothAlpha is a perfect mirror (delta lobe). Transmissive meshes are solid
// dielectrics (rays bend by the IOR), whereas glTF without KHR_materials_volume calls them thin-walled.

#include "math/vec3.h"
#include "render/microfacet.h"

namespace dacrt {

/// The material at a hit point, after textures.
struct BsdfParams {
  Vec3f base_color{1.f, 1.f, 1.f};
  float metallic = 0.f;
  float roughness = 1.f;
  float transmission = 0.f;
  float ior = 1.5f;
};

struct BsdfSample {
  Vec3f wi;             ///< unit, shading frame
  Vec3f weight;         ///< f |wi.z| / pdf: what the path throughput is multiplied by
  float pdf = 0.f;      ///< solid-angle density of wi over the non-delta lobes (0 for a delta sample)
  bool delta = false;   ///< a mirror or refraction: no other strategy can produce wi (no MIS)
  bool transmitted = false;
};

class Bsdf {
 public:
  /// Below this GGX alpha (roughness ~0.03) the specular lobe is a mirror: D would exceed float range soon after.
  static constexpr float kSmoothAlpha = 1e-3f;

  /// wo: unit, wo.z > 0. eta: index of refraction on the far side over the near side (ior when the ray arrives
  /// at the front face, 1 / ior from inside). allow_transmission: the scene analysis's "transmission" stage.
  Bsdf(const BsdfParams& params, const Vec3f& wo, float eta, bool allow_transmission);

  /// Whether any lobe can scatter light (else the path ends here).
  bool scatters() const { return p_spec_ + p_diffuse_ + p_transmit_ > 0.f; }

  /// f(wo, wi) |wi.z| of the non-delta lobes, and their combined sampling density of wi in `pdf`.
  Vec3f eval(const Vec3f& wi, float& pdf) const;

  /// Draws wi from the lobes in proportion to their estimated albedo; false when the sample carries nothing
  /// (below the surface, zero density).
  bool sample(float u_lobe, float u1, float u2, BsdfSample& out) const;

 private:
  Vec3f eval_reflection(const Vec3f& wi, float& pdf) const;

  BsdfParams p_;
  Vec3f wo_;
  float eta_;
  GgxDistribution ggx_;
  bool smooth_;
  float fresnel_wo_ = 0.f;  ///< F_d at the macro normal, for the delta lobes (0 when there are none)
  float specular_albedo_ = 0.f;  ///< E_s(wo) of the dielectric specular lobe
  Vec3f diffuse_f_;              ///< the diffuse lobe's f (constant in wi)
  float lambda_wo_ = 0.f, inv_4_wo_z_ = 0.f, spec_pdf_scale_ = 0.f;  ///< GGX terms of wo alone
  float p_spec_ = 0.f, p_diffuse_ = 0.f, p_transmit_ = 0.f;  ///< lobe probabilities, summing to 1 (or all 0)
};

}  // namespace dacrt
