#pragma once
// Seeded scenes and ray sets shared by the tests, plus the per-ray comparison against an oracle.

#include <cstdint>
#include <string>
#include <vector>

#include "rays/ray_stream.h"
#include "scene/triangle_mesh.h"
#include "trace/tracer.h"

namespace dacrt::testing {

/// `count` random triangles of size about `size` inside [-1, 1]^3 (a soup: no shared vertices).
TriangleMesh random_triangle_soup(uint64_t seed, size_t count, float size = 0.1f);
/// Closed boxes and spheres with shared vertices, some nested, some overlapping: a scene with closed spaces.
TriangleMesh closed_shapes_scene(uint64_t seed, int shape_count);
/// A room: floor, walls and ceiling of axis-aligned quads (zero-thickness boxes) with boxes inside, one wall
/// missing so that some rays escape.
TriangleMesh open_room_scene(uint64_t seed);

/// Coherent pinhole rays: `width` x `height` from `eye` towards `target`.
RayStream camera_rays(const Vec3f& eye, const Vec3f& target, int width, int height, float fov_degrees = 60.f);
/// Incoherent rays: origins uniform in `region`, directions uniform on the sphere.
RayStream random_rays(uint64_t seed, size_t count, const BBox3f& region);
/// Rays leaving surfaces: from the hits of `primary` on `mesh`, origins offset off the surface, random
/// directions in the hemisphere of the side the primary ray came from.
RayStream rays_leaving_surfaces(uint64_t seed, const RayStream& primary, const HitStream& hits,
                                const TriangleMesh& mesh);

/// Traces `rays` against `mesh` with `method` (closest hit).
HitStream trace_with(const std::string& method, const TriangleMesh& mesh, const RayStream& rays,
                     const TracerOptions& options = {}, bool keep_mechanisms = false, TraceStats* stats = nullptr);

struct HitComparison {
  size_t rays = 0;
  size_t mismatches = 0;  ///< different hit/miss, different t, or a different triangle at a different t
  size_t ties = 0;        ///< different triangle at exactly the same t (allowed)
  std::string first_mismatch;
};
/// Exact per-ray comparison: hit/miss, triangle and t must be identical (a different triangle at bit-identical
/// t counts as a tie, not a mismatch).
HitComparison compare_hits(const HitStream& expected, const HitStream& actual);

/// The folder of ../shared/scenes, or "" when it is absent.
std::string shared_scenes_dir();

}  // namespace dacrt::testing
