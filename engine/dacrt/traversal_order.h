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

/// Our variant of mechanism 2 [D, issue 9]: the order matters only for rays that meet both children (a ray that
/// meets one child is traced there whatever the order), so count only the samples that meet both, and visit
/// first the child more of them enter first. Algorithm 2's n_L, n_R also count the samples that meet one child
/// (and, by its inf < inf rule, those that meet neither, toward the right): on coherent primary rays these
/// outvoted the nearer child at most nodes (Sibenik, 2,011 of 3,503 sampled nodes against the first ray's side).
/// With no such sample, or a tie, the first ray's side decides, as in Áfra's step.
inline bool order_from_samples_meeting_both(const CandidateCounts& counts, float first_ray_direction_on_axis) {
  if (counts.both_left_first == counts.both_right_first) {
    return first_ray_visits_left_first(first_ray_direction_on_axis);
  }
  return counts.both_left_first > counts.both_right_first;
}

}  // namespace dacrt
