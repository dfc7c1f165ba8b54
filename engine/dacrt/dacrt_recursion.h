#pragma once
// The divide-and-conquer recursion shared line for line by `afra` and `ours` (what differs is node_split.cpp):
// a node is a set of rays and a set of triangles; it is a brute-force leaf below the thresholds, otherwise its
// triangles are split in two and each child receives the rays that can reach it (Keller & Wächter 2011,
// Mora 2011, Áfra 2012). The ray records and the triangle index array are partitioned in place: memory is O(R + T), known in
// advance.

#include <cstddef>
#include <cstdint>

#include "dacrt/traversal_context.h"

namespace dacrt {

/// Traces ray records [ray_begin, ray_begin + ray_count) (already filtered against, or passed down to, this
/// node) against tris[0, tri_count), whose exact bounds are `box`. Returns early, the records half traced,
/// once ctx.cancel reads true.
void trace_node(TraversalContext& ctx, size_t ray_begin, size_t ray_count, TriangleRecord* tris, size_t tri_count,
                const BBox3f& box, const BBox3f& centroid_bounds, uint32_t depth);

/// The whole recursion for one chunk of records: filters them against the scene box, then trace_node.
void trace_chunk(TraversalContext& ctx, size_t ray_begin, size_t ray_count, TriangleRecord* tris);

}  // namespace dacrt
