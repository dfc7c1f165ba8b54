#pragma once
// The per-call preparation of a ray stream shared by the DACRT tracers and the brute-force oracle: validation,
// hits reset to "none up to tmax", and zero-fixed reciprocal directions (DACRT-NOTES §6.2 step 3).

#include <vector>

#include "dacrt/kernels/kernel_table.h"
#include "rays/ray_stream.h"

namespace dacrt {

class PreparedRays {
 public:
  /// Validates `rays` (throws RayError), resets `hits` and computes the reciprocals, on `threads` threads.
  void prepare(const RayStream& rays, HitStream& hits, int threads);
  const RayArrays& arrays() const { return arrays_; }
  /// The largest |coordinate| of any origin: with the scene's, it bounds |p - o| in the triangle test.
  float max_abs_origin() const { return max_abs_origin_; }

 private:
  std::vector<float> ix_, iy_, iz_;
  RayArrays arrays_{};
  float max_abs_origin_ = 0.f;
};

/// 1/d, with +-0 (and denormals whose reciprocal overflows) mapped to +-FLT_MAX of the same sign: the slab test
/// then computes (b - o) * huge, which is finite or +-inf but never 0 * inf = NaN (Embree's rcp_safe idea).
float safe_reciprocal(float d);

}  // namespace dacrt
