// The glTF metal/rough BSDF and its parts: Fresnel limits, Snell's law, the GGX visible-normal density,
// consistency of sample() with eval(), and energy conservation (a BSDF's albedo never exceeds 1).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/bsdf.h"
#include "render/fresnel.h"
#include "render/microfacet.h"
#include "render/sampling.h"
#include "render/specular_albedo.h"

namespace dacrt {
namespace {

Vec3f direction_at(float cos_theta, float phi = 0.3f) {
  const float s = std::sqrt(std::max(0.f, 1.f - cos_theta * cos_theta));
  return {s * std::cos(phi), s * std::sin(phi), cos_theta};
}

/// A deterministic stream of uniform numbers for Monte Carlo checks.
struct TestRandom {
  uint64_t i = 0;
  float next() { return static_cast<float>(mix64(0x1234 + i++) >> 40) * 0x1p-24f; }
};

TEST(Fresnel, LimitsOfTheDielectricEquations) {
  EXPECT_EQ(fresnel_dielectric(0.3f, 1.f), 0.f);  // index matched: no interface
  EXPECT_NEAR(fresnel_dielectric(1.f, 1.5f), 0.04f, 1e-6f);
  EXPECT_NEAR(fresnel_dielectric(1e-6f, 1.5f), 1.f, 1e-3f);  // grazing
  // From inside glass beyond the critical angle asin(1/1.5) = 41.8 degrees: total internal reflection.
  EXPECT_EQ(fresnel_dielectric(std::cos(0.8f), 1.f / 1.5f), 1.f);
  EXPECT_LT(fresnel_dielectric(std::cos(0.6f), 1.f / 1.5f), 1.f);
  // Seen from either side of the same interface at matching angles the reflectance agrees (reciprocity).
  const float cos_i = 0.8f, eta = 1.5f;
  const float cos_t = std::sqrt(1.f - (1.f - cos_i * cos_i) / (eta * eta));
  EXPECT_NEAR(fresnel_dielectric(cos_i, eta), fresnel_dielectric(cos_t, 1.f / eta), 1e-6f);
}

TEST(Fresnel, SchlickForMetals) {
  const Vec3f f0{0.9f, 0.5f, 0.1f};
  const Vec3f head_on = fresnel_schlick(f0, 1.f);
  EXPECT_FLOAT_EQ(head_on.x, 0.9f);
  EXPECT_FLOAT_EQ(head_on.z, 0.1f);
  const Vec3f grazing = fresnel_schlick(f0, 0.f);
  EXPECT_FLOAT_EQ(grazing.y, 1.f);
}

TEST(Fresnel, RefractionObeysSnell) {
  const Vec3f n{0.f, 0.f, 1.f};
  const Vec3f wo = direction_at(std::cos(0.6f));
  Vec3f wt;
  ASSERT_TRUE(refract(wo, n, 1.5f, wt));
  EXPECT_NEAR(length(wt), 1.f, 1e-6f);
  EXPECT_LT(wt.z, 0.f);
  const float sin_i = std::sin(0.6f);
  const float sin_t = std::sqrt(wt.x * wt.x + wt.y * wt.y);
  EXPECT_NEAR(sin_i, 1.5f * sin_t, 1e-5f);
  // Same plane of incidence, other side.
  EXPECT_NEAR(wt.x * wo.y - wt.y * wo.x, 0.f, 1e-6f);
  EXPECT_LT(wt.x * wo.x, 0.f);
  EXPECT_FALSE(refract(direction_at(std::cos(0.8f)), n, 1.f / 1.5f, wt));  // total internal reflection
}

// The visible-normal density, mapped to reflected directions, integrates to the fraction of reflections that
// stay above the surface, never more than 1. Seen head-on that fraction is P(theta_h < 45 deg) =
// 1 / (1 + alpha^2) (the GGX slope distribution's CDF at tan theta_h = 1).
TEST(Ggx, VisibleNormalReflectionDensityIntegratesToAtMostOne) {
  for (float alpha : {0.1f, 0.5f, 1.f}) {
    const GgxDistribution ggx(alpha);
    for (float cos_o : {1.f, 0.7f, 0.2f}) {
      const Vec3f wo = direction_at(cos_o, 0.f);
      // Midpoint quadrature over the upper hemisphere in (cos theta, phi).
      const int nt = 400, np = 200;
      double integral = 0;
      for (int i = 0; i < nt; ++i) {
        const float ct = (float(i) + 0.5f) / float(nt);
        for (int j = 0; j < np; ++j) {
          const float phi = 2.f * kPi * (float(j) + 0.5f) / float(np);
          const Vec3f wi = direction_at(ct, phi);
          const Vec3f h = normalize(wo + wi);
          integral += ggx.reflection_pdf(wo, h) * (1.0 / nt) * (2.0 * std::numbers::pi / np);
        }
      }
      EXPECT_LT(integral, 1.0 + 0.02) << alpha << " " << cos_o;
      if (cos_o == 1.f) {
        EXPECT_NEAR(integral, 1.0 / (1.0 + double(alpha) * alpha), 0.01) << alpha;
      }
    }
  }
}

TEST(Ggx, SampledNormalsAreVisibleAndUnit) {
  const GgxDistribution ggx(0.3f);
  const Vec3f wo = direction_at(0.4f, 1.f);
  TestRandom rng;
  for (int i = 0; i < 2000; ++i) {
    const Vec3f h = ggx.sample_visible_normal(wo, rng.next(), rng.next());
    EXPECT_NEAR(length(h), 1.f, 1e-5f);
    EXPECT_GE(h.z, 0.f);
    EXPECT_GE(dot(h, wo), -1e-6f);
  }
}

struct Case {
  const char* name;
  BsdfParams params;
  float eta;
};

std::vector<Case> rough_cases() {
  std::vector<Case> cases;
  BsdfParams white_dielectric;
  white_dielectric.roughness = 0.5f;
  cases.push_back({"white rough dielectric", white_dielectric, 1.5f});
  BsdfParams metal;
  metal.metallic = 1.f;
  metal.roughness = 0.3f;
  cases.push_back({"white rough metal", metal, 1.5f});
  BsdfParams mixed;
  mixed.base_color = {0.8f, 0.3f, 0.1f};
  mixed.metallic = 0.4f;
  mixed.roughness = 0.7f;
  cases.push_back({"orange half metal", mixed, 1.5f});
  BsdfParams lambert;
  lambert.ior = 1.f;
  cases.push_back({"lambert (ior 1)", lambert, 1.f});
  return cases;
}

// sample() must return weight = eval / pdf at its own direction, and its pdf must be eval's pdf.
TEST(Bsdf, SampleWeightsAgreeWithEvalAndPdf) {
  for (const Case& c : rough_cases()) {
    for (float cos_o : {0.95f, 0.5f, 0.1f}) {
      const Bsdf bsdf(c.params, direction_at(cos_o), c.eta, false);
      TestRandom rng;
      int checked = 0;
      for (int i = 0; i < 500; ++i) {
        BsdfSample s;
        if (!bsdf.sample(rng.next(), rng.next(), rng.next(), s)) continue;
        ASSERT_FALSE(s.delta);
        float pdf = 0.f;
        const Vec3f f = bsdf.eval(s.wi, pdf);
        ASSERT_GT(pdf, 0.f);
        EXPECT_NEAR(pdf, s.pdf, 1e-4f * pdf) << c.name;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.weight[k], f[k] / pdf, 1e-4f * (1.f + f[k] / pdf)) << c.name;
        ++checked;
      }
      EXPECT_GT(checked, 300) << c.name;
    }
  }
}

// The albedo (mean sample weight) never exceeds 1 for a white material; Lambert with ior 1 is exactly 1.
TEST(Bsdf, WhiteMaterialsConserveEnergy) {
  for (const Case& c : rough_cases()) {
    for (float cos_o : {1.f, 0.6f, 0.15f}) {
      const Bsdf bsdf(c.params, direction_at(cos_o), c.eta, false);
      TestRandom rng;
      const int n = 20000;
      double sum = 0, sum2 = 0;
      for (int i = 0; i < n; ++i) {
        BsdfSample s;
        double w = 0;
        if (bsdf.sample(rng.next(), rng.next(), rng.next(), s)) w = luminance(s.weight);
        sum += w;
        sum2 += w * w;
      }
      const double mean = sum / n;
      const double se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
      const bool white = c.params.base_color.x == 1.f && c.params.base_color.y == 1.f;
      if (white) {
        EXPECT_LT(mean, 1.0 + 4 * se + 1e-2) << c.name << " cos " << cos_o;
      }
      if (white && c.params.metallic == 0.f) {
        // Albedo scaling: the diffuse lobe takes exactly what the specular lobe leaves (within the table's 1%).
        EXPECT_NEAR(mean, 1.0, 4 * se + 1.5e-2) << c.name << " cos " << cos_o;
      }
      if (c.eta == 1.f) {
        EXPECT_NEAR(mean, 1.0, 1e-5) << c.name;
      }
      EXPECT_GT(mean, 0.0) << c.name;
    }
  }
}

// The table against a direct Monte Carlo estimate of the same integral, off its grid points.
TEST(SpecularAlbedo, TableMatchesDirectIntegration) {
  EXPECT_EQ(dielectric_specular_albedo(0.5f, 0.5f, 1.f), 0.f);
  EXPECT_NEAR(dielectric_specular_albedo(0.37f, 0.f, 1.5f), fresnel_dielectric(0.37f, 1.5f), 1e-3f);
  for (float eta : {1.33f, 1.5f, 2.4f, 1.f / 1.5f}) {
    for (float roughness : {0.23f, 0.61f, 0.97f}) {
      for (float mu : {0.93f, 0.41f, 0.12f}) {
        const GgxDistribution ggx(roughness * roughness);
        const Vec3f wo = direction_at(mu, 0.f);
        TestRandom rng;
        double sum = 0;
        const int n = 40000;
        for (int i = 0; i < n; ++i) {
          const Vec3f h = ggx.sample_visible_normal(wo, rng.next(), rng.next());
          const Vec3f wi = h * (2.f * dot(wo, h)) - wo;
          if (wi.z > 0.f) sum += fresnel_dielectric(dot(wo, h), eta) * ggx.g2(wo, wi) / ggx.g1(wo);
        }
        const double direct = sum / n;
        EXPECT_NEAR(dielectric_specular_albedo(mu, roughness, eta), direct, 0.01 + 0.03 * direct)
            << "eta " << eta << " roughness " << roughness << " mu " << mu;
      }
    }
  }
}

TEST(Bsdf, LambertianWithIndexMatchedIorIsBaseColourOverPi) {
  BsdfParams p;
  p.base_color = {0.5f, 0.25f, 1.f};
  p.ior = 1.f;
  const Bsdf bsdf(p, direction_at(0.7f), 1.f, false);
  float pdf = 0.f;
  const Vec3f wi = direction_at(0.4f, 2.f);
  const Vec3f f = bsdf.eval(wi, pdf);
  EXPECT_NEAR(f.x, 0.5f / kPi * 0.4f, 1e-6f);
  EXPECT_NEAR(f.y, 0.25f / kPi * 0.4f, 1e-6f);
  EXPECT_NEAR(pdf, 0.4f / kPi, 1e-6f);
  EXPECT_EQ(bsdf.eval({0.f, 0.6f, -0.8f}, pdf).x, 0.f);  // nothing below the surface
}

TEST(Bsdf, SmoothGlassSplitsIntoFresnelReflectionAndRefraction) {
  BsdfParams glass;
  glass.roughness = 0.f;
  glass.transmission = 1.f;
  const Vec3f wo = direction_at(0.8f);
  const Bsdf bsdf(glass, wo, 1.5f, true);
  const float f = fresnel_dielectric(0.8f, 1.5f);
  TestRandom rng;
  int reflected = 0, refracted = 0;
  for (int i = 0; i < 4000; ++i) {
    BsdfSample s;
    ASSERT_TRUE(bsdf.sample(rng.next(), rng.next(), rng.next(), s));
    ASSERT_TRUE(s.delta);
    if (s.transmitted) {
      ++refracted;
      EXPECT_LT(s.wi.z, 0.f);
      EXPECT_NEAR(s.weight.x, 1.f / (1.5f * 1.5f), 1e-5f);  // the radiance scaling of the interface
    } else {
      ++reflected;
      EXPECT_NEAR(s.wi.z, wo.z, 1e-6f);
      EXPECT_NEAR(s.weight.x, 1.f, 1e-5f);
    }
  }
  EXPECT_NEAR(double(reflected) / 4000.0, f, 0.02);
  // Without the transmission stage the same material is an opaque dielectric: nothing goes through.
  const Bsdf opaque(glass, wo, 1.5f, false);
  for (int i = 0; i < 200; ++i) {
    BsdfSample s;
    if (opaque.sample(rng.next(), rng.next(), rng.next(), s)) {
      EXPECT_FALSE(s.transmitted);
    }
  }
}

TEST(Bsdf, BlackIndexMatchedDielectricDoesNotScatter) {
  BsdfParams black;
  black.base_color = {0.f, 0.f, 0.f};
  black.ior = 1.f;
  EXPECT_FALSE(Bsdf(black, direction_at(0.5f), 1.f, true).scatters());
  black.ior = 1.5f;  // a black dielectric still has its specular reflection
  EXPECT_TRUE(Bsdf(black, direction_at(0.5f), 1.5f, true).scatters());
}

TEST(PathRandom, KeyedByEveryComponentAndDeterministic) {
  const uint64_t key = PathRandom::seed_key(1);
  const PathRandom a(key, 2, 3);
  EXPECT_EQ(a.uniform(Dim::lobe), PathRandom(PathRandom::seed_key(1), 2, 3).uniform(Dim::lobe));
  EXPECT_NE(a.uniform(Dim::lobe), PathRandom(PathRandom::seed_key(2), 2, 3).uniform(Dim::lobe));
  EXPECT_NE(a.uniform(Dim::lobe), PathRandom(key, 3, 3).uniform(Dim::lobe));
  EXPECT_NE(a.uniform(Dim::lobe), PathRandom(key, 2, 4).uniform(Dim::lobe));
  EXPECT_NE(a.uniform(Dim::lobe), a.uniform(Dim::direction));
  EXPECT_NE(a.uniform(Dim::alpha_layers, 0), a.uniform(Dim::alpha_layers, 1));
  // Uniform on [0, 1) across paths, and uncorrelated between neighbouring paths and dimensions.
  const int n = 100000;
  double sum = 0, product_paths = 0, product_dims = 0;
  float previous = 0.f;
  for (int path = 0; path < n; ++path) {
    const PathRandom r(PathRandom::seed_key(9), uint64_t(path), 0);
    const float u = r.uniform(Dim::roulette);
    ASSERT_GE(u, 0.f);
    ASSERT_LT(u, 1.f);
    sum += u;
    product_paths += (u - 0.5) * (previous - 0.5);
    product_dims += (u - 0.5) * (r.uniform(Dim::lobe) - 0.5);
    previous = u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(product_paths / n, 0.0, 0.002);  // the variance of u is 1/12 = 0.083
  EXPECT_NEAR(product_dims / n, 0.0, 0.002);
  // The two halves of a 2D pair are independent too.
  double product_pair = 0;
  for (int path = 0; path < n; ++path) {
    float u, v;
    PathRandom(PathRandom::seed_key(9), uint64_t(path), 1).uniform2(Dim::direction, u, v);
    ASSERT_LT(u, 1.f);
    ASSERT_LT(v, 1.f);
    product_pair += (u - 0.5) * (v - 0.5);
  }
  EXPECT_NEAR(product_pair / n, 0.0, 0.002);
}

}  // namespace
}  // namespace dacrt
