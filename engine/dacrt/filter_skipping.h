#pragma once
// Mechanism 3 of Nabata et al. 2013 (§4.4, eqs. 3-6): skip ray filtering where it does not pay.
// Filtering n rays into a child costs n C_bv and saves the (1 - alpha) n rays that miss it their cost in the
// child, about C_child N_child each:  C_filter = n C_bv + alpha n C_child N_child  (eq. 3),
// C_skip = n C_child N_child (eq. 4), so skipping pays when alpha > 1 - C_bv / (C_child N_child) (eq. 5); for a
// box node N_child = 2 and C_child ~ C_bv, hence alpha > 0.5 (eq. 6). Skipping passes a superset of the rays,
// so it can only cost time, never a hit.

#include <cstddef>

#include "dacrt/dacrt_config.h"

namespace dacrt {

/// The alpha above which skipping pays for a child with `child_triangles` triangles. An inner child tests each
/// ray against its two child boxes (N_child = 2, C_child = C_bv: eq. 6, the configured ~0.5). A child that will
/// be a leaf tests each ray against all its triangles instead, so eq. 5 gives 1 - C_bv / (C_tri N_child): an
/// unfiltered ray there costs N_child triangle tests, and skipping must be much more certain to pay.
inline float skip_alpha_threshold(size_t child_triangles, const DacrtConfig& config) {
  if (child_triangles >= size_t(config.leaf_max_triangles)) return config.skip_alpha_threshold;
  return 1.f - config.box_test_cost / (config.triangle_test_cost * float(child_triangles));
}

inline bool should_skip_filtering(float child_alpha, float alpha_threshold) { return child_alpha > alpha_threshold; }

}  // namespace dacrt
