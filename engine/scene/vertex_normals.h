#pragma once
// Shading normals computed from the triangles: each vertex gets the sum of the face normals around it, each
// weighted by its triangle's area (the unnormalised cross product), so that slivers barely count.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "math/vec3.h"
#include "scene/triangle_mesh.h"

namespace dacrt {

/// Per-vertex sums of area-weighted face normals. Accumulated in double: a face with 1e-23-long edges, or
/// one of 1e20, still has a direction, where float cross products would underflow or overflow.
class FaceNormalSums {
 public:
  explicit FaceNormalSums(size_t vertex_count) : sums_(vertex_count, {0.0, 0.0, 0.0}) {}

  /// Adds cross(b - a, c - a) of triangles [first_triangle, end_triangle) to each of their three vertices.
  void add_triangles(const std::vector<Vec3f>& positions, const std::vector<uint32_t>& indices, size_t first_triangle,
                     size_t end_triangle);
  /// The vertex's sum made unit length; `fallback` when it is zero (a vertex of degenerate triangles only, or
  /// whose faces cancel exactly).
  Vec3f unit(size_t vertex, const Vec3f& fallback) const;

 private:
  std::vector<std::array<double, 3>> sums_;
};

/// Area-weighted vertex normals of the whole mesh, unit length; +z where FaceNormalSums has no direction.
std::vector<Vec3f> area_weighted_vertex_normals(const TriangleMesh& mesh);

}  // namespace dacrt
