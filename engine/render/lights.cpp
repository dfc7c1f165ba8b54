#include "render/lights.h"

#include <algorithm>
#include <cmath>

#include "rays/ray_generation.h"
#include "render/sampling.h"

namespace dacrt {
namespace {

float triangle_area(const TriangleMesh& mesh, uint32_t t) {
  // In double, so that tiny (1e-4) triangles keep their area.
  const Vec3f a = mesh.vertex(t, 0), b = mesh.vertex(t, 1), c = mesh.vertex(t, 2);
  const double e1[3] = {double(b.x) - a.x, double(b.y) - a.y, double(b.z) - a.z};
  const double e2[3] = {double(c.x) - a.x, double(c.y) - a.y, double(c.z) - a.z};
  const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  return static_cast<float>(0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]));
}

/// Mean luminance of a texture: the pick weight of emitters whose emission is textured (only the weight; the
/// estimate uses the exact texel).
float mean_luminance(const ImageRGBA& image) {
  double sum = 0.0;
  for (size_t i = 0; i < image.pixel_count(); ++i) {
    sum += luminance({image.pixels[4 * i], image.pixels[4 * i + 1], image.pixels[4 * i + 2]});
  }
  return image.pixel_count() ? static_cast<float>(sum / double(image.pixel_count())) : 0.f;
}

/// Estimated emitted power of a punctual light, for picking (KHR_lights_punctual units: candela for point and
/// spot, lux for directional).
double punctual_power(const PunctualLight& l, float scene_radius) {
  const double i = double(l.intensity) * std::max(0.f, luminance(l.color));
  switch (l.type) {
    case PunctualLight::Type::point:
      return 4.0 * kPi * i;
    case PunctualLight::Type::spot: {
      const double mean_cos = 0.5 * (std::cos(l.inner_cone_angle) + std::cos(l.outer_cone_angle));
      return 2.0 * kPi * (1.0 - mean_cos) * i;
    }
    case PunctualLight::Type::directional:
      return kPi * double(scene_radius) * scene_radius * i;
  }
  return 0.0;
}

/// KHR_lights_punctual's recommended range window: smooth to zero at `range`, inverse square inside.
float distance_attenuation(float distance, float range) {
  const float inv_d2 = 1.f / (distance * distance);
  if (range <= 0.f) return inv_d2;
  const float r = distance / range;
  const float window = std::clamp(1.f - (r * r) * (r * r), 0.f, 1.f);
  return window * inv_d2;
}

/// KHR_lights_punctual's spot cone: smoothstep-like falloff between the inner and the outer cone angle.
float spot_attenuation(const PunctualLight& l, const Vec3f& light_to_point) {
  const float cos_outer = std::cos(l.outer_cone_angle);
  const float scale = 1.f / std::max(0.001f, std::cos(l.inner_cone_angle) - cos_outer);
  const float offset = -cos_outer * scale;
  const float cd = dot(normalize(l.direction), light_to_point);
  const float a = std::clamp(cd * scale + offset, 0.f, 1.f);
  return a * a;
}

}  // namespace

float emitting_cosine(const SurfaceHit& hit, const Vec3f& toward) {
  const float c = dot(hit.ng, toward);
  if (c > 0.f) return c;
  return hit.material->double_sided ? -c : 0.f;
}

LightSampler::LightSampler(const SurfaceShader& shader, const BBox3f& bounds, bool punctual, bool emissive)
    : shader_(shader) {
  const RenderScene& scene = shader.scene();
  std::vector<double> power;
  if (punctual) {
    const float radius = bounds.empty() ? 1.f : 0.5f * length(bounds.extent());
    for (const PunctualLight& l : scene.lights) {
      const double w = punctual_power(l, std::max(radius, 1e-6f));
      if (w > 0.0 && std::isfinite(w)) {
        punctual_.push_back(&l);
        power.push_back(w);
      }
    }
  }
  if (emissive) {
    std::vector<float> texture_mean(scene.textures.size(), -1.f);
    for (uint32_t t = 0; t < scene.mesh.triangle_count(); ++t) {
      const Material& m = scene.material_of(t);
      if (!m.is_emissive()) continue;
      const float area = triangle_area(scene.mesh, t);
      if (!(area > 0.f) || !std::isfinite(area)) continue;
      float lum = std::max(0.f, luminance({m.emissive[0], m.emissive[1], m.emissive[2]})) * m.emissive_strength;
      if (m.emissive_texture.present()) {
        float& mean = texture_mean[m.emissive_texture.texture];
        if (mean < 0.f) mean = mean_luminance(scene.textures[m.emissive_texture.texture]);
        lum *= mean;
      }
      const double w = double(kPi) * area * lum * (m.double_sided ? 2.0 : 1.0);
      if (!(w > 0.0) || !std::isfinite(w)) continue;
      Emitter e;
      e.a = scene.mesh.vertex(t, 0);
      e.e1 = scene.mesh.vertex(t, 1) - e.a;
      e.e2 = scene.mesh.vertex(t, 2) - e.a;
      e.ng = geometric_normal(scene.mesh, t);
      e.scale = triangle_scale(scene.mesh, t);
      e.area = area;
      e.double_sided = m.double_sided;
      e.textured = m.emissive_texture.present() && shader.features().textures;
      e.emission = shader.emission(shader.point(t, 1.f / 3.f, 1.f / 3.f));
      emissive_.push_back(t);
      emitters_.push_back(e);
      power.push_back(w);
    }
  }
  double total = 0.0;
  for (double w : power) total += w;
  if (!(total > 0.0) || !std::isfinite(total)) {
    punctual_.clear();
    emissive_.clear();
    emitters_.clear();
    return;
  }
  cdf_.resize(power.size());
  double running = 0.0;
  for (size_t i = 0; i < power.size(); ++i) {
    running += power[i];
    cdf_[i] = running / total;
  }
  cdf_.back() = 1.0;
  if (!emissive_.empty()) {
    select_pdf_area_.assign(scene.mesh.triangle_count(), 0.f);
    for (size_t k = 0; k < emissive_.size(); ++k) {
      const double pick = power[punctual_.size() + k] / total;
      select_pdf_area_[emissive_[k]] = static_cast<float>(pick / emitters_[k].area);
    }
  }
}

bool LightSampler::sample(const Vec3f& p, float u_pick, float u1, float u2, LightSample& out) const {
  if (cdf_.empty()) return false;
  const size_t i = std::min<size_t>(std::upper_bound(cdf_.begin(), cdf_.end(), double(u_pick)) - cdf_.begin(),
                                    cdf_.size() - 1);
  const float pick_pdf = static_cast<float>(cdf_[i] - (i ? cdf_[i - 1] : 0.0));
  if (!(pick_pdf > 0.f)) return false;
  if (i < punctual_.size()) return sample_punctual(*punctual_[i], pick_pdf, p, out);
  return sample_triangle(i - punctual_.size(), pick_pdf, p, u1, u2, out);
}

bool LightSampler::sample_punctual(const PunctualLight& l, float pick_pdf, const Vec3f& p, LightSample& out) const {
  out = LightSample{};
  out.delta = true;
  const Vec3f color = l.color * std::max(0.f, l.intensity);
  if (l.type == PunctualLight::Type::directional) {
    out.wi = -normalize(l.direction);
    out.infinite = true;
    out.radiance_over_pdf = color * (1.f / pick_pdf);
    return is_finite(out.wi) && !is_black(out.radiance_over_pdf);
  }
  const Vec3f to_light = l.position - p;
  const float distance = length(to_light);
  if (!(distance > 0.f) || !std::isfinite(distance)) return false;
  out.wi = to_light * (1.f / distance);
  out.target = l.position;
  float attenuation = distance_attenuation(distance, l.range);
  if (l.type == PunctualLight::Type::spot) attenuation *= spot_attenuation(l, -out.wi);
  out.radiance_over_pdf = color * (attenuation / pick_pdf);
  return is_finite(out.radiance_over_pdf) && !is_black(out.radiance_over_pdf);
}

bool LightSampler::sample_triangle(size_t k, float pick_pdf, const Vec3f& p, float u1, float u2,
                                   LightSample& out) const {
  out = LightSample{};
  const Emitter& e = emitters_[k];
  float b1, b2;
  sample_uniform_triangle(u1, u2, b1, b2);
  const Vec3f q = e.a + e.e1 * b1 + e.e2 * b2;
  const Vec3f to_light = q - p;
  const float d2 = dot(to_light, to_light);
  if (!(d2 > 0.f) || !std::isfinite(d2)) return false;
  const float distance = std::sqrt(d2);
  out.wi = to_light * (1.f / distance);
  float cos_light = -dot(e.ng, out.wi);
  if (cos_light < 0.f && e.double_sided) cos_light = -cos_light;
  if (!(cos_light > 0.f)) return false;
  const Vec3f le = e.textured ? shader_.emission(shader_.point(emissive_[k], b1, b2)) : e.emission;
  if (is_black(le)) return false;
  // Area density 1/A turned into solid angle: d^2 / (A cos_light), times the pick probability.
  out.pdf = pick_pdf * d2 / (e.area * cos_light);
  if (!(out.pdf > 0.f) || !std::isfinite(out.pdf)) return false;
  out.radiance_over_pdf = le * (1.f / out.pdf);
  // Aim at the point moved off the emitter towards p, so the shadow ray cannot hit the emitter itself.
  out.target = offset_ray_origin(q, dot(e.ng, out.wi) < 0.f ? e.ng : -e.ng, e.scale);
  return is_finite(out.radiance_over_pdf);
}

}  // namespace dacrt
