#pragma once
// The per-triangle data the recursion reads: vertices copied out of the index buffer (9 floats each, what the
// leaf broadcasts), and each triangle's bounds and bounds centroid (what the binning reads). It is derived from
// the mesh in one linear pass and holds no hierarchy: DACRT keeps no acceleration structure.

#include <atomic>
#include <cstdint>
#include <vector>

#include "dacrt/triangle_record.h"
#include "math/bbox.h"
#include "scene/triangle_mesh.h"

namespace dacrt {

struct TriangleSoup {
  std::vector<float> vertices;   ///< 9 per triangle: v0, v1, v2
  /// The triangles that can be hit, in index order, with their exact bounds (what each call copies and
  /// partitions). A degenerate triangle (zero area: its exact edge cross product is 0) is left out: the watertight
  /// test alone can still accept one after its shear rounds, and a triangle with no area has no surface to hit.
  std::vector<TriangleRecord> hittable;
  BBox3f scene_bounds;     ///< of the hittable triangles
  BBox3f centroid_bounds;  ///< of the hittable triangles

  size_t size() const { return vertices.size() / 9; }
  /// `cancel` (Tracer::set_cancel_flag's flag, may be null) is polled every 65,536 triangles; once it is seen
  /// raised, the soup returned is incomplete and the caller discards it.
  static TriangleSoup from_mesh(const TriangleMesh& mesh, const std::atomic<bool>* cancel = nullptr);
};

/// Exact: the edge differences of floats and their products are exact in double, so the cross product is 0
/// exactly when the three vertices are collinear (or two coincide).
bool is_degenerate_triangle(const Vec3f& a, const Vec3f& b, const Vec3f& c);



}  // namespace dacrt
