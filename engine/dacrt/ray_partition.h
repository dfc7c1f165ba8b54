#pragma once
// Moving a node's rays that meet a child box to the front of the node's range: the in-place swap partition of
// Áfra 2012 (rays are "compacted to the front in place, by swapping"), driven by the bit mask that
// KernelTable::classify_rays computed. In place, so the recursion needs no memory beyond one bit per ray.

#include <cstddef>
#include <cstdint>

#include "dacrt/kernels/kernel_table.h"

namespace dacrt {

/// Reorders records [begin, begin + n) so that those whose bit is set in `inside` come first (Hoare: from both
/// ends, one swap per misplaced pair). Returns their count. The order within each side is not kept.
size_t partition_rays(const RayArrays& rays, size_t begin, size_t n, const uint64_t* inside);

}  // namespace dacrt
