#pragma once
// A triangle as the recursion partitions it: its exact bounds and its index into the soup's vertices, 32 bytes.
// Each call copies the scene's records and partitions the copy in place, node by node, as it does the rays, so
// that binning reads a node's triangles one after the other instead of looking their bounds up by index (a cache
// miss per triangle and level: binning cost 54-70 ns a triangle, a third of a small stream's trace) [D, issue 9].

#include <cstdint>

#include "math/bbox.h"

namespace dacrt {

struct alignas(16) TriangleRecord {
  BBox3f bounds;
  uint32_t id = 0;
  uint32_t unused = 0;
  /// The binning's centroid: the centre of the bounds, the same operations as BBox3f::center everywhere.
  Vec3f centroid() const { return bounds.center(); }
};
static_assert(sizeof(TriangleRecord) == 32);

}  // namespace dacrt
