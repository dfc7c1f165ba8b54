#include "dacrt/triangle_soup.h"

namespace dacrt {

bool is_degenerate_triangle(const Vec3f& a, const Vec3f& b, const Vec3f& c) {
  const double ux = double(b.x) - a.x, uy = double(b.y) - a.y, uz = double(b.z) - a.z;
  const double vx = double(c.x) - a.x, vy = double(c.y) - a.y, vz = double(c.z) - a.z;
  return uy * vz - uz * vy == 0.0 && uz * vx - ux * vz == 0.0 && ux * vy - uy * vx == 0.0;
}

TriangleSoup TriangleSoup::from_mesh(const TriangleMesh& mesh, const std::atomic<bool>* cancel) {
  TriangleSoup soup;
  const size_t n = mesh.triangle_count();
  soup.vertices.resize(9 * n);
  for (size_t i = 0; i < n; ++i) {
    if (i % 65536 == 0 && cancel != nullptr && cancel->load(std::memory_order_relaxed)) break;
    BBox3f box;
    for (int c = 0; c < 3; ++c) {
      const Vec3f p = mesh.vertex(i, c);
      soup.vertices[9 * i + 3 * c + 0] = p.x;
      soup.vertices[9 * i + 3 * c + 1] = p.y;
      soup.vertices[9 * i + 3 * c + 2] = p.z;
      box.extend(p);
    }
    if (is_degenerate_triangle(mesh.vertex(i, 0), mesh.vertex(i, 1), mesh.vertex(i, 2))) continue;
    TriangleRecord record;
    record.bounds = box;
    record.id = static_cast<uint32_t>(i);
    soup.hittable.push_back(record);
    soup.scene_bounds.extend(box);
    soup.centroid_bounds.extend(record.centroid());
  }
  return soup;
}

}  // namespace dacrt
