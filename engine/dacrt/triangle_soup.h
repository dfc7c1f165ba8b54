#pragma once
// The per-triangle data the recursion reads: vertices copied out of the index buffer (9 floats each, what the
// leaf broadcasts), and each triangle's bounds and bounds centroid (what the binning reads). It is derived from
// the mesh in one linear pass and holds no hierarchy: DACRT keeps no acceleration structure.

#include <cstdint>
#include <vector>

#include "math/bbox.h"
#include "scene/triangle_mesh.h"

namespace dacrt {

struct TriangleSoup {
  std::vector<float> vertices;   ///< 9 per triangle: v0, v1, v2
  std::vector<BBox3f> bounds;    ///< exact bounds of each triangle
  std::vector<Vec3f> centroids;  ///< centre of each triangle's bounds
  BBox3f scene_bounds;
  BBox3f centroid_bounds;

  size_t size() const { return bounds.size(); }
  static TriangleSoup from_mesh(const TriangleMesh& mesh);
};

}  // namespace dacrt
