#include "dacrt/triangle_soup.h"

namespace dacrt {

TriangleSoup TriangleSoup::from_mesh(const TriangleMesh& mesh) {
  TriangleSoup soup;
  const size_t n = mesh.triangle_count();
  soup.vertices.resize(9 * n);
  soup.bounds.resize(n);
  soup.centroids.resize(n);
  for (size_t i = 0; i < n; ++i) {
    BBox3f box;
    for (int c = 0; c < 3; ++c) {
      const Vec3f p = mesh.vertex(i, c);
      soup.vertices[9 * i + 3 * c + 0] = p.x;
      soup.vertices[9 * i + 3 * c + 1] = p.y;
      soup.vertices[9 * i + 3 * c + 2] = p.z;
      box.extend(p);
    }
    soup.bounds[i] = box;
    soup.centroids[i] = box.center();
    soup.scene_bounds.extend(box);
    soup.centroid_bounds.extend(soup.centroids[i]);
  }
  return soup;
}

}  // namespace dacrt
