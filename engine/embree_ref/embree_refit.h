#pragma once
// EmbreeOptions::refit: what the tracer keeps of the dynamic scene it built, so that a later mesh with the same
// triangles in new places moves Embree's vertices and refits the BVH instead of building a new one. Private to
// engine/embree_ref (it sees embree3/rtcore.h).
//
// Embree 3 API docs: rtcSetGeometryBuildQuality "Embree currently uses the per-geometry build quality when the
// scene build quality is set to RTC_BUILD_QUALITY_LOW", and RTC_BUILD_QUALITY_REFIT "enables refitting of the
// geometry's BVH" (same topology, vertices moved); rtcUpdateGeometryBuffer marks a buffer modified so that the
// next rtcCommitGeometry and rtcCommitScene take it. RTC_SCENE_FLAG_DYNAMIC tells the scene it will be
// committed again. Together: Embree's best case for a deforming mesh.

#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

#include "scene/triangle_mesh.h"

namespace dacrt::embree_detail {

/// The scene and geometry settings of a scene meant to be refitted (see above).
inline constexpr RTCSceneFlags kRefitSceneFlags = RTC_SCENE_FLAG_DYNAMIC;
inline constexpr RTCBuildQuality kRefitSceneQuality = RTC_BUILD_QUALITY_LOW;
inline constexpr RTCBuildQuality kRefitGeometryQuality = RTC_BUILD_QUALITY_REFIT;

class RefitTarget {
 public:
  /// `geometry` is the committed triangle geometry of a scene built from `mesh` (the scene owns it);
  /// `vertices` its vertex buffer as rtcSetNewGeometryBuffer returned it (valid while the geometry lives).
  RefitTarget(RTCGeometry geometry, Vec3f* vertices, const TriangleMesh& mesh);

  /// Whether `mesh` has the vertex count and the index buffer the geometry was built with: then only its
  /// positions differ, and a refit gives the same hits a rebuild would.
  bool fits(const TriangleMesh& mesh) const;

  /// Copies mesh's positions into Embree's vertex buffer, marks it updated and commits the geometry; the
  /// caller commits the scene, which refits. `mesh` must fit().
  void move_vertices(const TriangleMesh& mesh) const;

 private:
  RTCGeometry geometry_;
  Vec3f* vertices_;
  size_t vertex_count_;
  std::vector<uint32_t> indices_;  // a copy: the check must not depend on the caller keeping its mesh
};

}  // namespace dacrt::embree_detail
