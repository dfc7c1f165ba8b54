#include "dacrt/ray_partition.h"

#include <algorithm>

namespace dacrt {
namespace {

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

size_t partition_rays(const RayArrays& rays, size_t begin, size_t n, const uint64_t* inside, uint64_t* swaps) {
  size_t i = 0, j = n;
  uint64_t made = 0;
  for (;;) {
    i = next_outside(inside, i, j);
    j = previous_inside_end(inside, j, i);
    if (i >= j) {
      if (swaps) *swaps += made;
      return i;
    }
    ++made;
    swap_records(rays, begin + i, begin + j - 1);  // i is outside, j - 1 inside: exchange them
    ++i;
    --j;
  }
}

}  // namespace dacrt
