#pragma once
// Next-event estimation: one light sample per path vertex, picked from every punctual light
// (KHR_lights_punctual) and every emissive triangle in proportion to its estimated power, plus the density with
// which an emissive triangle hit by a BSDF sample would have been picked (for MIS, Veach 1997 ch. 9).

#include <cstdint>
#include <vector>

#include "math/bbox.h"
#include "math/vec3.h"
#include "render/surface.h"

namespace dacrt {

struct LightSample {
  Vec3f wi;                  ///< unit, from the shading point towards the light
  Vec3f target;              ///< the shadow ray's end (point and spot lights, emissive points moved off their surface)
  bool infinite = false;     ///< a directional light: the shadow ray has no end
  Vec3f radiance_over_pdf;   ///< incident radiance (or irradiance for delta lights) divided by the sampling density
  float pdf = 0.f;           ///< solid-angle density including the pick probability; 0 for delta lights
  bool delta = false;        ///< punctual: no BSDF sample can hit it, so no MIS
};

class LightSampler {
 public:
  /// punctual / emissive: which kinds the effect analysis asked for. `bounds`: the scene's, for the power of
  /// directional lights (pi R^2 E over the bounding sphere).
  LightSampler(const SurfaceShader& shader, const BBox3f& bounds, bool punctual, bool emissive);

  bool empty() const { return cdf_.empty(); }
  size_t punctual_count() const { return punctual_.size(); }
  size_t emissive_triangle_count() const { return emissive_.size(); }

  /// Samples a light as seen from p; false when the sample carries no light (behind a one-sided emitter, out
  /// of a spot cone or range, zero distance).
  bool sample(const Vec3f& p, float u_pick, float u1, float u2, LightSample& out) const;

  /// The solid-angle density with which sample() would produce a point of `triangle` at `distance` whose
  /// emitting side's cosine towards the viewer is cos_light; 0 for triangles that are not sampled.
  float pdf_emissive(uint32_t triangle, float distance, float cos_light) const {
    if (select_pdf_area_.empty() || !(cos_light > 0.f)) return 0.f;
    return select_pdf_area_[triangle] * distance * distance / cos_light;
  }

 private:
  bool sample_punctual(const PunctualLight& light, float pick_pdf, const Vec3f& p, LightSample& out) const;
  /// k: index into emissive_.
  bool sample_triangle(size_t k, float pick_pdf, const Vec3f& p, float u1, float u2,
                       LightSample& out) const;

  /// What sampling a point of an emissive triangle needs, precomputed (no per-sample normal or area).
  struct Emitter {
    Vec3f a, e1, e2;     ///< vertex 0 and the edges to vertices 1 and 2
    Vec3f ng;            ///< unit geometric normal (front side)
    Vec3f emission;      ///< radiance when untextured
    float area;
    float scale;         ///< triangle_scale(): what the offset of a shadow ray's end must clear
    bool double_sided;
    bool textured;       ///< emission from the texture at the sampled UV (SurfaceShader::emission)
  };

  const SurfaceShader& shader_;
  std::vector<const PunctualLight*> punctual_;
  std::vector<uint32_t> emissive_;
  std::vector<Emitter> emitters_;  ///< parallel to emissive_
  std::vector<double> cdf_;             ///< over punctual_ then emissive_, normalised to end at 1
  std::vector<float> select_pdf_area_;  ///< per scene triangle: pick probability / area (0: not an emitter)
};

/// Whether a triangle's emission faces the direction `toward` (unit): the front (ng) side, or both sides for a
/// double-sided material. Returns the cosine on the emitting side, or 0.
float emitting_cosine(const SurfaceHit& hit, const Vec3f& toward);

}  // namespace dacrt
