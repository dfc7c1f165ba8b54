#include "dacrt/dacrt_recursion.h"

#include "dacrt/conservative_box.h"
#include "dacrt/node_split.h"
#include "dacrt/ray_partition.h"

namespace dacrt {
namespace {

/// Tracer::set_cancel_flag's flag, polled with one relaxed load: once it reads true, every node still to be
/// visited returns at once, and no ancestor filters its rays again for its second child on the way out.
bool cancelled(const TraversalContext& ctx) {
  return ctx.cancel != nullptr && ctx.cancel->load(std::memory_order_relaxed);
}

void trace_leaf(TraversalContext& ctx, size_t ray_begin, size_t ray_count, const uint32_t* tri_ids,
                size_t tri_count) {
  ++ctx.stats.leaves;
  ctx.stats.ray_triangle_tests += uint64_t(ray_count) * uint64_t(tri_count);
  const auto leaf = ctx.any_hit ? ctx.kernels.leaf_any : ctx.kernels.leaf_closest;
  leaf(ctx.rays, ctx.soup.vertices.data(), ray_begin, ray_count, tri_ids, tri_count);
}

/// Filters the node's rays into the child's box: the rays that meet it move to the front of the node's range.
size_t filter_into(TraversalContext& ctx, const BBox3f& box, size_t ray_begin, size_t ray_count) {
  ctx.stats.ray_box_tests += ray_count;
  const size_t inside = ctx.kernels.classify_rays(ctx.rays, padded_box(box, ctx.absolute_padding), ray_begin,
                                                  ray_count, ctx.inside_bits);
  if (inside == 0 || inside == ray_count) return inside;
  return partition_rays(ctx.rays, ray_begin, ray_count, ctx.inside_bits);
}

}  // namespace

void trace_node(TraversalContext& ctx, size_t ray_begin, size_t ray_count, uint32_t* tri_ids, size_t tri_count,
                const BBox3f& box, const BBox3f& centroid_bounds, uint32_t depth) {
  if (cancelled(ctx)) return;  // one load per node, against at least a leaf's worth of ray/triangle tests
  ++ctx.stats.nodes;
  if (depth > ctx.stats.max_depth) ctx.stats.max_depth = depth;
  if (ray_count < size_t(ctx.config.leaf_max_rays) || tri_count < size_t(ctx.config.leaf_max_triangles)) {
    trace_leaf(ctx, ray_begin, ray_count, tri_ids, tri_count);
    return;
  }
  const NodeSplit split = split_node(ctx, ray_begin, ray_count, tri_ids, tri_count, box, centroid_bounds, depth);
  uint32_t* left_tris = tri_ids;
  uint32_t* right_tris = tri_ids + split.left.triangle_count;
  for (int visit = 0; visit < 2; ++visit) {
    if (cancelled(ctx)) return;  // before the filter, which may cost millions of ray tests near the root
    const bool left = (visit == 0) == split.left_first;
    const ChildNode& child = left ? split.left : split.right;
    // The child's rays are a prefix of the node's range: the first child's recursion only reorders within it,
    // so the second child filters the node's full set again, now against thit shortened by the first.
    size_t child_rays = ray_count;
    if (child.filter_rays) {
      child_rays = filter_into(ctx, child.box, ray_begin, ray_count);
    } else {
      ++ctx.stats.skipped_filterings;
    }
    if (child_rays > 0) {
      trace_node(ctx, ray_begin, child_rays, left ? left_tris : right_tris, child.triangle_count, child.box,
                 child.centroid_bounds, depth + 1);
    }
  }
}

void trace_chunk(TraversalContext& ctx, size_t ray_begin, size_t ray_count, uint32_t* tri_ids) {
  if (cancelled(ctx)) return;
  const size_t root_rays = filter_into(ctx, ctx.soup.scene_bounds, ray_begin, ray_count);
  if (root_rays > 0) {
    trace_node(ctx, ray_begin, root_rays, tri_ids, ctx.soup.hittable.size(), ctx.soup.scene_bounds, ctx.soup.centroid_bounds, 0);
  }
}

}  // namespace dacrt
