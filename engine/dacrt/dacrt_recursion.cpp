#include "dacrt/dacrt_recursion.h"

#include "dacrt/conservative_box.h"
#include "dacrt/node_split.h"
#include "dacrt/phase_timer.h"
#include "dacrt/ray_filter.h"

namespace dacrt {
namespace {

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

void trace_chunk(TraversalContext& ctx, size_t ray_begin, size_t ray_count, TriangleRecord* tris) {
  if (cancelled(ctx)) return;
  const size_t root_rays = filter_into(ctx, ctx.soup.scene_bounds, ray_begin, ray_count, FilterSide::front, 0).inside;
  if (root_rays > 0) {
    trace_node(ctx, ray_begin, root_rays, tris, ctx.soup.hittable.size(), ctx.soup.scene_bounds, ctx.soup.centroid_bounds, 0);
  }
}

}  // namespace dacrt
