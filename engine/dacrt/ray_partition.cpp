#include "dacrt/ray_partition.h"

#include <utility>

namespace dacrt {
namespace {

// One swap moves a whole 40-byte record. (Batching the pairs and swapping one array at a time measured 25%
// slower on hall 1024^2 primary rays.)
void swap_records(const RayArrays& r, size_t a, size_t b) {
  std::swap(r.ox[a], r.ox[b]); std::swap(r.oy[a], r.oy[b]); std::swap(r.oz[a], r.oz[b]);
  std::swap(r.ix[a], r.ix[b]); std::swap(r.iy[a], r.iy[b]); std::swap(r.iz[a], r.iz[b]);
  std::swap(r.tmin[a], r.tmin[b]); std::swap(r.thit[a], r.thit[b]);
  std::swap(r.prim[a], r.prim[b]); std::swap(r.ray[a], r.ray[b]);
}

/// The first index >= i and < end whose bit is clear, or end.
size_t next_outside(const uint64_t* bits, size_t i, size_t end) {
  while (i < end) {
    const uint64_t clear = ~bits[i / 64] >> (i % 64);
    if (clear) return std::min(end, i + size_t(__builtin_ctzll(clear)));
    i = (i / 64 + 1) * 64;
  }
  return end;
}

/// One past the last index < j and >= begin whose bit is set, or begin.
size_t previous_inside_end(const uint64_t* bits, size_t j, size_t begin) {
  while (j > begin) {
    const size_t last = j - 1;
    const unsigned shift = 63 - unsigned(last % 64);
    const uint64_t set = bits[last / 64] << shift;  // bit `last` now at 63, lower indices below it
    if (set) {
      const size_t found = last - size_t(__builtin_clzll(set));
      return found < begin ? begin : found + 1;
    }
    j = (last / 64) * 64;
  }
  return begin;
}

}  // namespace

size_t partition_rays(const RayArrays& rays, size_t begin, size_t n, const uint64_t* inside) {
  size_t i = 0, j = n;
  for (;;) {
    i = next_outside(inside, i, j);
    j = previous_inside_end(inside, j, i);
    if (i >= j) return i;
    swap_records(rays, begin + i, begin + j - 1);  // i is outside, j - 1 inside: exchange them
    ++i;
    --j;
  }
}

}  // namespace dacrt
