#pragma once
// The per-call working copy of a ray stream shared by the DACRT tracers and the brute-force oracle: validation,
// the 40-byte records of RayArrays (reciprocal directions, DACRT-NOTES §6.2 step 3; thit = tmax; no hit), and
// writing the results back to the caller's order at the end.

#include <atomic>
#include <cstdint>
#include <vector>

#include "dacrt/huge_page_buffer.h"
#include "dacrt/kernels/kernel_table.h"
#include "rays/ray_stream.h"

namespace dacrt {

/// A tracer keeps its PreparedRays between calls, so that a stream of the same size reuses the records.
/// `cancel` (Tracer::set_cancel_flag's flag, may be null) is polled every 65,536 rays: once it reads true, the
/// remaining rays are skipped and the results are garbage, for the caller to discard.
class PreparedRays {
 public:
  /// Validates `rays` (throws RayError naming the first bad ray, as validate_rays does) and fills the records in
  /// stream order, on `threads` threads.
  void prepare(const RayStream& rays, int threads, const std::atomic<bool>* cancel = nullptr);
  const RayArrays& arrays() const { return arrays_; }
  size_t size() const { return size_; }
  /// The largest |coordinate| of any origin: with the scene's, it bounds |p - o| in the triangle test.
  float max_abs_origin() const { return max_abs_origin_; }
  /// Writes each record's thit and prim to its ray's slot in `hits` (the records may have been reordered).
  void write_hits(HitStream& hits, int threads, const std::atomic<bool>* cancel = nullptr) const;
  /// Writes 1 for each ray whose record found any hit (trace_any).
  void write_occlusion(OcclusionStream& occluded, int threads, const std::atomic<bool>* cancel = nullptr) const;

 private:
  HugePageBuffer records_;  ///< the ten arrays of RayArrays, one after the other
  RayArrays arrays_{};
  size_t size_ = 0;
  float max_abs_origin_ = 0.f;
};

}  // namespace dacrt

