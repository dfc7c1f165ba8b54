#include "scene/vertex_normals.h"

#include <cmath>

namespace dacrt {

void FaceNormalSums::add_triangles(const std::vector<Vec3f>& positions, const std::vector<uint32_t>& indices,
                                   size_t first_triangle, size_t end_triangle) {
  for (size_t t = first_triangle; t < end_triangle; ++t) {
    const uint32_t v[3] = {indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]};
    const Vec3f& a = positions[v[0]];
    const Vec3f& b = positions[v[1]];
    const Vec3f& c = positions[v[2]];
    const double e1[3] = {double(b.x) - a.x, double(b.y) - a.y, double(b.z) - a.z};
    const double e2[3] = {double(c.x) - a.x, double(c.y) - a.y, double(c.z) - a.z};
    // |cross| is twice the area: the weight comes for free with the direction.
    const double face[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                            e1[0] * e2[1] - e1[1] * e2[0]};
    for (uint32_t vertex : v)
      for (int k = 0; k < 3; ++k) sums_[vertex][k] += face[k];
  }
}

Vec3f FaceNormalSums::unit(size_t vertex, const Vec3f& fallback) const {
  const std::array<double, 3>& s = sums_[vertex];
  // Scaled by the largest component first, so that squaring neither overflows nor underflows.
  const double scale = std::fmax(std::fabs(s[0]), std::fmax(std::fabs(s[1]), std::fabs(s[2])));
  if (!(scale > 0.0) || !std::isfinite(scale)) return fallback;
  const double x = s[0] / scale, y = s[1] / scale, z = s[2] / scale;
  const double len = std::sqrt(x * x + y * y + z * z);
  return {float(x / len), float(y / len), float(z / len)};
}

std::vector<Vec3f> area_weighted_vertex_normals(const TriangleMesh& mesh) {
  FaceNormalSums sums(mesh.positions.size());
  sums.add_triangles(mesh.positions, mesh.indices, 0, mesh.triangle_count());
  std::vector<Vec3f> normals(mesh.positions.size());
  for (size_t v = 0; v < normals.size(); ++v) normals[v] = sums.unit(v, {0.f, 0.f, 1.f});
  return normals;
}

}  // namespace dacrt
