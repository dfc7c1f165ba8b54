#include "dacrt/prepared_rays.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <mutex>

namespace dacrt {
namespace {
// Records are padded so that the kernels may load a whole vector at the last partial group.
constexpr size_t kPadding = 16;
}  // namespace

float safe_reciprocal(float d) { return 1.f / d; }

void PreparedRays::prepare(const RayStream& rays, int threads) {
  validate_rays(rays);
  const size_t n = rays.size();
  size_ = n;
  for (auto* v : {&ox_, &oy_, &oz_, &ix_, &iy_, &iz_, &tmin_, &thit_}) v->resize(n + kPadding, 0.f);
  prim_.resize(n + kPadding, HitStream::kNoHit);
  ray_.resize(n + kPadding, 0);
  std::mutex max_mutex;
  max_abs_origin_ = 0.f;
  for_blocks(n, threads, [&](size_t begin, size_t end) {
    float local_max = 0.f;
    for (size_t i = begin; i < end; ++i) {
      ox_[i] = rays.ox[i]; oy_[i] = rays.oy[i]; oz_[i] = rays.oz[i];
      ix_[i] = safe_reciprocal(rays.dx[i]);
      iy_[i] = safe_reciprocal(rays.dy[i]);
      iz_[i] = safe_reciprocal(rays.dz[i]);
      tmin_[i] = rays.tmin[i];
      thit_[i] = rays.tmax[i];
      prim_[i] = HitStream::kNoHit;
      ray_[i] = static_cast<uint32_t>(i);
      local_max = std::max(local_max, max_abs_component(rays.origin(i)));
    }
    std::lock_guard lock(max_mutex);
    max_abs_origin_ = std::max(max_abs_origin_, local_max);
  });
  arrays_ = RayArrays{ox_.data(), oy_.data(), oz_.data(), ix_.data(),   iy_.data(),
                      iz_.data(), tmin_.data(), thit_.data(), prim_.data(), ray_.data()};
}

void PreparedRays::write_hits(HitStream& hits, int threads) const {
  hits.resize(size_);
  for_blocks(size_, threads, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      hits.t[ray_[i]] = thit_[i];
      hits.prim[ray_[i]] = prim_[i];
    }
  });
}

void PreparedRays::write_occlusion(OcclusionStream& occluded, int threads) const {
  occluded.resize(size_);
  for_blocks(size_, threads, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) occluded[ray_[i]] = prim_[i] != HitStream::kNoHit;
  });
}

void PreparedRays::release() {
  for (auto* v : {&ox_, &oy_, &oz_, &ix_, &iy_, &iz_, &tmin_, &thit_}) std::vector<float>().swap(*v);
  std::vector<uint32_t>().swap(prim_);
  std::vector<uint32_t>().swap(ray_);
  arrays_ = {};
  size_ = 0;
}

}  // namespace dacrt
