#pragma once
// The shading normal a hit is shaded with, made consistent with the geometry it belongs to.
//
// Interpolated and normal-mapped normals tilt away from the geometric normal. Tilted far enough, the mirror
// reflection of the view direction about them points into the surface: a path tracer must drop such a sample
// (it would leak light through the surface), and a normal-mapped bump on a glossy metal turns black at its rim
// where a rasterizer, which never checks, shows the environment (Khronos NormalTangentTest's bowls). Schüssler
// et al., "Microfacet-based Normal Mapping for Robust Monte Carlo Path Tracing" (SIGGRAPH Asia 2017), survey the
// fixes; we bend the normal as Blender Cycles does: just enough that the mirror direction stays a little above
// the geometric surface. Normals whose reflection already stays above are returned unchanged.

#include <algorithm>
#include <cmath>

#include "math/vec3.h"

namespace dacrt {

/// `ng` and `wo` unit with dot(wo, ng) > 0 (ng turned to the side wo leaves from), `ns` unit. Returns a unit
/// normal n with dot(wo, n) > 0 and dot(reflect(wo, n), ng) >= min(0.01, 0.9 dot(wo, ng)) (up to rounding):
/// `ns` itself when it already qualifies, else the half vector of wo and the reflection pushed up to that
/// height. A normal behind the surface or facing away from wo is no guide at all and gives way to ng.
inline Vec3f reflection_safe_shading_normal(const Vec3f& ng, const Vec3f& wo, Vec3f ns) {
  const float cos_o = dot(wo, ng);
  if (!(dot(ns, ng) > 0.f) || !(dot(wo, ns) > 1e-4f)) ns = ng;
  // How far above the surface the mirror direction must stay: 0.01 (about 0.6 degrees), less for grazing wo so
  // that the bent normal is never the geometric one's mirror image.
  const float min_height = std::min(0.01f, 0.9f * cos_o);
  const Vec3f r = ns * (2.f * dot(wo, ns)) - wo;
  if (dot(r, ng) >= min_height) return ns;
  // The reflection's direction along the surface, kept; its height raised to min_height.
  Vec3f along = r - ng * dot(r, ng);
  float len2 = dot(along, along);
  if (!(len2 > 1e-12f)) {
    // r straight into the surface (ns and wo on opposite sides of ng's axis): keep wo's own direction along it.
    along = ng * cos_o - wo;
    len2 = dot(along, along);
    if (!(len2 > 1e-12f)) return ng;  // wo is the normal itself: nothing to bend toward
  }
  const Vec3f r_up = along * (std::sqrt(1.f - min_height * min_height) / std::sqrt(len2)) + ng * min_height;
  // The mirror of wo about the half vector of wo and r_up is r_up (both unit).
  const Vec3f h = wo + r_up;
  const float h2 = dot(h, h);
  if (!(h2 > 0.f) || !std::isfinite(h2)) return ng;
  return h * (1.f / std::sqrt(h2));
}

}  // namespace dacrt
