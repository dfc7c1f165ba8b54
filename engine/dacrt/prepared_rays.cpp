#include "dacrt/prepared_rays.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

namespace dacrt {
namespace {
// Records are padded so that the kernels may load a whole vector at the last partial group.
constexpr size_t kPadding = 16;
}  // namespace

float safe_reciprocal(float d) { return 1.f / d; }

void PreparedRays::prepare(const RayStream& rays, int threads) {
  const size_t n = rays.size();
  for (const auto* v : {&rays.oy, &rays.oz, &rays.dx, &rays.dy, &rays.dz, &rays.tmin, &rays.tmax}) {
    if (v->size() != n) throw RayError("ray stream components have different lengths");
  }
  if (n >= size_t(std::numeric_limits<uint32_t>::max())) {
    throw RayError("a ray stream holds at most 2^32 - 2 rays, this one " + std::to_string(n));
  }
  size_ = n;
  for (auto* v : {&ox_, &oy_, &oz_, &ix_, &iy_, &iz_, &tmin_, &thit_}) v->resize(n + kPadding, 0.f);
  prim_.resize(n + kPadding, HitStream::kNoHit);
  ray_.resize(n + kPadding, 0);
  std::mutex mutex;
  max_abs_origin_ = 0.f;
  bool any_bad = false;
  // Validation rides along with the copy (one pass, on every thread); a bad ray sends us to validate_rays,
  // which finds the first one and throws with its index.
  for_blocks(n, threads, [&](size_t begin, size_t end) {
    float local_max = 0.f;
    bool bad = false;
    for (size_t i = begin; i < end; ++i) {
      const float dx = rays.dx[i], dy = rays.dy[i], dz = rays.dz[i];
      ox_[i] = rays.ox[i]; oy_[i] = rays.oy[i]; oz_[i] = rays.oz[i];
      ix_[i] = safe_reciprocal(dx);
      iy_[i] = safe_reciprocal(dy);
      iz_[i] = safe_reciprocal(dz);
      tmin_[i] = rays.tmin[i];
      thit_[i] = rays.tmax[i];
      prim_[i] = HitStream::kNoHit;
      ray_[i] = static_cast<uint32_t>(i);
      const float origin_max = max_abs_component(rays.origin(i));
      local_max = std::max(local_max, origin_max);
      // x - x is 0 for a finite x and NaN for inf or NaN (fmax-based maxima would skip a NaN).
      const float finite = (rays.ox[i] - rays.ox[i]) + (rays.oy[i] - rays.oy[i]) + (rays.oz[i] - rays.oz[i]) +
                           (dx - dx) + (dy - dy) + (dz - dz) + (rays.tmin[i] - rays.tmin[i]);
      bad |= finite != 0.f || (dx == 0.f && dy == 0.f && dz == 0.f) || !(rays.tmin[i] >= 0.f) ||
             !(rays.tmax[i] >= rays.tmin[i]);
    }
    std::lock_guard lock(mutex);
    max_abs_origin_ = std::max(max_abs_origin_, local_max);
    any_bad |= bad;
  });
  if (any_bad) validate_rays(rays);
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


}  // namespace dacrt
