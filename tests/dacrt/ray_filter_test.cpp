// The ray filter (engine/dacrt/ray_filter.h): for every way of filtering (one pass or two, the child's rays at the
// front, at the back, or at the end with fewer swaps) and every range length around the 64-record block size,
// the records that meet the box end up exactly at the end the result names, the rest at the other end, every
// record moves whole, nothing outside the range changes, and the swaps counted are the exchanges made.

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "dacrt/kernels/kernel_table.h"
#include "dacrt/ray_filter.h"
#include "support/kernel_isa.h"

namespace dacrt {
namespace {

/// Records whose fields derive from their id (so a record torn apart by a swap is caught), with directions
/// from a fixed generator and padding past the end as PreparedRays has.
struct Records {
  explicit Records(size_t count, uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<float> pos(-2.f, 2.f), dir(-1.f, 1.f);
    const size_t padded = count + 64;
    for (auto* v : {&ox, &oy, &oz, &ix, &iy, &iz, &tmin, &thit}) v->assign(padded, 0.f);
    prim.assign(padded, HitStream::kNoHit);
    ray.assign(padded, 0);
    for (size_t i = 0; i < count; ++i) {
      ox[i] = pos(rng); oy[i] = pos(rng); oz[i] = pos(rng);
      ix[i] = 1.f / dir(rng); iy[i] = 1.f / dir(rng); iz[i] = 1.f / dir(rng);
      tmin[i] = 0.f;
      thit[i] = 0.5f + float(i % 7);
      prim[i] = uint32_t(i) * 3u;
      ray[i] = uint32_t(i);
    }
  }
  RayArrays arrays() {
    return RayArrays{ox.data(), oy.data(), oz.data(), ix.data(), iy.data(), iz.data(), tmin.data(), thit.data(),
                     prim.data(), ray.data()};
  }
  std::vector<float> ox, oy, oz, ix, iy, iz, tmin, thit;
  std::vector<uint32_t> prim, ray;
};

struct Way {
  FilterSide side;
  bool one_pass;
  std::string name;
};

const std::vector<Way>& ways() {
  static const std::vector<Way> w{{FilterSide::front, true, "one pass, front"},
                                  {FilterSide::back, true, "one pass, back"},
                                  {FilterSide::front, false, "two passes, front"},
                                  {FilterSide::back, false, "two passes, back"},
                                  {FilterSide::fewer_swaps, false, "two passes, fewer swaps"}};
  return w;
}

using RayFilterTest = KernelIsaTest;

TEST_P(RayFilterTest, GathersExactlyTheRecordsThatMeetTheBoxAtTheNamedEnd) {
  // Boxes that most, about half and few of the rays meet.
  const FilterBox boxes[] = {{{-3.f, -3.f, -3.f}, {3.f, 3.f, 3.f}},
                             {{-0.5f, -2.f, -1.f}, {1.5f, 0.5f, 1.f}},
                             {{0.9f, 0.9f, 0.9f}, {1.f, 1.f, 1.f}}};
  for (size_t n : {size_t(0), size_t(1), size_t(63), size_t(64), size_t(65), size_t(127), size_t(128), size_t(129),
                   size_t(191), size_t(1000), size_t(4099)}) {
    for (size_t b = 0; b < std::size(boxes); ++b) {
      for (const Way& way : ways()) {
        SCOPED_TRACE("n " + std::to_string(n) + ", box " + std::to_string(b) + ", " + way.name);
        const size_t begin = 5, total = n + 11;  // a range inside a larger array
        Records records(total, 7 + n);
        const RayArrays r = records.arrays();
        // What the box test says of each record, before anything moves.
        std::vector<uint64_t> mask(total / 64 + 2, 0);
        kernels().classify_rays(r, boxes[b], 0, total, mask.data());
        std::vector<bool> meets(total);
        for (size_t i = 0; i < total; ++i) meets[i] = (mask[i / 64] >> (i % 64)) & 1;
        const size_t expected = size_t(std::count(meets.begin() + begin, meets.begin() + begin + n, true));

        std::vector<uint64_t> scratch(n / 64 + 2, 0);
        const FilterResult result =
            filter_rays(kernels(), r, boxes[b], begin, n, way.side, way.one_pass, scratch.data());
        ASSERT_EQ(result.inside, expected);
        if (way.side != FilterSide::fewer_swaps) {
          ASSERT_EQ(result.side, way.side);
        }
        const size_t first = result.first(begin, n);
        ASSERT_TRUE(first == begin || first + expected == begin + n);
        std::vector<uint32_t> ids;
        for (size_t i = 0; i < total; ++i) {
          const uint32_t id = r.ray[i];
          ASSERT_EQ(r.prim[i], id * 3u) << "record " << i << " was torn apart";
          ASSERT_EQ(r.thit[i], 0.5f + float(id % 7)) << "record " << i << " was torn apart";
          if (i < begin || i >= begin + n) {
            ASSERT_EQ(id, i) << "record " << i << " outside the range moved";
            continue;
          }
          const bool in_child_range = i >= first && i < first + expected;
          ASSERT_EQ(meets[id], in_child_range) << "record " << i << " (ray " << id << ") on the wrong side";
          ids.push_back(id);
        }
        std::sort(ids.begin(), ids.end());
        std::vector<uint32_t> all(n);
        std::iota(all.begin(), all.end(), uint32_t(begin));
        ASSERT_EQ(ids, all) << "the range is not a permutation of its records";
        // Each swap fixes two misplaced records, so at most min(inside, outside) swaps; none when nothing moves.
        ASSERT_LE(result.swaps, std::min(expected, n - expected));
      }
    }
  }
}

// Choosing the end by the mask never costs more swaps than either fixed end, and is what it says it is.
TEST_P(RayFilterTest, FewerSwapsIsNeverWorseThanEitherEnd) {
  const FilterBox box{{-0.5f, -2.f, -1.f}, {1.5f, 0.5f, 1.f}};
  for (size_t n : {size_t(100), size_t(1000), size_t(5000)}) {
    uint64_t swaps[3] = {};
    const FilterSide sides[3] = {FilterSide::front, FilterSide::back, FilterSide::fewer_swaps};
    for (int s = 0; s < 3; ++s) {
      Records records(n, 99 + n);
      std::vector<uint64_t> scratch(n / 64 + 2, 0);
      swaps[s] = filter_rays(kernels(), records.arrays(), box, 0, n, sides[s], false, scratch.data()).swaps;
    }
    EXPECT_EQ(swaps[2], std::min(swaps[0], swaps[1])) << "n " << n;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryIsa, RayFilterTest, kEveryKernelIsa, kernel_isa_name);

}  // namespace
}  // namespace dacrt
