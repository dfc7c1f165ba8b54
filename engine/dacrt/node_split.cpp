#include "dacrt/node_split.h"

#include <cstring>
#include <optional>

#include "dacrt/filter_skipping.h"
#include "dacrt/phase_timer.h"
#include "dacrt/ray_sampled_split_cost.h"
#include "dacrt/ray_sampler.h"
#include "dacrt/sah_split_cost.h"
#include "dacrt/sampling_decision.h"
#include "dacrt/traversal_order.h"
#include "dacrt/triangle_binning.h"

namespace dacrt {
namespace {

FilterBox to_filter_box(const BBox3f& b) {
  return FilterBox{{b.lo.x, b.lo.y, b.lo.z}, {b.hi.x, b.hi.y, b.hi.z}};
}

/// Seeds the sampling of a node from what identifies it in the recursion, not from memory addresses.
uint64_t node_key(size_t ray_count, size_t tri_count, const BBox3f& box, uint32_t depth) {
  uint32_t bits[3];
  std::memcpy(bits, &box.lo, sizeof bits);
  return (uint64_t(depth) << 56) ^ (uint64_t(ray_count) << 24) ^ uint64_t(tri_count) ^
         (uint64_t(bits[0]) << 32 | bits[1]) ^ (uint64_t(bits[2]) << 16);
}

/// The sign of the direction on `axis`, from the reciprocal (same sign; +-0 became +-inf).
float direction_on_axis(const RayArrays& rays, size_t record, int axis) {
  return axis == 0 ? rays.ix[record] : (axis == 1 ? rays.iy[record] : rays.iz[record]);
}

/// What TraceProfile records about a sampled node's decisions: the chosen children's alphas, and where the
/// samples made another choice than Áfra's rules would.
void profile_sampled_decisions(TraversalContext& ctx, const SplitCandidates& candidates, const CandidateCounts* counts,
                               int sample_count, int j, const NodeSplit& split, const Binning& binning,
                               size_t ray_begin, size_t ray_count, float area) {
  TraceProfile& p = *ctx.profile;
  const DacrtConfig& config = ctx.config;
  p.count_alpha(float(counts[j].hits_left) / float(sample_count));
  p.count_alpha(float(counts[j].hits_right) / float(sample_count));
  if (config.ray_sampled_split_cost) {
    ++p.sampled_splits;
    const int sah = cheapest_sah_split(candidates, area, config);
    if (sah != j) {
      ++p.splits_unlike_sah;
      const float saved = ray_sampled_split_cost(candidates, counts[sah], sah, sample_count, config) -
                          ray_sampled_split_cost(candidates, counts[j], j, sample_count, config);
      p.predicted_tests_saved += double(saved) * double(ray_count);
    }
  }
  if (config.sampled_traversal_order) {
    ++p.sampled_orders;
    const bool first_ray = first_ray_visits_left_first(direction_on_axis(ctx.rays, ray_begin, binning.axis));
    if (first_ray != split.left_first) ++p.orders_unlike_first_ray;
  }
  if (config.skip_filtering) {
    p.skip_decisions += 2;
    p.skips += uint64_t(!split.left.filter_rays) + uint64_t(!split.right.filter_rays);
  }
}

}  // namespace

NodeSplit split_node(TraversalContext& ctx, size_t ray_begin, size_t ray_count, TriangleRecord* tris,
                     size_t tri_count, const BBox3f& box, const BBox3f& centroid_bounds, uint32_t depth) {
  const DacrtConfig& config = ctx.config;
  NodeSplit split;
  Binning binning;
  SplitCandidates candidates;
  std::optional<PhaseTimer> binning_timer(std::in_place, ctx.profile, TracePhase::binning, depth);
  binning_timer->count(tri_count);
  const bool binned = depth < uint32_t(config.median_split_depth) &&
                      bin_triangles(tris, tri_count, centroid_bounds, config.bin_count, binning, candidates);
  if (!binned) {
    // Centroids that binning cannot separate, or a recursion this deep: an object median keeps the depth bounded.
    const int axis = centroid_bounds.longest_axis();
    const SplitBounds bounds = median_split(axis, tris, tri_count);
    ++ctx.stats.median_fallbacks;
    split.left = {bounds.left_box, bounds.left_centroids, bounds.left_count, true};
    split.right = {bounds.right_box, bounds.right_centroids, tri_count - bounds.left_count, true};
    split.left_first = first_ray_visits_left_first(direction_on_axis(ctx.rays, ray_begin, axis));
    return split;
  }

  // Nabata et al. §4.1: nodes with enough rays decide from N_s sampled rays; the others take Áfra's step.
  const bool sampled = sampling_pays(ray_count, tri_count, candidates.count, config);
  CandidateCounts counts[kMaxBins];
  int sample_count = 0;
  if (sampled) {
    binning_timer.reset();
    PhaseTimer sampling_timer(ctx.profile, TracePhase::sampling, depth);
    sample_rays(ctx.rays, ray_begin, ray_count, config.sample_count, config.sampling,
                node_key(ray_count, tri_count, box, depth), ctx.samples);
    sample_count = ctx.samples.count;
    FilterBox left[kMaxBins], right[kMaxBins];
    for (int j = 0; j < candidates.count; ++j) {
      left[j] = to_filter_box(candidates.left_box[j]);
      right[j] = to_filter_box(candidates.right_box[j]);
    }
    ctx.kernels.count_sample_hits(ctx.samples, left, right, candidates.count, config.double_miss_counts_right,
                                  counts);
    const uint64_t tests = 2ull * uint64_t(sample_count) * uint64_t(candidates.count);
    ++ctx.stats.sampled_nodes;
    ctx.stats.sampled_rays += uint64_t(sample_count);
    ctx.stats.sample_box_tests += tests;
    ctx.stats.ray_box_tests += tests;
    sampling_timer.count(tests);
  }
  // The binning's time resumes after the sampling (the same call: the candidates' costs, the partition).
  if (!binning_timer) binning_timer.emplace(ctx.profile, TracePhase::binning, depth, /*new_call=*/false);

  const float area = box.surface_area();
  const int sah_choice = cheapest_sah_split(candidates, area, config);
  const int j = (config.ray_sampled_split_cost && sampled)  // mechanism 1
                    ? chosen_ray_sampled_split(candidates, counts, sample_count, area, sah_choice, config)
                    : sah_choice;
  const float first_ray_direction = direction_on_axis(ctx.rays, ray_begin, binning.axis);
  if (config.sampled_traversal_order && sampled) {  // mechanism 2
    split.left_first = config.order_from_rays_meeting_both
                           ? order_from_samples_meeting_both(counts[j], first_ray_direction)
                           : sampled_order_visits_left_first(counts[j]);
  } else {
    split.left_first = first_ray_visits_left_first(first_ray_direction);
  }
  if (config.skip_filtering && sampled) {  // mechanism 3
    const float alpha_left = float(counts[j].hits_left) / float(sample_count);
    const float alpha_right = float(counts[j].hits_right) / float(sample_count);
    split.left.filter_rays =
        !should_skip_filtering(alpha_left, skip_alpha_threshold(candidates.left_count[j], config));
    split.right.filter_rays =
        !should_skip_filtering(alpha_right, skip_alpha_threshold(candidates.right_count[j], config));
  }
  if (ctx.profile && sampled) profile_sampled_decisions(ctx, candidates, counts, sample_count, j, split, binning,
                                                        ray_begin, ray_count, area);
  if (ctx.measure_split_choices && sampled && config.ray_sampled_split_cost) {
    const int k = cheapest_sah_split(candidates, area, config);
    if (k != j) {
      SahAlternative& alt = split.sah;
      alt.valid = true;
      alt.binning = binning;
      alt.last_left_bin = candidates.last_left_bin[k];
      alt.left = {candidates.left_box[k], candidates.left_centroids[k], candidates.left_count[k], true};
      alt.right = {candidates.right_box[k], candidates.right_centroids[k], candidates.right_count[k], true};
      alt.left_first = config.sampled_traversal_order
                           ? (config.order_from_rays_meeting_both
                                  ? order_from_samples_meeting_both(counts[k], first_ray_direction)
                                  : sampled_order_visits_left_first(counts[k]))
                           : first_ray_visits_left_first(first_ray_direction);
      if (config.skip_filtering) {
        alt.left.filter_rays = !should_skip_filtering(float(counts[k].hits_left) / float(sample_count),
                                                      skip_alpha_threshold(candidates.left_count[k], config));
        alt.right.filter_rays = !should_skip_filtering(float(counts[k].hits_right) / float(sample_count),
                                                       skip_alpha_threshold(candidates.right_count[k], config));
      }
    }
  }

  const size_t left_count = partition_triangles(binning, candidates.last_left_bin[j], tris, tri_count);
  split.left.box = candidates.left_box[j];
  split.left.centroid_bounds = candidates.left_centroids[j];
  split.left.triangle_count = left_count;
  split.right.box = candidates.right_box[j];
  split.right.centroid_bounds = candidates.right_centroids[j];
  split.right.triangle_count = tri_count - left_count;
  return split;
}

}  // namespace dacrt
