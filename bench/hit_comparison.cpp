#include "hit_comparison.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace dacrt::bench {

double coordinate_scale(const RayStream& rays, size_t i, double t) {
  const double o[3] = {rays.ox[i], rays.oy[i], rays.oz[i]}, d[3] = {rays.dx[i], rays.dy[i], rays.dz[i]};
  double scale = 0;
  for (int k = 0; k < 3; ++k) {
    scale = std::max(scale, std::fabs(o[k]));
    if (std::isfinite(t)) scale = std::max(scale, std::fabs(o[k] + t * d[k]));
  }
  return scale;
}

double t_tolerance(const HitTolerance& tolerance, const RayStream& rays, size_t i, double t_a, double t_b) {
  const double t = std::max(std::fabs(t_a), std::fabs(t_b));
  const double length = std::sqrt(double(rays.dx[i]) * rays.dx[i] + double(rays.dy[i]) * rays.dy[i] +
                                  double(rays.dz[i]) * rays.dz[i]);
  // The absolute part is a distance in world units; t counts in units of the direction's length.
  return tolerance.relative * t +
         tolerance.coordinate_epsilons * FLT_EPSILON * coordinate_scale(rays, i, t) / length;
}

double edge_tolerance(const HitTolerance& tolerance, const RayStream& rays, size_t i, double t) {
  return tolerance.edge_epsilons * FLT_EPSILON * coordinate_scale(rays, i, t);
}

HitVerdict judge_hit(const RayStream& rays, size_t i, uint32_t reference_prim, float reference_t,
                     uint32_t other_prim, float other_t, const DoubleOracle* oracle, const HitTolerance& tolerance) {
  const bool reference_hit = reference_prim != HitStream::kNoHit, other_hit = other_prim != HitStream::kNoHit;
  if (!reference_hit || !other_hit) return reference_hit == other_hit ? HitVerdict::identical : HitVerdict::mismatch;
  const bool close = std::fabs(double(reference_t) - double(other_t)) <=
                     t_tolerance(tolerance, rays, i, reference_t, other_t);
  if (reference_prim == other_prim) {
    if (reference_t == other_t) return HitVerdict::identical;
    return close ? HitVerdict::t_ulp_difference : HitVerdict::t_mismatch;
  }
  if (!close || oracle == nullptr) return HitVerdict::mismatch;
  // Both triangles must really be where the tracers say: the ray crosses each one's plane near the reported t
  // and meets the triangle (to within a float test's edge error).
  const OracleRay ray = oracle_ray(rays, i);
  for (const auto& [prim, t] : {std::pair{reference_prim, reference_t}, std::pair{other_prim, other_t}}) {
    const OracleTriangleHit h = oracle->intersect(ray, prim);
    if (h.degenerate || h.parallel) return HitVerdict::mismatch;
    if (h.outside > edge_tolerance(tolerance, rays, i, t)) return HitVerdict::mismatch;
    if (!(std::fabs(h.t - double(t)) <= t_tolerance(tolerance, rays, i, h.t, t))) return HitVerdict::mismatch;
  }
  return HitVerdict::tie;
}

HitCounts compare_hits(const RayStream& rays, const HitStream& reference, const HitStream& other,
                       const DoubleOracle* oracle, const HitTolerance& tolerance) {
  HitCounts counts;
  for (size_t i = 0; i < other.size(); ++i) {
    switch (judge_hit(rays, i, reference.prim[i], reference.t[i], other.prim[i], other.t[i], oracle, tolerance)) {
      case HitVerdict::identical: ++counts.identical; break;
      case HitVerdict::t_ulp_difference: ++counts.t_ulp_differences; break;
      case HitVerdict::t_mismatch: ++counts.t_mismatches; break;
      case HitVerdict::tie: ++counts.ties; break;
      case HitVerdict::mismatch: ++counts.mismatches; break;
    }
  }
  return counts;
}

}  // namespace dacrt::bench
