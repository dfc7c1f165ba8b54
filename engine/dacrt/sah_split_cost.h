#pragma once
// Áfra 2012's split choice: the binned surface area heuristic. The probability that a ray reaching the node
// also reaches a child is taken as the ratio of their surface areas (a uniform-ray-distribution assumption that
// Nabata et al. replace with measured fractions, ray_sampled_split_cost.h).
//   C_j = C_T + C_I (A_L,j / A N_L,j + A_R,j / A N_R,j)

#include "dacrt/dacrt_config.h"
#include "dacrt/triangle_binning.h"

namespace dacrt {

inline float sah_split_cost(const SplitCandidates& c, int j, float node_area, const DacrtConfig& config) {
  // A flat node (all triangles in one axis-aligned plane) has area 0: fall back to triangle counts.
  const float p_left = node_area > 0.f ? c.left_box[j].surface_area() / node_area : 1.f;
  const float p_right = node_area > 0.f ? c.right_box[j].surface_area() / node_area : 1.f;
  return config.traversal_cost +
         config.intersection_cost * (p_left * float(c.left_count[j]) + p_right * float(c.right_count[j]));
}

/// The candidate with the lowest SAH cost (the first of equal ones).
inline int cheapest_sah_split(const SplitCandidates& c, float node_area, const DacrtConfig& config) {
  int best = 0;
  float best_cost = sah_split_cost(c, 0, node_area, config);
  for (int j = 1; j < c.count; ++j) {
    const float cost = sah_split_cost(c, j, node_area, config);
    if (cost < best_cost) { best_cost = cost; best = j; }
  }
  return best;
}

}  // namespace dacrt
