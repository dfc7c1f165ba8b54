#include "embree_ref/embree_refit.h"

#include <cstring>

namespace dacrt::embree_detail {

RefitTarget::RefitTarget(RTCGeometry geometry, Vec3f* vertices, const TriangleMesh& mesh)
    : geometry_(geometry), vertices_(vertices), vertex_count_(mesh.positions.size()), indices_(mesh.indices) {}

bool RefitTarget::fits(const TriangleMesh& mesh) const {
  return mesh.positions.size() == vertex_count_ && mesh.indices == indices_;
}

void RefitTarget::move_vertices(const TriangleMesh& mesh) const {
  std::memcpy(vertices_, mesh.positions.data(), vertex_count_ * sizeof(Vec3f));
  rtcUpdateGeometryBuffer(geometry_, RTC_BUFFER_TYPE_VERTEX, 0);
  rtcCommitGeometry(geometry_);
}

}  // namespace dacrt::embree_detail
