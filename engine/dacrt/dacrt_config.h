#pragma once
// Every parameter of the two DACRT methods in one place. Defaults follow the papers where they state a value
// (see ../shared/DACRT-NOTES.md §7); the rest are our choices, marked [D] and measured with dacrt-bench.

#include <cstdint>
#include <string>

namespace dacrt {

/// How N_s rays are drawn from a node's rays (Nabata et al. Fig. 9 compares sampling methods).
enum class RaySampling {
  strided,  ///< every |R|/N_s-th ray from a pseudo-random offset: stratified over the node's (sorted) rays [D]
  random,   ///< uniform with replacement, from a per-node deterministic generator
  first,    ///< the first N_s rays of the node
};

/// Where a filter gathers a child's rays within its parent's range.
enum class ChildPlacement {
  front,           ///< both children at the front (Áfra 2012)
  second_at_back,  ///< the second child at the back, where the rays that missed the first child already lie
  fewer_swaps,     ///< whichever end needs fewer record swaps, counted from the mask (so: a two-pass filter)
};

struct DacrtConfig {
  /// K: bins over the centroid bounds of the longest axis; K-1 candidate splits. Not given by the papers;
  /// reimplementations use 4-32 [D: 16].
  int bin_count = 16;
  /// A node becomes a brute-force leaf when it holds fewer rays than this (Áfra: 8).
  int leaf_max_rays = 8;
  /// ... or fewer triangles than this (Áfra: 8).
  int leaf_max_triangles = 8;
  /// C_T and C_I of the split cost C = C_T + C_I (p_L N_L + p_R N_R), Nabata eq. 2; 1 and 1 as in every
  /// reimplementation, the paper's values were not found.
  float traversal_cost = 1.f;
  float intersection_cost = 1.f;

  /// Mechanism 1 (Nabata §4.2): split cost from the fraction alpha of sampled rays that hit each child box,
  /// instead of Áfra's surface-area ratio.
  bool ray_sampled_split_cost = false;
  /// Mechanism 2 (Nabata §4.3): visit first the child that more sampled rays enter first, instead of the side
  /// the node's first ray points to.
  bool sampled_traversal_order = false;
  /// Mechanism 3 (Nabata §4.4): pass all rays to a child unfiltered when its alpha exceeds skip_alpha_threshold.
  bool skip_filtering = false;

  /// N_s: rays sampled per node (Nabata §4.1: 100).
  int sample_count = 100;
  /// Nodes with fewer rays take Áfra's step (SAH, first-ray order, always filter) (Nabata §4.1: 1000).
  int sampling_min_rays = 1000;
  /// A node with enough rays samples only where this fraction of the box tests below it would repay the
  /// sampling's own tests (sampling_decision.h) [D, issue 9]; 0: the seed's rule alone (sampling_min_rays).
  float sampling_expected_saving = 0.15f;
  /// Mechanism 1 takes a split other than the SAH's only where the samples' cost for it is lower than theirs
  /// for the SAH's by this many standard errors of the two estimates (alpha from N_s samples has a standard
  /// error of sqrt(alpha (1 - alpha) / N_s), 5 % at N_s = 100) [D, issue 9]; 0: the cheapest sampled cost, as
  /// published.
  float sampled_split_confidence = 1.f;
  /// 1 - C_bv / (C_child N_child), ~0.5 for a box node (Nabata eqs. 5-6). We skip from 0.6 [D, issue 9]: a
  /// skipped child's missing rays are classified and moved again by both grandchildren's filters, and a record
  /// move costs ~12 box tests here, which eq. 6 does not price; swept over 0.5-0.9 on seven scenes (README),
  /// 0.6 had the best median and lifted the bunny's rows by 2-5 %.
  float skip_alpha_threshold = 0.6f;
  /// C_bv and C_tri, the costs of one ray/box and one ray/triangle test in our kernels, for eq. 5 at children
  /// that will be leaves (filter_skipping.h). Their ratio was measured with dacrt-bench [D].
  float box_test_cost = 1.f;
  float triangle_test_cost = 2.f;
  RaySampling sampling = RaySampling::strided;
  /// Mechanism 2 as our variant (traversal_order.h): the order from the samples that meet both children only,
  /// ties to the first ray's side [D, issue 9]. false: Nabata Algorithm 2's n_L > n_R, as published.
  bool order_from_rays_meeting_both = true;
  /// Nabata Algorithm 2 counts a sample that misses both candidate boxes toward n_R (inf < inf is false).
  /// false counts it for neither side [D, an option to measure].
  bool double_miss_counts_right = true;

  // The shared recursion: both methods take these, so they change no method's decisions, only its speed.
  /// Filter with one pass over each node's records: a block partition that classifies 64 records from each end
  /// just before swapping them (ray_filter.h) [D, issue 9]. false: Áfra's two passes, classify the whole range
  /// into a bit mask, then swap by it. Taken where the end is fixed (the root, and the `front` and
  /// `second_at_back` placements); `fewer_swaps` needs the whole mask first and always takes two passes.
  bool one_pass_filter = true;
  /// Which end of the node's range a child's rays are gathered at (ray_filter.h) [D, issue 9].
  ChildPlacement child_placement = ChildPlacement::fewer_swaps;

  /// Depth beyond which splits are object medians, so the recursion depth stays O(log |T|) on any input
  /// (all centroids equal, one huge triangle among tiny ones) [D].
  int median_split_depth = 48;

  /// Áfra 2012: binned SAH, first-ray order, always filter.
  static DacrtConfig afra() { return {}; }
  /// The recursion and the mechanisms exactly as the papers describe them: two-pass filter, every child's rays
  /// at the front, Algorithm 2's traversal order. (afra().as_published() is Áfra 2012, ours().as_published()
  /// Nabata et al. 2013; the defaults are those plus the named improvements marked "issue 9" above.)
  DacrtConfig as_published() const {
    DacrtConfig c = *this;
    c.one_pass_filter = false;
    c.child_placement = ChildPlacement::front;
    c.order_from_rays_meeting_both = false;
    c.sampling_expected_saving = 0.f;
    c.sampled_split_confidence = 0.f;
    c.skip_alpha_threshold = 0.5f;
    return c;
  }
  /// Nabata et al. 2013: all three ray-aware mechanisms.
  static DacrtConfig ours() {
    DacrtConfig c;
    c.ray_sampled_split_cost = c.sampled_traversal_order = c.skip_filtering = true;
    return c;
  }
  bool any_sampling_mechanism() const { return ray_sampled_split_cost || sampled_traversal_order || skip_filtering; }
};

/// Throws std::invalid_argument naming the first field out of range.
void validate_config(const DacrtConfig& config);

}  // namespace dacrt
