#pragma once
// --explain-mismatches N: who is right where two tracers disagree. For up to N of the rays on which the
// reference and another method return different triangles (or the same triangle at a t beyond tolerance), the
// ray is traced again by brute force in double precision (DoubleOracle) and each side's answer is judged exact,
// fair (right within a float test's rounding of an edge: HitTolerance::edge_epsilons) or wrong. Classes:
//   tie            both right at the same distance: coplanar duplicates, a shared edge or vertex, crossing
//                  surfaces;
//   self_hit       one side wrong at the ray's start (secondary rays leave the primary hit by a Wächter-Binder
//                  offset, rays/ray_generation.cpp): it hits the surface the ray leaves, behind the offset
//                  origin, or misses a real hit there;
//   reference_wrong / other_wrong
//                  the oracle sides with the other: a closer triangle missed, a triangle hit that the ray
//                  passes outside, no hit where there is one, t off the exact distance;
//   edge_graze     both defensible at different distances: one side takes (or skips) a triangle the ray meets
//                  or misses by less than a float rounding of its edge, with no neighbour across that edge;
//   unexplained    the oracle agrees with neither.
// The sample is spread evenly over the stream's disagreements, so counts scale to the whole stream.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "double_oracle.h"
#include "hit_comparison.h"
#include "rays/ray_stream.h"

namespace dacrt::bench {

enum class DisagreementClass { tie, self_hit, reference_wrong, other_wrong, edge_graze, unexplained };
constexpr size_t kDisagreementClasses = 6;
const char* disagreement_class_name(DisagreementClass c);

struct ExplainedRay {
  size_t ray = 0;
  uint32_t reference_prim = 0, other_prim = 0;
  float reference_t = 0, other_t = 0;
  OracleTriangleHit reference_oracle, other_oracle;  ///< each side's triangle in double (not set for a miss)
  OracleClosest truth;                               ///< the brute-force closest hit in double
  uint32_t origin_prim = HitStream::kNoHit;  ///< the triangle the ray starts from (kNoHit: a camera ray)
  double origin_offset = 0;  ///< the largest distance rays/ray_generation.cpp's offset can move this origin
  DisagreementClass verdict = DisagreementClass::unexplained;
  std::string detail;        ///< a few words: which side, and how (e.g. "other: missed a closer triangle")
};

struct MismatchExplanation {
  uint64_t disagreements = 0;  ///< rays with different triangles or t beyond tolerance, in the whole stream
  std::vector<ExplainedRay> sample;
  std::array<uint64_t, kDisagreementClasses> counts{};  ///< over the sample
  /// Sub-counts by `detail`, in first-seen order, over the sample.
  std::vector<std::pair<std::string, uint64_t>> details;
};

/// The distance bound of offset_ray_origin at origin o: 256 ulps per component (1/65536 within 1/32 of 0).
double origin_offset_bound(const RayStream& rays, size_t i);

/// Classifies up to `max_samples` disagreements between `reference` and `other` on `rays` (in parallel).
/// `origin_triangles` (may be null): per ray, the triangle it starts from (BenchStreams::origin_triangles).
MismatchExplanation explain_mismatches(const DoubleOracle& oracle, const RayStream& rays, const HitStream& reference,
                                       const HitStream& other, const std::vector<uint32_t>* origin_triangles,
                                       size_t max_samples, const HitTolerance& tolerance);

}  // namespace dacrt::bench
