#include "render/bsdf.h"

#include <algorithm>
#include <cmath>

#include "render/fresnel.h"
#include "render/sampling.h"
#include "render/specular_albedo.h"

namespace dacrt {
namespace {

/// A lobe that can contribute somewhere but has zero estimated weight at this wo (black metal seen head-on)
/// still gets this share, so that every direction with f > 0 has a density > 0 (no bias).
constexpr float kMinLobeWeight = 1e-3f;

}  // namespace

Bsdf::Bsdf(const BsdfParams& params, const Vec3f& wo, float eta, bool allow_transmission)
    : p_(params),
      wo_(wo),
      eta_(eta),
      ggx_(params.roughness * params.roughness),
      smooth_(params.roughness * params.roughness < kSmoothAlpha) {
  const float m = std::clamp(p_.metallic, 0.f, 1.f);
  const float t = allow_transmission ? std::clamp(p_.transmission, 0.f, 1.f) : 0.f;
  // The macro-normal Fresnel term serves the delta lobes only (mirror, refraction): rough opaque materials,
  // the common case, skip its square root and divisions.
  fresnel_wo_ = smooth_ || t > 0.f ? fresnel_dielectric(wo.z, eta) : 0.f;
  const float albedo = std::max(0.f, luminance(p_.base_color));
  // What the dielectric's specular lobe reflects at wo; the diffuse and transmission lobes share the rest
  // (albedo scaling, specular_albedo.h). For a mirror it is the Fresnel reflectance itself.
  specular_albedo_ = smooth_ ? fresnel_wo_ : dielectric_specular_albedo(wo.z, params.roughness, eta);
  const float rest = 1.f - specular_albedo_;
  // Estimated albedo of each lobe at wo.
  float w_spec = (1.f - m) * specular_albedo_;
  if (m > 0.f) w_spec += m * luminance(fresnel_schlick(p_.base_color, wo.z));
  float w_diffuse = (1.f - m) * (1.f - t) * rest * albedo;
  // Refraction through the macro normal is impossible beyond the critical angle (fresnel_wo_ = 1).
  float w_transmit = fresnel_wo_ < 1.f ? (1.f - m) * t * rest * albedo : 0.f;
  const bool spec_possible = m > 0.f || eta != 1.f;
  if (spec_possible) w_spec = std::max(w_spec, kMinLobeWeight);
  if (!(w_diffuse > 0.f)) w_diffuse = 0.f;
  if (!(w_transmit > 0.f)) w_transmit = 0.f;  // includes total internal reflection (fresnel_wo_ = 1)
  const float total = w_spec + w_diffuse + w_transmit;
  if (total > 0.f && std::isfinite(total)) {
    const float inv_total = 1.f / total;
    p_spec_ = w_spec * inv_total;
    p_diffuse_ = w_diffuse * inv_total;
    p_transmit_ = w_transmit * inv_total;
  }
  p_.metallic = m;
  p_.transmission = t;
  // Everything of eval() that depends on wo alone, computed once per hit (eval runs for NEE and for the
  // sampled direction).
  diffuse_f_ = p_.base_color * ((1.f - m) * (1.f - t) * rest * kInvPi);
  if (!smooth_) {
    lambda_wo_ = ggx_.lambda(wo);
    // One division for both 1 / (4 wo.z) and G1(wo) = 1 / (1 + Lambda(wo)).
    const float inv_both = 1.f / (4.f * wo.z * (1.f + lambda_wo_));
    inv_4_wo_z_ = inv_both * (1.f + lambda_wo_);
    spec_pdf_scale_ = p_spec_ * inv_both;  // p_spec G1(wo) / (4 wo.z)
  }
}

Vec3f Bsdf::eval_reflection(const Vec3f& wi, float& pdf) const {
  pdf = 0.f;
  if (wi.z <= 0.f) return {};
  Vec3f f = diffuse_f_;
  pdf = p_diffuse_ * wi.z * kInvPi;
  if (!smooth_) {
    const Vec3f h_sum = wo_ + wi;
    const float h_len2 = dot(h_sum, h_sum);
    if (h_len2 > 0.f) {
      const Vec3f h = h_sum * (1.f / std::sqrt(h_len2));
      const float wo_h = std::max(0.f, dot(wo_, h));
      const float d = ggx_.d(h);
      // D G2 / (4 wo.z wi.z) with G2 = 1 / (1 + Lambda(wo) + Lambda(wi)) (height-correlated Smith).
      const float microfacet = d * inv_4_wo_z_ / ((1.f + lambda_wo_ + ggx_.lambda(wi)) * wi.z);
      const float m = p_.metallic;
      Vec3f fresnel{0.f, 0.f, 0.f};
      if (m < 1.f) fresnel = Vec3f{1.f, 1.f, 1.f} * ((1.f - m) * fresnel_dielectric(wo_h, eta_));
      if (m > 0.f) fresnel += fresnel_schlick(p_.base_color, wo_h) * m;
      f += fresnel * microfacet;
      pdf += spec_pdf_scale_ * d;
    }
  }
  return f * wi.z;
}

Vec3f Bsdf::eval(const Vec3f& wi, float& pdf) const {
  // Transmission is a delta lobe: no direction below the surface has a density.
  return eval_reflection(wi, pdf);
}

bool Bsdf::sample(float u_lobe, float u1, float u2, BsdfSample& out) const {
  out = BsdfSample{};
  if (!scatters()) return false;
  const float m = p_.metallic;
  if (u_lobe < p_spec_) {
    if (smooth_) {
      out.wi = {-wo_.x, -wo_.y, wo_.z};
      const Vec3f fresnel =
          Vec3f{1.f, 1.f, 1.f} * ((1.f - m) * fresnel_wo_) + fresnel_schlick(p_.base_color, wo_.z) * m;
      out.weight = fresnel * (1.f / p_spec_);
      out.delta = true;
      return !is_black(out.weight);
    }
    const Vec3f h = ggx_.sample_visible_normal(wo_, u1, u2);
    out.wi = h * (2.f * dot(wo_, h)) - wo_;
  } else if (u_lobe < p_spec_ + p_diffuse_) {
    out.wi = sample_cosine_hemisphere(u1, u2);
  } else {
    // Smooth refraction through the shading normal; its density is a delta, its weight the lobe's share.
    Vec3f wt;
    if (!refract(wo_, Vec3f{0.f, 0.f, 1.f}, eta_, wt)) return false;
    out.wi = normalize(wt);
    // Radiance is scaled by 1/eta^2 crossing the interface (Veach 1997, sec. 5.2): it cancels for a closed
    // dielectric, where every path that enters also leaves.
    const float scale = (1.f - m) * p_.transmission * (1.f - specular_albedo_) / (eta_ * eta_ * p_transmit_);
    out.weight = p_.base_color * scale;
    out.delta = true;
    out.transmitted = true;
    return !is_black(out.weight) && is_finite(out.weight);
  }
  // A non-delta lobe: one-sample MIS over the lobes (the weight uses the mixture density).
  if (out.wi.z <= 0.f) return false;
  float pdf = 0.f;
  const Vec3f f = eval_reflection(out.wi, pdf);
  if (!(pdf > 0.f) || !std::isfinite(pdf)) return false;
  out.pdf = pdf;
  out.weight = f * (1.f / pdf);
  return !is_black(out.weight) && is_finite(out.weight);
}

}  // namespace dacrt
