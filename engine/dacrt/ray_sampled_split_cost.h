#pragma once
// Mechanism 1 of Nabata et al. 2013 (§4.2, eq. 2): the split cost from ray sampling. Instead of a surface-area
// ratio, the probability that a ray of this node reaches a child is the fraction alpha of the N_s sampled rays
// whose live segment meets the child's box (Algorithm 2, counted by KernelTable::count_sample_hits):
//   alpha_L,j = c_L,j / N_s,  alpha_R,j = c_R,j / N_s,  C_j = C_T + C_I (alpha_L,j N_L,j + alpha_R,j N_R,j)
// so a split that does not reduce the number of rays per triangle is no longer chosen.

#include "dacrt/dacrt_config.h"
#include "dacrt/kernels/kernel_table.h"
#include "dacrt/sah_split_cost.h"
#include "dacrt/triangle_binning.h"

namespace dacrt {

inline float ray_sampled_split_cost(const SplitCandidates& c, const CandidateCounts& counts, int j, int sample_count,
                                    const DacrtConfig& config) {
  const float alpha_left = float(counts.hits_left) / float(sample_count);
  const float alpha_right = float(counts.hits_right) / float(sample_count);
  return config.traversal_cost +
         config.intersection_cost * (alpha_left * float(c.left_count[j]) + alpha_right * float(c.right_count[j]));
}

/// The candidate with the lowest sampled cost. With only 100 samples several candidates often tie (typically
/// when no sample reaches either side); ties go to the lower SAH cost rather than to the first bin, which would
/// peel one bin per level off the node [D].
inline int cheapest_ray_sampled_split(const SplitCandidates& c, const CandidateCounts* counts, int sample_count,
                                      float node_area, const DacrtConfig& config) {
  int best = 0;
  float best_cost = ray_sampled_split_cost(c, counts[0], 0, sample_count, config);
  float best_sah = sah_split_cost(c, 0, node_area, config);
  for (int j = 1; j < c.count; ++j) {
    const float cost = ray_sampled_split_cost(c, counts[j], j, sample_count, config);
    if (cost > best_cost) continue;
    const float sah = sah_split_cost(c, j, node_area, config);
    if (cost < best_cost || sah < best_sah) { best = j; best_cost = cost; best_sah = sah; }
  }
  return best;
}

}  // namespace dacrt
