#include "dacrt/ray_partition.h"

#include <algorithm>
#include <utility>

namespace dacrt {
namespace {

// Misplaced pairs are collected in batches and then swapped one array at a time: ten tight loops over two
// streams each keep the hardware prefetchers on track, where swapping whole records touched twenty streams.
constexpr int kSwapBatch = 2048;

template <class T>
void swap_pairs(T* values, const uint32_t* left, const uint32_t* right, int count) {
  for (int k = 0; k < count; ++k) std::swap(values[left[k]], values[right[k]]);
}

void swap_records(const RayArrays& r, size_t begin, const uint32_t* left, const uint32_t* right, int count) {
  for (float* a : {r.ox, r.oy, r.oz, r.ix, r.iy, r.iz, r.tmin, r.thit}) swap_pairs(a + begin, left, right, count);
  swap_pairs(r.prim + begin, left, right, count);
  swap_pairs(r.ray + begin, left, right, count);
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
  uint32_t left[kSwapBatch], right[kSwapBatch];
  size_t i = 0, j = n;
  for (;;) {
    int count = 0;
    bool done = false;
    while (count < kSwapBatch) {
      i = next_outside(inside, i, j);
      j = previous_inside_end(inside, j, i);
      if (i >= j) { done = true; break; }
      left[count] = uint32_t(i++);   // outside, belongs after the split
      right[count] = uint32_t(--j);  // inside, belongs before it
      ++count;
    }
    swap_records(rays, begin, left, right, count);
    if (done) return i;
  }
}

}  // namespace dacrt
