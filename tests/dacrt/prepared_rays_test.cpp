// engine/dacrt/prepared_rays: the ten record arrays start on distinct cache lines modulo 4 KiB for every stream
// size, so that the swaps of a partition, which touch all ten at one index, never crowd into one cache set; and
// the records hold what the stream says.

#include "dacrt/prepared_rays.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>

#include "rays/ray_stream.h"

namespace dacrt {
namespace {

RayStream rays_of_size(size_t n) {
  RayStream rays;
  for (size_t i = 0; i < n; ++i) rays.push_back({float(i % 7), 0.f, 1.f}, {0.f, 1.f, -2.f}, 0.f, 10.f);
  return rays;
}

TEST(PreparedRays, RecordArraysNeverShareACacheSetPositionWithinAPage) {
  // 4,080 and 65,520 rays once made the arrays exactly 16 KiB and 256 KiB apart (the layout issue 9 found at
  // 4,194,284 rays, 16 MiB apart): every one of them at the same offset in its page.
  for (size_t n : {size_t(1), size_t(4080), size_t(4081), size_t(65520), size_t(100003), size_t(1) << 20}) {
    PreparedRays prepared;
    prepared.prepare(rays_of_size(n), 1);
    const RayArrays& a = prepared.arrays();
    const void* starts[] = {a.ox, a.oy, a.oz, a.ix, a.iy, a.iz, a.tmin, a.thit, a.prim, a.ray};
    std::set<uintptr_t> lines_in_page;
    for (const void* p : starts) {
      const uintptr_t address = reinterpret_cast<uintptr_t>(p);
      EXPECT_EQ(address % 64, 0u) << "n " << n << ": an array does not start on a cache line";
      lines_in_page.insert(address % 4096 / 64);
    }
    EXPECT_EQ(lines_in_page.size(), 10u) << "n " << n << ": two record arrays start at the same line of a page";
  }
}

TEST(PreparedRays, RecordsHoldTheStreamInOrder) {
  const RayStream rays = rays_of_size(5000);
  PreparedRays prepared;
  prepared.prepare(rays, 2);
  const RayArrays& a = prepared.arrays();
  ASSERT_EQ(prepared.size(), rays.size());
  for (size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(a.ox[i], rays.ox[i]) << i;
    ASSERT_EQ(a.iy[i], 1.f) << i;
    ASSERT_EQ(a.iz[i], -0.5f) << i;
    ASSERT_EQ(a.thit[i], rays.tmax[i]) << i;
    ASSERT_EQ(a.prim[i], HitStream::kNoHit) << i;
    ASSERT_EQ(a.ray[i], uint32_t(i)) << i;
  }
  EXPECT_EQ(prepared.max_abs_origin(), 6.f);
}

}  // namespace
}  // namespace dacrt
