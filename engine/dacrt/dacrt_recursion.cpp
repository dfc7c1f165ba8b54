#include "dacrt/dacrt_recursion.h"

#include "dacrt/conservative_box.h"
#include "dacrt/node_split.h"
#include "dacrt/phase_timer.h"
#include "dacrt/ray_filter.h"
#include "dacrt/triangle_binning.h"

#include <x86intrin.h>

#include <vector>

namespace dacrt {
namespace {

/// A node's ray records copied into arrays of their own (padded as PreparedRays pads them), starting at 0.
class CopiedRays {
 public:
  CopiedRays(const RayArrays& r, size_t begin, size_t n) {
    for (auto* v : {&ox_, &oy_, &oz_, &ix_, &iy_, &iz_, &tmin_, &thit_}) v->resize(n + 16, 0.f);
    prim_.resize(n + 16, HitStream::kNoHit);
    ray_.resize(n + 16, 0);
    for (size_t i = 0; i < n; ++i) {
      const size_t k = begin + i;
      ox_[i] = r.ox[k]; oy_[i] = r.oy[k]; oz_[i] = r.oz[k];
      ix_[i] = r.ix[k]; iy_[i] = r.iy[k]; iz_[i] = r.iz[k];
      tmin_[i] = r.tmin[k]; thit_[i] = r.thit[k];
      prim_[i] = r.prim[k]; ray_[i] = r.ray[k];
    }
  }
  RayArrays arrays() {
    return RayArrays{ox_.data(), oy_.data(), oz_.data(), ix_.data(), iy_.data(), iz_.data(),
                     tmin_.data(), thit_.data(), prim_.data(), ray_.data()};
  }

 private:
  std::vector<float> ox_, oy_, oz_, ix_, iy_, iz_, tmin_, thit_;
  std::vector<uint32_t> prim_, ray_;
};

/// Tracer::set_cancel_flag's flag, polled with one relaxed load: once it reads true, every node still to be
/// visited returns at once, and no ancestor filters its rays again for its second child on the way out.
bool cancelled(const TraversalContext& ctx) {
  return ctx.cancel != nullptr && ctx.cancel->load(std::memory_order_relaxed);
}

void trace_leaf(TraversalContext& ctx, size_t ray_begin, size_t ray_count, const TriangleRecord* tris,
                size_t tri_count, uint32_t depth) {
  PhaseTimer timer(ctx.profile, TracePhase::leaves, depth);
  ++ctx.stats.leaves;
  const uint64_t tests = uint64_t(ray_count) * uint64_t(tri_count);
  ctx.stats.ray_triangle_tests += tests;
  timer.count(tests);
  const auto leaf = ctx.any_hit ? ctx.kernels.leaf_any : ctx.kernels.leaf_closest;
  leaf(ctx.rays, ctx.soup.vertices.data(), ray_begin, ray_count, tris, tri_count);
}

/// Filters the node's rays into the child's box: the rays that meet it move to one end of the node's range.
FilterResult filter_into(TraversalContext& ctx, const BBox3f& box, size_t ray_begin, size_t ray_count,
                         FilterSide side, uint32_t depth) {
  ctx.stats.ray_box_tests += ray_count;
  const FilterBox padded = padded_box(box, ctx.absolute_padding);
  if (ctx.config.one_pass_filter && side != FilterSide::fewer_swaps) {
    PhaseTimer timer(ctx.profile, TracePhase::fused_filter, depth);
    const FilterResult r = filter_rays(ctx.kernels, ctx.rays, padded, ray_begin, ray_count, side, true,
                                       ctx.inside_bits);
    ctx.stats.ray_swaps += r.swaps;
    timer.count(ray_count, r.swaps);
    return r;
  }
  // Two passes, each timed on its own: classify into the mask, then swap by it.
  size_t inside = 0;
  {
    PhaseTimer timer(ctx.profile, TracePhase::classification, depth);
    inside = ctx.kernels.classify_rays(ctx.rays, padded, ray_begin, ray_count, ctx.inside_bits);
    timer.count(ray_count);
  }
  PhaseTimer partition_timer(ctx.profile, TracePhase::partition, depth);
  const FilterResult r = partition_by_mask(ctx.rays, ray_begin, ray_count, side, inside, ctx.inside_bits);
  ctx.stats.ray_swaps += r.swaps;
  partition_timer.count(r.swaps, r.swaps);
  return r;
}

/// Where the child visited `visit`-th (0 or 1) gathers its rays (DacrtConfig::child_placement).
FilterSide child_side(const DacrtConfig& config, int visit) {
  switch (config.child_placement) {
    case ChildPlacement::front: return FilterSide::front;
    case ChildPlacement::second_at_back: return visit == 1 ? FilterSide::back : FilterSide::front;
    case ChildPlacement::fewer_swaps: return FilterSide::fewer_swaps;
  }
  return FilterSide::front;
}

void trace_children(TraversalContext& ctx, size_t ray_begin, size_t ray_count, TriangleRecord* tris,
                    const NodeSplit& split, uint32_t depth) {
  TriangleRecord* left_tris = tris;
  TriangleRecord* right_tris = tris + split.left.triangle_count;
  for (int visit = 0; visit < 2; ++visit) {
    if (cancelled(ctx)) return;  // before the filter, which may cost millions of ray tests near the root
    const bool left = (visit == 0) == split.left_first;
    const ChildNode& child = left ? split.left : split.right;
    // The child's rays are gathered at one end of the node's range: the first child's recursion only reorders
    // within its part, so the second child filters the node's full set again, now against thit shortened by the
    // first. The second gathers at the back, where the rays that missed the first child already lie, so that
    // fewer of them move (DacrtConfig::child_placement).
    FilterResult filtered{ray_count, 0, FilterSide::front};
    if (child.filter_rays) {
      filtered = filter_into(ctx, child.box, ray_begin, ray_count, child_side(ctx.config, visit), depth);
    } else {
      ++ctx.stats.skipped_filterings;
    }
    if (filtered.inside > 0) {
      trace_node(ctx, filtered.first(ray_begin, ray_count), filtered.inside, left ? left_tris : right_tris,
                 child.triangle_count, child.box, child.centroid_bounds, depth + 1);
    }
  }
}

/// TracerOptions::profile_split_choices: the node's children as chosen, then, on copies of its ray records and
/// triangles taken before, the children of the SAH's candidate, and what each cost (TraceProfile::split_choices).
/// Only at the top-most such nodes: below one, nothing is traced twice again.
void trace_children_and_sah_alternative(TraversalContext& ctx, size_t ray_begin, size_t ray_count,
                                        TriangleRecord* tris, size_t tri_count, const NodeSplit& split,
                                        uint32_t depth) {
  CopiedRays copy(ctx.rays, ray_begin, ray_count);
  std::vector<TriangleRecord> alt_tris(tris, tris + tri_count);
  ctx.measure_split_choices = false;
  const TraceStats before = ctx.stats;
  const uint64_t chosen_start = __rdtsc();
  trace_children(ctx, ray_begin, ray_count, tris, split, depth);
  const uint64_t chosen_cycles = __rdtsc() - chosen_start;
  ctx.measure_split_choices = true;

  const SahAlternative& sah = split.sah;
  partition_triangles(sah.binning, sah.last_left_bin, alt_tris.data(), tri_count);
  NodeSplit alt;
  alt.left = sah.left;
  alt.right = sah.right;
  alt.left_first = sah.left_first;
  std::vector<uint64_t> mask(ray_count / 64 + 3, 0);
  TraversalContext alt_ctx{ctx.kernels, ctx.config, ctx.soup, copy.arrays(), mask.data(), ctx.absolute_padding,
                           ctx.any_hit, ctx.cancel, {}, {}};
  const uint64_t alt_start = __rdtsc();
  trace_children(alt_ctx, 0, ray_count, alt_tris.data(), alt, depth);
  const uint64_t alt_cycles = __rdtsc() - alt_start;

  SplitChoiceCosts& c = ctx.profile->split_choices;
  ++c.nodes;
  c.rays += ray_count;
  c.chosen.add(chosen_cycles, ctx.stats.ray_box_tests - before.ray_box_tests, ctx.stats.ray_swaps - before.ray_swaps,
               ctx.stats.ray_triangle_tests - before.ray_triangle_tests);
  c.sah.add(alt_cycles, alt_ctx.stats.ray_box_tests, alt_ctx.stats.ray_swaps, alt_ctx.stats.ray_triangle_tests);
}

}  // namespace

void trace_node(TraversalContext& ctx, size_t ray_begin, size_t ray_count, TriangleRecord* tris, size_t tri_count,
                const BBox3f& box, const BBox3f& centroid_bounds, uint32_t depth) {
  if (cancelled(ctx)) return;  // one load per node, against at least a leaf's worth of ray/triangle tests
  ++ctx.stats.nodes;
  if (depth > ctx.stats.max_depth) ctx.stats.max_depth = depth;
  if (ray_count < size_t(ctx.config.leaf_max_rays) || tri_count < size_t(ctx.config.leaf_max_triangles)) {
    trace_leaf(ctx, ray_begin, ray_count, tris, tri_count, depth);
    return;
  }
  const NodeSplit split = split_node(ctx, ray_begin, ray_count, tris, tri_count, box, centroid_bounds, depth);
  if (split.sah.valid) {
    trace_children_and_sah_alternative(ctx, ray_begin, ray_count, tris, tri_count, split, depth);
  } else {
    trace_children(ctx, ray_begin, ray_count, tris, split, depth);
  }
}

void trace_chunk(TraversalContext& ctx, size_t ray_begin, size_t ray_count, TriangleRecord* tris) {
  if (cancelled(ctx)) return;
  const size_t root_rays = filter_into(ctx, ctx.soup.scene_bounds, ray_begin, ray_count, FilterSide::front, 0).inside;
  if (root_rays > 0) {
    trace_node(ctx, ray_begin, root_rays, tris, ctx.soup.hittable.size(), ctx.soup.scene_bounds, ctx.soup.centroid_bounds, 0);
  }
}

}  // namespace dacrt
