#pragma once
// Moving a node's rays that meet a child box to the front of the node's range: the in-place swap partition of
// Áfra 2012 (rays are "compacted to the front in place, by swapping"), driven by the bit mask that
// KernelTable::classify_rays computed. In place, so the recursion needs no memory beyond one bit per ray.

#include <cstddef>
#include <cstdint>
#include <utility>

#include "dacrt/kernels/kernel_table.h"

namespace dacrt {

/// Exchanges two whole 40-byte records. (Batching the pairs and swapping one array at a time measured 25%
/// slower on hall 1024^2 primary rays.)
inline void swap_records(const RayArrays& r, size_t a, size_t b) {
  std::swap(r.ox[a], r.ox[b]); std::swap(r.oy[a], r.oy[b]); std::swap(r.oz[a], r.oz[b]);
  std::swap(r.ix[a], r.ix[b]); std::swap(r.iy[a], r.iy[b]); std::swap(r.iz[a], r.iz[b]);
  std::swap(r.tmin[a], r.tmin[b]); std::swap(r.thit[a], r.thit[b]);
  std::swap(r.prim[a], r.prim[b]); std::swap(r.ray[a], r.ray[b]);
}

/// Reorders records [begin, begin + n) so that those whose bit is set in `inside` come first (Hoare: from both
/// ends, one swap per misplaced pair). Returns their count and adds the swaps it made to `*swaps` when given.
/// The order within each side is not kept.
size_t partition_rays(const RayArrays& rays, size_t begin, size_t n, const uint64_t* inside,
                      uint64_t* swaps = nullptr);

}  // namespace dacrt
