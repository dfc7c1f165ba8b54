#pragma once
// Statistics of one trace call. Counters are gathered per task and merged, so they cost no atomics in hot loops.

#include <cstdint>
#include <memory>

#include "trace/trace_profile.h"

namespace dacrt {

struct TraceStats {
  uint64_t rays = 0;
  uint64_t ray_box_tests = 0;        ///< all ray/box tests: filtering plus the sampled candidate tests
  uint64_t sample_box_tests = 0;     ///< of those, the tests of sampled rays against candidate boxes
  uint64_t ray_triangle_tests = 0;
  uint64_t ray_swaps = 0;            ///< record exchanges of DACRT's ray partition
  uint64_t nodes = 0;                ///< inner nodes plus leaves visited
  uint64_t leaves = 0;
  uint64_t skipped_filterings = 0;   ///< children entered with their parent's rays, unfiltered (Nabata §4.4)
  uint64_t sampled_nodes = 0;        ///< nodes that decided by ray sampling (|R| >= sampling_min_rays)
  uint64_t sampled_rays = 0;
  uint64_t median_fallbacks = 0;     ///< splits that fell back to an object median to keep depth bounded
  uint32_t max_depth = 0;
  double setup_ms = 0;               ///< all but the traversal: validation, the working ray records, results back
  double traverse_ms = 0;            ///< the recursion (or Embree's traversal)
  double trace_ms = 0;               ///< wall time of the whole call
  /// TracerOptions::profile: DACRT's time per phase and depth (null when not asked, and for other tracers).
  std::shared_ptr<TraceProfile> profile;

  /// Adds another task's counters (times are not added: the caller measures wall time).
  void merge_counters(const TraceStats& other) {
    rays += other.rays;
    ray_box_tests += other.ray_box_tests;
    sample_box_tests += other.sample_box_tests;
    ray_triangle_tests += other.ray_triangle_tests;
    ray_swaps += other.ray_swaps;
    nodes += other.nodes;
    leaves += other.leaves;
    skipped_filterings += other.skipped_filterings;
    sampled_nodes += other.sampled_nodes;
    sampled_rays += other.sampled_rays;
    median_fallbacks += other.median_fallbacks;
    if (other.max_depth > max_depth) max_depth = other.max_depth;
    if (other.profile) {
      if (!profile) profile = std::make_shared<TraceProfile>();
      profile->add(*other.profile);
    }
  }
};

}  // namespace dacrt
