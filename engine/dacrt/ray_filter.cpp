#include "dacrt/ray_filter.h"

#include <algorithm>

#include "dacrt/ray_partition.h"

namespace dacrt {
namespace {

constexpr size_t kBlock = 64;  // one mask word

/// Set bits of `mask` at positions [from, to).
size_t count_set_bits(const uint64_t* mask, size_t from, size_t to) {
  size_t count = 0;
  while (from < to) {
    const size_t word = from / 64, shift = from % 64;
    const size_t take = std::min<size_t>(64 - shift, to - from);
    uint64_t bits = mask[word] >> shift;
    if (take < 64) bits &= (uint64_t(1) << take) - 1;
    count += size_t(__builtin_popcountll(bits));
    from += take;
  }
  return count;
}

FilterResult filter_two_pass(const KernelTable& k, const RayArrays& rays, const FilterBox& box, size_t begin,
                             size_t n, FilterSide side, uint64_t* mask) {
  const size_t inside = k.classify_rays(rays, box, begin, n, mask);
  return partition_by_mask(rays, begin, n, side, inside, mask);
}

/// The records of a 64-record block that belong at the other end: bit b set for record base + b.
uint64_t misplaced_in_block(const KernelTable& k, const RayArrays& rays, const FilterBox& box, size_t base,
                            bool front_block, FilterSide side) {
  uint64_t inside = 0;
  k.classify_rays(rays, box, base, kBlock, &inside);
  const bool inside_belongs_front = side == FilterSide::front;
  // A front block must lose what does not belong at the front; a back block what does.
  return (front_block == inside_belongs_front) ? ~inside : inside;
}

FilterResult filter_one_pass(const KernelTable& k, const RayArrays& rays, const FilterBox& box, size_t begin,
                             size_t n, FilterSide side, uint64_t* mask) {
  // [lo, hi) is still unsorted; everything before lo belongs at the front, everything from hi on at the back.
  // The front block is [lo, lo + 64), the back block [hi - 64, hi); each is classified when taken, and a block
  // is retired (lo += 64 or hi -= 64) once it holds no misplaced record. Both must be whole and disjoint.
  size_t lo = 0, hi = n;
  uint64_t front_misplaced = 0, back_misplaced = 0;
  bool front_taken = false, back_taken = false;
  uint64_t swaps = 0;
  for (;;) {
    if (front_taken && front_misplaced == 0) { lo += kBlock; front_taken = false; }
    if (back_taken && back_misplaced == 0) { hi -= kBlock; back_taken = false; }
    if (hi - lo < 2 * kBlock) break;  // (a taken block stays inside [lo, hi), so this also covers it)
    if (!front_taken) { front_misplaced = misplaced_in_block(k, rays, box, begin + lo, true, side); front_taken = true; }
    if (!back_taken) { back_misplaced = misplaced_in_block(k, rays, box, begin + hi - kBlock, false, side); back_taken = true; }
    while (front_misplaced != 0 && back_misplaced != 0) {
      const unsigned a = unsigned(__builtin_ctzll(front_misplaced));
      const unsigned b = 63u - unsigned(__builtin_clzll(back_misplaced));
      swap_records(rays, begin + lo + a, begin + hi - kBlock + b);
      front_misplaced &= front_misplaced - 1;
      back_misplaced &= ~(uint64_t(1) << b);
      ++swaps;
    }
  }
  // Fewer than 128 records remain unsorted (possibly inside a half-used block): classify them again (the same
  // answer: nothing they are tested on has changed) and finish with the two-pass partition.
  const size_t rest = hi - lo;
  const size_t rest_inside = k.classify_rays(rays, box, begin + lo, rest, mask);
  const FilterResult tail = partition_by_mask(rays, begin + lo, rest, side, rest_inside, mask);
  // [0, lo) holds only records of the front side, [hi, n) only those of the back side.
  const size_t inside = side == FilterSide::front ? lo + tail.inside : (n - hi) + tail.inside;
  return FilterResult{inside, swaps + tail.swaps, side};
}

}  // namespace

FilterResult partition_by_mask(const RayArrays& rays, size_t begin, size_t n, FilterSide side, size_t inside,
                               uint64_t* mask) {
  if (side == FilterSide::fewer_swaps) {
    // Each outside record among the first `inside` must leave the front; each among the last, the back.
    const size_t front_swaps = inside - count_set_bits(mask, 0, inside);
    const size_t back_swaps = inside - count_set_bits(mask, n - inside, n);
    side = back_swaps < front_swaps ? FilterSide::back : FilterSide::front;
  }
  FilterResult result{inside, 0, side};
  if (inside == 0 || inside == n) return result;
  if (side == FilterSide::back) {  // gathering the outside records at the front puts the inside ones at the back
    for (size_t w = 0; w < (n + 63) / 64; ++w) mask[w] = ~mask[w];
  }
  partition_rays(rays, begin, n, mask, &result.swaps);
  return result;
}

FilterResult filter_rays(const KernelTable& kernels, const RayArrays& rays, const FilterBox& box, size_t begin,
                         size_t n, FilterSide side, bool one_pass, uint64_t* mask) {
  return one_pass && side != FilterSide::fewer_swaps ? filter_one_pass(kernels, rays, box, begin, n, side, mask)
                  : filter_two_pass(kernels, rays, box, begin, n, side, mask);
}

}  // namespace dacrt
