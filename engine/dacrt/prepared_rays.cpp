#include "dacrt/prepared_rays.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <string>

namespace dacrt {
namespace {
// Records are padded so that the kernels may load a whole vector at the last partial group.
constexpr size_t kPadding = 16;

/// Runs body(begin, end) over [0, n) in blocks of at most kBlock, on `threads` threads (inline when 1 or n is
/// small), skipping the blocks not yet started once `cancel` (may be null) reads true.
template <class Body>
void for_blocks(size_t n, int threads, const std::atomic<bool>* cancel, const Body& body) {
  constexpr size_t kBlock = 65536;
  auto run = [&](size_t begin, size_t end) {
    for (size_t b = begin; b < end; b += kBlock) {
      if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) return;
      body(b, std::min(end, b + kBlock));
    }
  };
  if (threads <= 1 || n <= kBlock) {
    run(0, n);
    return;
  }
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, kBlock),
                      [&](const tbb::blocked_range<size_t>& r) { run(r.begin(), r.end()); });
  });
}
void reciprocals(const float* d, float* out, size_t n) {
  for (size_t i = 0; i < n; ++i) out[i] = 1.f / d[i];
}

/// Whether rays [begin, end) are all valid: finite origins, directions and tmin, a non-zero direction,
/// 0 <= tmin <= tmax. Branch-free over the block; the caller finds the first bad ray when it is not.
bool block_is_valid(const RayStream& rays, size_t begin, size_t end) {
  int bad = 0;
  for (size_t i = begin; i < end; ++i) {
    const float ox = rays.ox[i], oy = rays.oy[i], oz = rays.oz[i];
    const float dx = rays.dx[i], dy = rays.dy[i], dz = rays.dz[i], tmin = rays.tmin[i], tmax = rays.tmax[i];
    // x - x is 0 for a finite x and NaN for inf or NaN (fmax-based maxima would skip a NaN).
    const float finite = (ox - ox) + (oy - oy) + (oz - oz) + (dx - dx) + (dy - dy) + (dz - dz) + (tmin - tmin);
    bad |= int(finite != 0.f) | int(dx == 0.f && dy == 0.f && dz == 0.f) | int(!(tmin >= 0.f)) |
           int(!(tmax >= tmin));
  }
  return bad == 0;
}

}  // namespace

void PreparedRays::prepare(const RayStream& rays, int threads, const std::atomic<bool>* cancel) {
  const size_t n = rays.size();
  for (const auto* v : {&rays.oy, &rays.oz, &rays.dx, &rays.dy, &rays.dz, &rays.tmin, &rays.tmax}) {
    if (v->size() != n) throw RayError("ray stream components have different lengths");
  }
  if (n >= size_t(std::numeric_limits<uint32_t>::max())) {
    throw RayError("a ray stream holds at most 2^32 - 2 rays, this one " + std::to_string(n));
  }
  size_ = n;
  // Ten arrays of n + kPadding 4-byte values, each starting on a cache line and each one cache line further
  // into its 4 KiB page than the one before. A swap touches all ten at the same index: were the arrays a multiple
  // of 4 KiB apart (n = 4,194,284 made them exactly 16 MiB apart), those ten lines would fall into one cache set
  // and evict each other, and a swap cost 89-105 ns instead of 21-24 ns (issue 9's profile of Sibenik diffuse).
  constexpr size_t kFloatsPerPage = 4096 / sizeof(float), kFloatsPerLine = 64 / sizeof(float);
  const size_t stride = (n + kPadding + kFloatsPerPage - 1) / kFloatsPerPage * kFloatsPerPage + kFloatsPerLine;
  records_.reserve(10 * stride * sizeof(float));
  float* base = static_cast<float*>(records_.data());
  uint32_t* base_u = static_cast<uint32_t*>(records_.data());
  arrays_ = RayArrays{base,              base + stride,     base + 2 * stride, base + 3 * stride,
                      base + 4 * stride, base + 5 * stride, base + 6 * stride, base + 7 * stride,
                      base_u + 8 * stride, base_u + 9 * stride};
  const RayArrays& r = arrays_;
  for (size_t i = n; i < n + kPadding; ++i) {  // the padding the kernels may load: harmless values
    r.ox[i] = r.oy[i] = r.oz[i] = r.ix[i] = r.iy[i] = r.iz[i] = r.tmin[i] = r.thit[i] = 0.f;
    r.prim[i] = HitStream::kNoHit;
    r.ray[i] = 0;
  }
  std::mutex mutex;
  max_abs_origin_ = 0.f;
  bool any_bad = false;
  // Validation rides along with the copy (one pass over each block, on every thread); a bad ray sends us to
  // validate_rays, which finds the first one and throws with its index. Each loop below does one thing over one
  // block, so that the compiler vectorises it (a single loop doing all of it did not: setup was 15 ns a ray).
  for_blocks(n, threads, cancel, [&](size_t begin, size_t end) {
    const size_t count = end - begin;
    std::memcpy(r.ox + begin, rays.ox.data() + begin, count * sizeof(float));
    std::memcpy(r.oy + begin, rays.oy.data() + begin, count * sizeof(float));
    std::memcpy(r.oz + begin, rays.oz.data() + begin, count * sizeof(float));
    std::memcpy(r.tmin + begin, rays.tmin.data() + begin, count * sizeof(float));
    std::memcpy(r.thit + begin, rays.tmax.data() + begin, count * sizeof(float));
    // Plain IEEE reciprocals: +-0 (and denormals) give +-inf, which the slab test (kernels_impl.h) multiplies
    // only by offsets it has made non-zero, and which the watertight shear turns into an exact 0.
    reciprocals(rays.dx.data() + begin, r.ix + begin, count);
    reciprocals(rays.dy.data() + begin, r.iy + begin, count);
    reciprocals(rays.dz.data() + begin, r.iz + begin, count);
    for (size_t i = begin; i < end; ++i) r.prim[i] = HitStream::kNoHit;
    for (size_t i = begin; i < end; ++i) r.ray[i] = static_cast<uint32_t>(i);
    float local_max = 0.f;
    for (const std::vector<float>* origin : {&rays.ox, &rays.oy, &rays.oz}) {
      const float* o = origin->data();
      for (size_t i = begin; i < end; ++i) {
        const float a = std::fabs(o[i]);
        local_max = a > local_max ? a : local_max;
      }
    }
    const bool bad = !block_is_valid(rays, begin, end);
    std::lock_guard lock(mutex);
    max_abs_origin_ = std::max(max_abs_origin_, local_max);
    any_bad |= bad;
  });
  if (any_bad) validate_rays(rays);
}

void PreparedRays::write_hits(HitStream& hits, int threads, const std::atomic<bool>* cancel) const {
  hits.resize(size_);
  for_blocks(size_, threads, cancel, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      hits.t[arrays_.ray[i]] = arrays_.thit[i];
      hits.prim[arrays_.ray[i]] = arrays_.prim[i];
    }
  });
}

void PreparedRays::write_occlusion(OcclusionStream& occluded, int threads, const std::atomic<bool>* cancel) const {
  occluded.resize(size_);
  for_blocks(size_, threads, cancel, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) occluded[arrays_.ray[i]] = arrays_.prim[i] != HitStream::kNoHit;
  });
}


}  // namespace dacrt
