#pragma once
// How dacrt-bench decides whether two tracers' closest hits for the same ray are the same answer.
//
// Two float ray/triangle tests (DACRT's watertight test, Embree's) round differently, so the same hit comes back
// with t a few ulps apart, and where two triangles are hit at the same distance (coplanar duplicates, a shared
// edge or vertex) either triangle is right. Counting every such ray as a mismatch buried the real disagreements
// among ties (sibenik.glb's camera rays: 2,707 "mismatches", 2,706 of them ties, 2,704 coplanar duplicates).
// The rule:
//   - same triangle, same t bit for bit: identical;
//   - same triangle, t within tolerance: t_ulp_difference; beyond it: t_mismatch (a real disagreement);
//   - different triangles, both hit, t within tolerance, and the double-precision oracle confirms that the ray
//     meets both triangles there (each within the edge tolerance): tie, not a mismatch;
//   - anything else (hit against miss, t beyond tolerance, or the oracle rejects a triangle): mismatch.
// The tolerances (HitTolerance) come from measured afra/Embree differences (README, "dacrt-bench"); DACRT methods
// among themselves are still required to be identical bit for bit (bench_runner.cpp).

#include <cstdint>

#include "double_oracle.h"
#include "rays/ray_stream.h"

namespace dacrt::bench {

struct HitTolerance {
  /// Relative part of the t tolerance: |t_a - t_b| <= relative * max(t_a, t_b) + the absolute part below.
  double relative = 1e-5;
  /// Absolute part, in units of the ray's coordinate scale (the largest |component| of its origin and of the hit
  /// point) times FLT_EPSILON: the rounding of v - o that both float tests start from. [D] afra and Embree's t
  /// for the same triangle differ by a median of 0.5-1.3 and a 99.99th percentile of at most 37 such units on
  /// conference, sibenik and sponza (primary, mirror and diffuse rays, 1024^2): 64 leaves 0-6 rays per stream
  /// outside, each one an inaccurate DACRT t on a large oblique triangle by the oracle.
  double coordinate_epsilons = 64;
  /// How far outside a triangle (world units, in the same epsilons of the coordinate scale) the oracle may put
  /// the crossing point and still accept a float test's hit: an edge a float test may place that far off.
  double edge_epsilons = 64;
};

/// The coordinate scale of ray i with a hit at distance t: max |component| of the origin and of o + t d.
double coordinate_scale(const RayStream& rays, size_t i, double t);

/// The largest |t_a - t_b| that still counts as the same distance for ray i.
double t_tolerance(const HitTolerance& tolerance, const RayStream& rays, size_t i, double t_a, double t_b);

/// The largest oracle "outside" distance at which a triangle still counts as hit by ray i at distance t.
double edge_tolerance(const HitTolerance& tolerance, const RayStream& rays, size_t i, double t);

enum class HitVerdict { identical, t_ulp_difference, t_mismatch, tie, mismatch };

/// The verdict for ray i, `reference` and `other` being the two tracers' answers (prim, t). `oracle` may be null
/// only when no two triangles differ (then a different triangle is always a mismatch).
HitVerdict judge_hit(const RayStream& rays, size_t i, uint32_t reference_prim, float reference_t,
                     uint32_t other_prim, float other_t, const DoubleOracle* oracle, const HitTolerance& tolerance);

struct HitCounts {
  uint64_t identical = 0;
  uint64_t t_ulp_differences = 0;  ///< same triangle, t differs within tolerance
  uint64_t t_mismatches = 0;       ///< same triangle, t beyond tolerance
  uint64_t ties = 0;               ///< different triangle at the same distance, both confirmed by the oracle
  uint64_t mismatches = 0;         ///< different answers: a hit against a miss, t beyond tolerance, or a bad hit
  uint64_t triangle_differences() const { return ties + mismatches; }  ///< what was reported as mismatches before
  /// Every ray that is not identical bit for bit: what DACRT methods among themselves must keep at 0.
  uint64_t not_identical() const { return t_ulp_differences + t_mismatches + ties + mismatches; }
};

HitCounts compare_hits(const RayStream& rays, const HitStream& reference, const HitStream& other,
                       const DoubleOracle* oracle, const HitTolerance& tolerance);

}  // namespace dacrt::bench
