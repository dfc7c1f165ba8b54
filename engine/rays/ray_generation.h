#pragma once
// The ray workloads of the benchmark and the renderer: camera rays, and secondary rays (mirror and diffuse)
// derived from a traced primary stream. Every random number comes from a counter-based hash keyed by
// (seed, ray, dimension), so a stream is the same for any thread count or generation order.

#include <cstdint>
#include <vector>

#include "math/vec3.h"
#include "rays/ray_stream.h"
#include "scene/camera_pose.h"
#include "scene/triangle_mesh.h"

namespace dacrt {

/// width*height*spp pinhole rays from camera.eye: pixels in scanline order from the top-left, the spp samples
/// of a pixel adjacent (ray index = (y*width + x)*spp + s), each jittered uniformly inside its pixel.
/// The vertical field of view is camera.vertical_fov_degrees, aspect = width/height. Directions are unit
/// length, tmin = 0, tmax = inf. Throws std::invalid_argument for non-positive sizes, a degenerate camera
/// (eye == target, up parallel to the view direction, fov outside (0, 180)) or more than 2^32 - 1 rays.
RayStream make_primary_rays(const CameraPose& camera, int width, int height, int spp, uint64_t seed);

/// One perfect-mirror ray per primary ray that hit (rays that missed produce none, order kept): the
/// direction reflected about the hit triangle's geometric normal, from the hit point moved off the surface by
/// offset_ray_origin; tmin = 0, tmax = inf. When `parent` is not null it receives, for each new ray, the index
/// of the primary ray it continues. Throws std::invalid_argument when hits and rays differ in length or a hit
/// names a triangle the mesh does not have.
RayStream make_mirror_rays(const RayStream& primary, const HitStream& hits, const TriangleMesh& mesh,
                           std::vector<uint32_t>* parent = nullptr);

/// As make_mirror_rays, but each direction is drawn from the cosine-weighted hemisphere around the geometric
/// normal turned towards the incoming ray (a Lambertian bounce); keyed by (seed, primary ray index).
RayStream make_diffuse_rays(const RayStream& primary, const HitStream& hits, const TriangleMesh& mesh,
                            uint64_t seed, std::vector<uint32_t>* parent = nullptr);

/// Moves a surface point p off its surface along the unit normal n, to the side n points to, far enough that a
/// ray starting there cannot hit the same plane again through rounding (Wächter & Binder, Ray Tracing Gems
/// ch. 6, 2019). Secondary rays then start at tmin = 0 without excluding the triangle they leave.
Vec3f offset_ray_origin(const Vec3f& p, const Vec3f& n);

/// As above, then a further kTriangleScaleUlps ulps of `triangle_scale` (the largest |coordinate| of the
/// triangle's vertices) along n. Wächter & Binder's step is relative to p's own coordinates, but the watertight
/// test's t is rounded relative to the vertices (their differences from the origin): on conference.glb's floor
/// (y = -1.57, x and z up to 1653) the 256-ulp step in y (3e-5) is below that error (~1e-4), and DACRT hit the
/// floor it left on 74,280 of 1M mirror rays (dacrt-bench --explain-mismatches); 4 ulps of the triangle's scale
/// removed every such hit, 32 leave 8x margin and keep the whole step within 288 ulps of the largest coordinate.
Vec3f offset_ray_origin(const Vec3f& p, const Vec3f& n, float triangle_scale);
inline constexpr float kTriangleScaleUlps = 32.f;

/// max |component| over the triangle's three vertices: the scale its ray/triangle tests round at.
float triangle_scale(const TriangleMesh& mesh, size_t triangle);

/// The unit geometric normal of a triangle, cross(b - a, c - a) normalised in double so tiny triangles do not
/// underflow; (0, 0, 0) for a degenerate triangle.
Vec3f geometric_normal(const TriangleMesh& mesh, size_t triangle);

}  // namespace dacrt
