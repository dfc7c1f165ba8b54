#pragma once
// Which child a node visits first. The order never changes a hit (the second child still filters against the
// shortened thit), only how much the first child's hits cull from the second.

#include "dacrt/kernels/kernel_table.h"

namespace dacrt {

/// Áfra 2012: the side the node's first ray points to along the split axis; the left child holds the lower
/// coordinates. Cheap, and right for coherent rays; wrong for about half of the incoherent ones.
inline bool first_ray_visits_left_first(float first_ray_direction_on_axis) {
  return first_ray_direction_on_axis >= 0.f;
}

/// Mechanism 2 of Nabata et al. 2013 (§4.3, Algorithm 1 line 5): the child that more sampled rays enter first,
/// counted during sampling at no extra cost. Strictly more: ties visit the right child first, as in the paper.
inline bool sampled_order_visits_left_first(const CandidateCounts& counts) {
  return counts.first_left > counts.first_right;
}

}  // namespace dacrt
