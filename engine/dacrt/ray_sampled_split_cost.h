#pragma once
// Mechanism 1 of Nabata et al. 2013 (§4.2, eq. 2): the split cost from ray sampling. Instead of a surface-area
// ratio, the probability that a ray of this node reaches a child is the fraction alpha of the N_s sampled rays
// whose live segment meets the child's box (Algorithm 2, counted by KernelTable::count_sample_hits):
//   alpha_L,j = c_L,j / N_s,  alpha_R,j = c_R,j / N_s,  C_j = C_T + C_I (alpha_L,j N_L,j + alpha_R,j N_R,j)
// so a split that does not reduce the number of rays per triangle is no longer chosen.

#include <cmath>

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

/// The variance of ray_sampled_split_cost's estimate: each alpha is a binomial fraction of the N_s samples, with
/// variance alpha (1 - alpha) / N_s, weighted by its child's triangle count.
inline float ray_sampled_split_cost_variance(const SplitCandidates& c, const CandidateCounts& counts, int j,
                                             int sample_count, const DacrtConfig& config) {
  const float n = float(sample_count);
  const float alpha_left = float(counts.hits_left) / n, alpha_right = float(counts.hits_right) / n;
  const float left = config.intersection_cost * float(c.left_count[j]);
  const float right = config.intersection_cost * float(c.right_count[j]);
  return (left * left * alpha_left * (1.f - alpha_left) + right * right * alpha_right * (1.f - alpha_right)) / n;
}

/// Mechanism 1's choice [D, issue 9]: the sampled split replaces the SAH's only where the samples say it is
/// cheaper beyond their own noise, by sampled_split_confidence standard errors of the two estimates (their
/// variances added: the samples are shared, so this overstates the noise of the difference, never understates
/// it). With N_s = 100, a node of a closed object seen from outside (the bunny) otherwise swaps the SAH's split
/// for one whose sampled saving is noise at about half its sampled nodes, and pays more swaps below.
inline int chosen_ray_sampled_split(const SplitCandidates& c, const CandidateCounts* counts, int sample_count,
                                    float node_area, int sah_choice, const DacrtConfig& config) {
  const int sampled = cheapest_ray_sampled_split(c, counts, sample_count, node_area, config);
  if (sampled == sah_choice || config.sampled_split_confidence <= 0.f) return sampled;
  const float saving = ray_sampled_split_cost(c, counts[sah_choice], sah_choice, sample_count, config) -
                       ray_sampled_split_cost(c, counts[sampled], sampled, sample_count, config);
  const float variance = ray_sampled_split_cost_variance(c, counts[sah_choice], sah_choice, sample_count, config) +
                         ray_sampled_split_cost_variance(c, counts[sampled], sampled, sample_count, config);
  return saving > config.sampled_split_confidence * std::sqrt(variance) ? sampled : sah_choice;
}

}  // namespace dacrt
