#include "render/specular_albedo.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/fresnel.h"
#include "render/microfacet.h"

namespace dacrt {
namespace {

constexpr int kF0Steps = 16, kMuSteps = 32, kRoughnessSteps = 32;
constexpr int kStrataU = 8, kStrataV = 16;  // VNDF quadrature: 128 stratified samples per entry

/// sqrt(F0) = |eta - 1| / (eta + 1), inverted: the eta of table row i on each side of the interface.
float eta_of(int i, bool inside) {
  const float x = float(i) / float(kF0Steps - 1) * 0.999f;  // the last row stands for eta ~ 2000 or ~ 1/2000
  const float eta = (1.f + x) / (1.f - x);
  return inside ? 1.f / eta : eta;
}

/// The VNDF quadrature of one (mu, roughness) entry: for each stratified sample, wo.h and the weight
/// G2 / G1(wo) of f cos / pdf without its Fresnel factor. E_s for any eta is then the mean of F(wo.h, eta)
/// times the weight, so the sampling is shared by every eta row.
void quadrature(float mu, float roughness, std::vector<float>& cosines, std::vector<float>& weights) {
  cosines.clear();
  weights.clear();
  const Vec3f wo{std::sqrt(std::max(0.f, 1.f - mu * mu)), 0.f, mu};
  const GgxDistribution ggx(roughness * roughness);
  for (int a = 0; a < kStrataU; ++a) {
    for (int b = 0; b < kStrataV; ++b) {
      const Vec3f h = ggx.sample_visible_normal(wo, (float(a) + 0.5f) / kStrataU, (float(b) + 0.5f) / kStrataV);
      const float wo_h = dot(wo, h);
      const Vec3f wi = h * (2.f * wo_h) - wo;
      if (wi.z <= 0.f || wo_h <= 0.f) continue;  // reflected below the surface: lost (single scattering)
      cosines.push_back(wo_h);
      weights.push_back(ggx.g2(wo, wi) / ggx.g1(wo));
    }
  }
}

struct Table {
  std::vector<float> values[2];  ///< [outside, inside][f0][mu][roughness]

  Table() {
    for (auto& v : values) v.resize(size_t(kF0Steps) * kMuSteps * kRoughnessSteps);
    std::vector<float> cosines, weights;
    for (int j = 0; j < kMuSteps; ++j) {
      const float x = float(j) / float(kMuSteps - 1);
      const float mu = std::max(x * x, 1e-4f);
      for (int k = 0; k < kRoughnessSteps; ++k) {
        const float roughness = float(k) / float(kRoughnessSteps - 1);
        const bool smooth = roughness * roughness < 1e-3f;  // Bsdf::kSmoothAlpha: a mirror, E_s = F(mu)
        if (!smooth) quadrature(mu, roughness, cosines, weights);
        for (int side = 0; side < 2; ++side) {
          for (int i = 0; i < kF0Steps; ++i) {
            const float eta = eta_of(i, side == 1);
            double e = 0.0;
            if (eta == 1.f) {
              e = 0.0;
            } else if (smooth) {
              e = fresnel_dielectric(mu, eta);
            } else {
              for (size_t s = 0; s < cosines.size(); ++s) e += fresnel_dielectric(cosines[s], eta) * weights[s];
              e /= double(kStrataU * kStrataV);
            }
            values[side][(size_t(i) * kMuSteps + j) * kRoughnessSteps + k] = static_cast<float>(e);
          }
        }
      }
    }
  }

  float at(int side, int i, int j, int k) const {
    return values[side][(size_t(i) * kMuSteps + j) * kRoughnessSteps + k];
  }
};

const Table& table() {
  static const Table t;  // built once, thread-safe (C++11 static initialisation)
  return t;
}

/// Splits a coordinate in [0, steps - 1] into a cell and a fraction.
void cell(float c, int steps, int& i, float& f) {
  c = std::clamp(c, 0.f, float(steps - 1));
  i = std::min(static_cast<int>(c), steps - 2);
  f = c - float(i);
}

}  // namespace

float dielectric_specular_albedo(float mu, float roughness, float eta) {
  if (eta == 1.f || !(eta > 0.f)) return 0.f;
  const Table& t = table();
  const int side = eta > 1.f ? 0 : 1;
  const float x_f0 = std::fabs(eta - 1.f) / (eta + 1.f) / 0.999f;
  int i, j, k;
  float fi, fj, fk;
  cell(x_f0 * float(kF0Steps - 1), kF0Steps, i, fi);
  cell(std::sqrt(std::clamp(mu, 0.f, 1.f)) * float(kMuSteps - 1), kMuSteps, j, fj);
  cell(std::clamp(roughness, 0.f, 1.f) * float(kRoughnessSteps - 1), kRoughnessSteps, k, fk);
  float result = 0.f;
  for (int di = 0; di < 2; ++di) {
    for (int dj = 0; dj < 2; ++dj) {
      for (int dk = 0; dk < 2; ++dk) {
        const float w = (di ? fi : 1.f - fi) * (dj ? fj : 1.f - fj) * (dk ? fk : 1.f - fk);
        if (w != 0.f) result += w * t.at(side, i + di, j + dj, k + dk);
      }
    }
  }
  return std::clamp(result, 0.f, 1.f);
}

}  // namespace dacrt
