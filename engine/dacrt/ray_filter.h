#pragma once
// Filtering a node's rays into a child box: classify each record against the box and gather those that meet
// it at one end of the node's range, so that the child's rays are contiguous (Áfra 2012 compacts them in place by
// swapping). Two ways, chosen by DacrtConfig::one_pass_filter, that give the same set of records on the same side
// (only their order within each side differs):
//  - two passes: classify the whole range into a bit mask, then swap-partition by the mask (ray_partition.h);
//  - one pass [D, issue 9]: a block partition (Edelkamp & Weiss 2016, "BlockQuicksort") over 64-record blocks
//    taken from both ends, each classified just before its misplaced records are swapped, so the records a swap
//    moves are still in L1 from their box test, and the node's records cross the memory bus once, not twice.

#include <cstddef>
#include <cstdint>

#include "dacrt/kernels/kernel_table.h"

namespace dacrt {

/// Where a filter gathers the records that meet the box; `fewer_swaps` lets a two-pass filter pick the end that
/// needs fewer exchanges (it counts them from the mask: the outside records among the first or last `inside`).
enum class FilterSide { front, back, fewer_swaps };

struct FilterResult {
  size_t inside = 0;  ///< records that meet the box: [begin, begin + inside) or [begin + n - inside, begin + n)
  uint64_t swaps = 0; ///< record exchanges the partition made
  FilterSide side = FilterSide::front;  ///< where they are: front or back
  size_t first(size_t begin, size_t n) const { return side == FilterSide::back ? begin + n - inside : begin; }
};

/// The second pass of the two-pass filter: swap-partitions [begin, begin + n) by `mask` (bit set: meets the box,
/// `inside` of them), the inside records to `side`. Inverts the mask's words when side is back.
FilterResult partition_by_mask(const RayArrays& rays, size_t begin, size_t n, FilterSide side, size_t inside,
                               uint64_t* mask);

/// `mask` holds at least (n + 63) / 64 + 1 words for the two-pass filter; the one-pass filter uses 3 of them.
/// `fewer_swaps` always takes two passes.
FilterResult filter_rays(const KernelTable& kernels, const RayArrays& rays, const FilterBox& box, size_t begin,
                         size_t n, FilterSide side, bool one_pass, uint64_t* mask);

}  // namespace dacrt
