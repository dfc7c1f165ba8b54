// The crossover of a dynamic scene (bench/crossover.h) on synthetic sweeps whose answer is known in closed form.

#include "crossover.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace dacrt::bench {
namespace {

TEST(Crossover, InterpolatesTheSignChangeInLogSpace) {
  // DACRT 2x faster at 1 ray per triangle, 2x slower at 4: log(t_d / t_e) goes from -log 2 to +log 2, so it is 0
  // halfway in log(rays), at 2 rays per triangle.
  const Crossover c = find_crossover({{4.0, 20.0, 10.0}, {1.0, 5.0, 10.0}, {0.25, 1.0, 10.0}});
  ASSERT_EQ(c.crossings.size(), 1u);
  EXPECT_NEAR(c.crossings[0].rays_per_triangle, 2.0, 1e-12);
  EXPECT_TRUE(c.crossings[0].dacrt_faster_below);
  EXPECT_DOUBLE_EQ(c.min_rays_per_triangle, 0.25);
  EXPECT_DOUBLE_EQ(c.max_rays_per_triangle, 4.0);
  EXPECT_EQ(crossover_statement(c), "DACRT faster below 2 rays per triangle");
}

TEST(Crossover, UnevenRatiosPlaceTheCrossingByTheirLogarithms) {
  // log ratios -log 8 at 1 and +log 2 at 16: zero 3/4 of the way in log(rays), at 16^(3/4) = 8.
  const Crossover c = find_crossover({{1.0, 1.0, 8.0}, {16.0, 4.0, 2.0}});
  ASSERT_EQ(c.crossings.size(), 1u);
  EXPECT_NEAR(c.crossings[0].rays_per_triangle, 8.0, 1e-9);
}

TEST(Crossover, NoSignChangeSaysEverywhereOrNowhere) {
  const Crossover everywhere = find_crossover({{0.5, 1.0, 2.0}, {2.0, 3.0, 4.0}});
  EXPECT_TRUE(everywhere.crossings.empty());
  EXPECT_TRUE(everywhere.dacrt_faster_everywhere);
  EXPECT_EQ(crossover_statement(everywhere), "DACRT faster at every size measured (0.5-2 rays per triangle)");
  const Crossover nowhere = find_crossover({{0.5, 3.0, 2.0}});
  EXPECT_TRUE(nowhere.dacrt_faster_nowhere);
  EXPECT_EQ(crossover_statement(nowhere), "DACRT faster at none (0.5-0.5 rays per triangle)");
}

TEST(Crossover, SlowerThenFasterIsACrossingAbove) {
  const Crossover c = find_crossover({{1.0, 2.0, 1.0}, {100.0, 1.0, 2.0}});
  ASSERT_EQ(c.crossings.size(), 1u);
  EXPECT_FALSE(c.crossings[0].dacrt_faster_below);
  EXPECT_NEAR(c.crossings[0].rays_per_triangle, 10.0, 1e-9);
  EXPECT_EQ(crossover_statement(c), "DACRT faster above 10 rays per triangle");
}

TEST(Crossover, EqualTimesAreNotFaster) {
  const Crossover c = find_crossover({{1.0, 1.0, 1.0}, {2.0, 1.0, 1.0}});
  EXPECT_TRUE(c.dacrt_faster_nowhere);
}

TEST(Crossover, RefusesBadPoints) {
  EXPECT_THROW(find_crossover({}), std::invalid_argument);
  EXPECT_THROW(find_crossover({{1.0, 0.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(find_crossover({{-1.0, 1.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(find_crossover({{1.0, 1.0, NAN}}), std::invalid_argument);
  EXPECT_THROW(find_crossover({{1.0, 1.0, 2.0}, {1.0, 3.0, 2.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace dacrt::bench
