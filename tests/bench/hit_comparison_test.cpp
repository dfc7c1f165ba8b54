// dacrt-bench's rule for whether two tracers' hits are the same answer (bench/hit_comparison.h): a tie (another
// triangle at the same distance, confirmed in double) is not a mismatch, a t beyond tolerance is, and so is a
// hit against a miss.

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "double_oracle.h"
#include "hit_comparison.h"

namespace dacrt::bench {
namespace {

constexpr uint32_t kMiss = HitStream::kNoHit;

/// Triangles 0 and 1: the same triangle twice (coplanar duplicates) in the plane z = 2; 2 and 3: a quad at z = 5
/// split along its diagonal x = y (a shared edge); 4: a triangle far off to the side at z = 2.
TriangleMesh test_mesh() {
  TriangleMesh m;
  m.add_triangle({-1, -1, 2}, {1, -1, 2}, {0, 1, 2});
  m.add_triangle({-1, -1, 2}, {1, -1, 2}, {0, 1, 2});
  m.add_triangle({-1, -1, 5}, {1, -1, 5}, {1, 1, 5});
  m.add_triangle({-1, -1, 5}, {1, 1, 5}, {-1, 1, 5});
  m.add_triangle({10, 10, 2}, {11, 10, 2}, {10, 11, 2});
  return m;
}

RayStream one_ray(const Vec3f& o, const Vec3f& d) {
  RayStream r;
  r.push_back(o, d);
  return r;
}

struct Fixture : ::testing::Test {
  TriangleMesh mesh = test_mesh();
  DoubleOracle oracle{mesh};
  HitTolerance tolerance;
  RayStream down_z = one_ray({0, 0, 0}, {0, 0, 1});  // meets triangles 0 and 1 at t = 2
  HitVerdict judge(const RayStream& rays, uint32_t pa, float ta, uint32_t pb, float tb,
                   const DoubleOracle* o = nullptr) {
    return judge_hit(rays, 0, pa, ta, pb, tb, o ? o : &oracle, tolerance);
  }
};

using HitComparisonRule = Fixture;

TEST_F(HitComparisonRule, SameTriangleSameTIsIdentical) {
  EXPECT_EQ(judge(down_z, 0, 2.f, 0, 2.f), HitVerdict::identical);
  EXPECT_EQ(judge(down_z, kMiss, INFINITY, kMiss, INFINITY), HitVerdict::identical);
}

TEST_F(HitComparisonRule, SameTriangleAFewUlpsApartIsAUlpDifferenceNotAMismatch) {
  EXPECT_EQ(judge(down_z, 0, 2.f, 0, std::nextafter(2.f, 3.f)), HitVerdict::t_ulp_difference);
  EXPECT_EQ(judge(down_z, 0, 2.f, 0, 2.f * (1 + 5e-6f)), HitVerdict::t_ulp_difference);
}

TEST_F(HitComparisonRule, TBeyondToleranceIsAMismatch) {
  EXPECT_EQ(judge(down_z, 0, 2.f, 0, 2.001f), HitVerdict::t_mismatch);
  EXPECT_EQ(judge(down_z, 0, 2.f, 2, 5.f), HitVerdict::mismatch);  // another triangle, further away
}

TEST_F(HitComparisonRule, ACoplanarDuplicateAtTheSameDistanceIsATie) {
  EXPECT_EQ(judge(down_z, 0, 2.f, 1, 2.f), HitVerdict::tie);
  EXPECT_EQ(judge(down_z, 1, 2.f, 0, std::nextafter(2.f, 3.f)), HitVerdict::tie);
}

TEST_F(HitComparisonRule, ASharedEdgeIsATie) {
  // From z = 3 (past the triangles at z = 2) straight onto the diagonal x = y of the quad at z = 5: on the edge
  // of both of its triangles, each a right answer.
  const RayStream on_edge = one_ray({0.25f, 0.25f, 3}, {0, 0, 1});
  EXPECT_EQ(judge(on_edge, 2, 2.f, 3, 2.f), HitVerdict::tie);
  EXPECT_EQ(judge(on_edge, 3, 2.f, 2, 2.f), HitVerdict::tie);
}

TEST_F(HitComparisonRule, ATieNeedsTheOracle) {
  // Without the double-precision check, another triangle is a mismatch even at the same t.
  EXPECT_EQ(judge_hit(down_z, 0, 0, 2.f, 1, 2.f, nullptr, tolerance), HitVerdict::mismatch);
}

TEST_F(HitComparisonRule, ATriangleTheRayDoesNotMeetIsAMismatchEvenAtTheSameT) {
  // Triangle 4 lies in the same plane z = 2, but 10 units to the side: reporting it at t = 2 is wrong.
  EXPECT_EQ(judge(down_z, 0, 2.f, 4, 2.f), HitVerdict::mismatch);
}

TEST_F(HitComparisonRule, AHitAgainstAMissIsAMismatch) {
  EXPECT_EQ(judge(down_z, 0, 2.f, kMiss, INFINITY), HitVerdict::mismatch);
  EXPECT_EQ(judge(down_z, kMiss, INFINITY, 1, 2.f), HitVerdict::mismatch);
}

TEST_F(HitComparisonRule, TheToleranceHasARelativeAndACoordinatePart) {
  // Origin at 0, hit at z = 2: scale 2, so 1e-5 * 2 + 64 * FLT_EPSILON * 2.
  EXPECT_NEAR(t_tolerance(tolerance, down_z, 0, 2.0, 2.0), 2e-5 + 128 * FLT_EPSILON, 1e-12);
  // Far from the world's origin the coordinate part dominates near t = 0: the rounding of v - o.
  const RayStream far = one_ray({1000, 0, 0}, {0, 0, 2});  // |d| = 2: t counts in half units
  EXPECT_NEAR(t_tolerance(tolerance, far, 0, 0.0, 0.0), 64 * FLT_EPSILON * 1000 / 2, 1e-9);
  EXPECT_NEAR(edge_tolerance(tolerance, far, 0, 0.0), 64 * FLT_EPSILON * 1000, 1e-9);
}

TEST_F(HitComparisonRule, CountsPutEveryRayInExactlyOneClass) {
  RayStream rays;
  for (int k = 0; k < 6; ++k) rays.push_back({0, 0, 0}, {0, 0, 1});
  HitStream a, b;
  a.resize(6), b.resize(6);
  const float next = std::nextafter(2.f, 3.f);
  const std::pair<uint32_t, float> ref[6] = {{0, 2.f}, {0, 2.f}, {0, 2.f}, {0, 2.f}, {0, 2.f}, {kMiss, INFINITY}};
  const std::pair<uint32_t, float> oth[6] = {{0, 2.f}, {0, next}, {0, 2.5f}, {1, 2.f}, {kMiss, INFINITY}, {kMiss, INFINITY}};
  for (int k = 0; k < 6; ++k) {
    a.prim[k] = ref[k].first, a.t[k] = ref[k].second;
    b.prim[k] = oth[k].first, b.t[k] = oth[k].second;
  }
  const HitCounts c = compare_hits(rays, a, b, &oracle, tolerance);
  EXPECT_EQ(c.identical, 2u);
  EXPECT_EQ(c.t_ulp_differences, 1u);
  EXPECT_EQ(c.t_mismatches, 1u);
  EXPECT_EQ(c.ties, 1u);
  EXPECT_EQ(c.mismatches, 1u);
  EXPECT_EQ(c.not_identical(), 4u);
  EXPECT_EQ(c.triangle_differences(), 2u);
}

}  // namespace
}  // namespace dacrt::bench
