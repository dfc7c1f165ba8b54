#pragma once
// The geometry every tracer consumes: an indexed triangle mesh in world space (node transforms already applied).

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "math/bbox.h"
#include "math/vec3.h"

namespace dacrt {

/// Thrown for bad scene input: the message names the source and what is wrong.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TriangleMesh {
  std::vector<Vec3f> positions;
  std::vector<uint32_t> indices;  ///< three per triangle, into positions

  size_t triangle_count() const { return indices.size() / 3; }
  Vec3f vertex(size_t triangle, int corner) const { return positions[indices[3 * triangle + corner]]; }
  BBox3f bounds() const;

  /// Appends a triangle with its own three vertices (no sharing).
  void add_triangle(const Vec3f& a, const Vec3f& b, const Vec3f& c);
  /// Appends another mesh, offsetting its indices.
  void append(const TriangleMesh& other);
};

/// Checks a mesh before any tracer sees it: index count a multiple of 3, indices in range, every position finite.
/// Throws SceneError naming `source` and the first offending element. Degenerate triangles are allowed (never hit).
void validate_mesh(const TriangleMesh& mesh, const std::string& source);

}  // namespace dacrt
