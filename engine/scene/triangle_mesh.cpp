#include "scene/triangle_mesh.h"

#include <cmath>
#include <sstream>

namespace dacrt {

BBox3f TriangleMesh::bounds() const {
  BBox3f box;
  for (uint32_t index : indices) box.extend(positions[index]);
  return box;
}

void TriangleMesh::add_triangle(const Vec3f& a, const Vec3f& b, const Vec3f& c) {
  const auto base = static_cast<uint32_t>(positions.size());
  positions.insert(positions.end(), {a, b, c});
  indices.insert(indices.end(), {base, base + 1, base + 2});
}

void TriangleMesh::append(const TriangleMesh& other) {
  const auto base = static_cast<uint32_t>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  // No reserve here: an exact reserve per call defeats the vector's geometric growth and made building a
  // scene from many parts quadratic.
  for (uint32_t index : other.indices) indices.push_back(base + index);
}

void validate_mesh(const TriangleMesh& mesh, const std::string& source) {
  if (mesh.indices.size() % 3 != 0) {
    std::ostringstream msg;
    msg << source << ": index count " << mesh.indices.size() << " is not a multiple of 3";
    throw SceneError(msg.str());
  }
  if (mesh.triangle_count() >= (size_t{1} << 32) - 1) {
    throw SceneError(source + ": more than 2^32-2 triangles are not supported");
  }
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.positions.size()) {
      std::ostringstream msg;
      msg << source << ": triangle " << i / 3 << " refers to vertex " << mesh.indices[i] << " but there are only "
          << mesh.positions.size() << " vertices";
      throw SceneError(msg.str());
    }
  }
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!is_finite(mesh.positions[i])) {
      std::ostringstream msg;
      msg << source << ": vertex " << i << " has a non-finite coordinate (" << mesh.positions[i].x << ", "
          << mesh.positions[i].y << ", " << mesh.positions[i].z << ")";
      throw SceneError(msg.str());
    }
  }
}

}  // namespace dacrt
