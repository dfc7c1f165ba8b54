#pragma once
// An independent judge for rays on which two tracers disagree: the ray against one triangle, or against every
// triangle, in double precision. Float inputs are exact in double and the plane and edge arithmetic below carries
// about 1e-16 relative error, 10^8 times less than the float tests it judges, so where it says a triangle is hit
// or missed by more than a float's rounding, that is the truth. It is deliberately unlike both tracers (plane
// crossing plus barycentric areas, no shear, no acceleration structure) and slow: it is asked about samples only.

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "rays/ray_stream.h"
#include "scene/triangle_mesh.h"

namespace dacrt::bench {

struct OracleRay {
  double o[3], d[3];
  double tmin = 0, tmax = std::numeric_limits<double>::infinity();
};

OracleRay oracle_ray(const RayStream& rays, size_t i);

/// The ray against one triangle's plane and edges.
struct OracleTriangleHit {
  bool degenerate = false;  ///< zero area: never hit
  bool parallel = false;    ///< the ray is parallel to the plane (no single crossing point)
  double t = std::numeric_limits<double>::quiet_NaN();  ///< where the ray crosses the plane (may be < tmin)
  /// World distance from the crossing point to the triangle (0 inside or on an edge): how far a float test would
  /// have to misplace an edge to call it a hit.
  double outside = std::numeric_limits<double>::infinity();
  /// World distance from the crossing point to the nearest edge line when inside (0 when outside): how far a
  /// float test would have to misplace an edge to call it a miss.
  double margin = 0;
  /// Which edge `margin` or `outside` measures to: the one opposite vertex nearest_edge (0, 1, 2).
  int nearest_edge = 0;
  /// Signed distance of the ray's origin from the plane, positive on the side cross(b - a, c - a) faces.
  double origin_plane_distance = std::numeric_limits<double>::quiet_NaN();
  /// |cos| of the angle between the ray and the normal; t is ill-conditioned (grazing) when it is small.
  double cos_angle = 0;
  bool inside() const { return !degenerate && !parallel && outside == 0.0; }
};

/// The closest triangle the ray meets strictly inside within [tmin, tmax]; ties at equal t go to the lower index,
/// as DACRT's. prim = HitStream::kNoHit when nothing is met.
struct OracleClosest {
  uint32_t prim = HitStream::kNoHit;
  double t = std::numeric_limits<double>::infinity();
};

class DoubleOracle {
 public:
  /// Copies the mesh's triangles into double (vertices, edges and normals), 120 bytes per triangle.
  explicit DoubleOracle(const TriangleMesh& mesh);

  size_t triangle_count() const { return a_.size() / 3; }
  OracleTriangleHit intersect(const OracleRay& ray, uint32_t triangle) const;
  /// sin of the angle between two triangles' planes (0: parallel or coplanar; 1 for a degenerate one).
  double plane_sine(uint32_t a, uint32_t b) const;
  /// Distance along the ray to triangle i's plane; NaN when the ray is parallel to it.
  double plane_distance(const OracleRay& ray, size_t i) const;
  /// Brute force over every triangle.
  OracleClosest closest(const OracleRay& ray) const;
  /// As closest, but only triangles the ray meets at least min_margin(t) inside their edges count: the closest
  /// hit no float test may miss. An empty min_margin counts every triangle the ray crosses (closest itself).
  OracleClosest closest_clear(const OracleRay& ray, const std::function<double(double t)>& min_margin) const;
  /// Whether another triangle of `others` covers the far side of triangle's edge opposite vertex `edge`, as
  /// the ray sees it: it has the same two edge vertices and its third vertex projects (along the ray) to the
  /// other side of the edge. Then a watertight test cannot miss both near that edge. At a fold (a silhouette
  /// crease: both third vertices on one side) or an open edge it can, by a float rounding of the ray.
  bool edge_covered(const OracleRay& ray, uint32_t triangle, int edge, const std::vector<uint32_t>& others) const;
  /// Triangles whose plane crossing lies in [t_lo, t_hi] and within `max_outside` world units of the triangle:
  /// every triangle a float test could fairly call the hit there. Brute force; ascending indices.
  std::vector<uint32_t> candidates(const OracleRay& ray, double t_lo, double t_hi, double max_outside) const;

 private:
  std::vector<double> a_, e1_, e2_, n_;  // per triangle: vertex a, b - a, c - a, cross(e1, e2); xyz interleaved
};

}  // namespace dacrt::bench
