#include "dacrt/prepared_rays.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <mutex>

namespace dacrt {

float safe_reciprocal(float d) {
  const float r = 1.f / d;
  return std::isfinite(r) ? r : std::copysign(FLT_MAX, d);
}

void PreparedRays::prepare(const RayStream& rays, HitStream& hits, int threads) {
  validate_rays(rays);
  const size_t n = rays.size();
  hits.resize(n);
  ix_.resize(n);
  iy_.resize(n);
  iz_.resize(n);
  std::mutex max_mutex;
  max_abs_origin_ = 0.f;
  auto prepare_range = [&](size_t begin, size_t end) {
    float local_max = 0.f;
    for (size_t i = begin; i < end; ++i) {
      hits.t[i] = rays.tmax[i];
      hits.prim[i] = HitStream::kNoHit;
      ix_[i] = safe_reciprocal(rays.dx[i]);
      iy_[i] = safe_reciprocal(rays.dy[i]);
      iz_[i] = safe_reciprocal(rays.dz[i]);
      local_max = std::max(local_max, max_abs_component(rays.origin(i)));
    }
    std::lock_guard lock(max_mutex);
    max_abs_origin_ = std::max(max_abs_origin_, local_max);
  };
  if (threads <= 1 || n < 65536) {
    prepare_range(0, n);
  } else {
    tbb::task_arena arena(threads);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 65536),
                        [&](const tbb::blocked_range<size_t>& r) { prepare_range(r.begin(), r.end()); });
    });
  }
  arrays_ = RayArrays{rays.ox.data(), rays.oy.data(), rays.oz.data(), rays.dx.data(), rays.dy.data(),
                      rays.dz.data(), ix_.data(),     iy_.data(),     iz_.data(),     rays.tmin.data(),
                      hits.t.data(),  hits.prim.data()};
}

}  // namespace dacrt
