#pragma once
// Tessellated primitives for the procedural scenes and for tests. Every builder shares vertices (an indexed mesh,
// no duplicate positions), and the ones marked *closed* are watertight 2-manifolds: every edge is used by exactly
// two triangles, once in each direction, and triangles wind counter-clockwise seen from outside (positive
// signed volume). Bad arguments (counts below the minimum, non-finite or non-positive sizes, meshes too large
// for 32-bit indices) throw std::invalid_argument.

#include <functional>

#include "math/affine3.h"
#include "math/bbox.h"
#include "math/vec3.h"
#include "scene/triangle_mesh.h"

namespace dacrt {

/// Closed. The box's six faces, each a subdivisions x subdivisions grid: 12 subdivisions^2 triangles.
TriangleMesh make_box(const BBox3f& box, int subdivisions = 1);

/// Closed. Latitude/longitude sphere with `rings` bands (>= 2) and `segments` meridians (>= 3), the poles on
/// +y and -y: 2 segments (rings - 1) triangles.
TriangleMesh make_uv_sphere(const Vec3f& center, float radius, int rings, int segments);

/// Closed. Icosahedron whose faces are split in four `subdivisions` times (0..8), vertices pushed onto the
/// sphere: 20 * 4^subdivisions triangles of nearly equal size.
TriangleMesh make_icosphere(const Vec3f& center, float radius, int subdivisions);

/// Closed. Capped cylinder from `base` to `top` (distinct points) with `segments` (>= 3) around and
/// `height_segments` (>= 1) along: 2 segments (height_segments + 1) triangles.
TriangleMesh make_cylinder(const Vec3f& base, const Vec3f& top, float radius, int segments, int height_segments = 1);

/// Closed. Cone with its base disc at `base` and its tip at `apex`: 2 segments triangles.
TriangleMesh make_cone(const Vec3f& base, const Vec3f& apex, float radius, int segments);

/// Closed. Torus around the y axis through `center`: 2 major_segments minor_segments triangles.
TriangleMesh make_torus(const Vec3f& center, float major_radius, float minor_radius, int major_segments,
                        int minor_segments);

/// Closed. A semicircular arch band in the xy plane centred on the origin (springing at y = 0, crown at
/// y = outer_radius), with a rectangular section between the two radii, `depth` thick along z (centred on
/// z = 0) and capped at both feet: 8 segments + 4 triangles.
TriangleMesh make_arch(float inner_radius, float outer_radius, float depth, int segments);

/// Closed. The prism that sweeps a convex polygon of the xy plane (>= 3 points in order, either direction)
/// from z = z_min to z = z_max in `z_segments` slices, each end capped by a fan from the polygon's centroid:
/// 2 n z_segments + 2 n triangles for n points.
TriangleMesh make_extruded_profile(const std::vector<float>& profile_xy, float z_min, float z_max, int z_segments);

/// Open. A cells_u x cells_v grid of quads over the parametric surface point(u, v), u and v in [0, 1]: the
/// triangles wind counter-clockwise seen from the side that d point/du x d point/dv points to.
TriangleMesh make_parametric_grid(int cells_u, int cells_v, const std::function<Vec3f(float u, float v)>& point);

/// Open. A heightfield over [x_min, x_max] x [z_min, z_max] with y = height(x, z), facing +y:
/// 2 cells_x cells_z triangles.
TriangleMesh make_heightfield(float x_min, float z_min, float x_max, float z_max, int cells_x, int cells_z,
                              const std::function<float(float x, float z)>& height);

/// The mesh with every position mapped through `transform`; a mirroring transform (negative determinant) also
/// reverses each triangle so that closed meshes keep facing outward.
TriangleMesh transformed(const TriangleMesh& mesh, const Affine3f& transform);

/// Six times the signed volume enclosed by a mesh (sum of det(a, b, c) over its triangles): positive for a
/// closed mesh that winds counter-clockwise seen from outside. Accumulated in double.
double signed_volume_times_six(const TriangleMesh& mesh);

}  // namespace dacrt
