// The double-precision judge of dacrt-bench (bench/double_oracle.h) on cases whose answers are known by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "double_oracle.h"

namespace dacrt::bench {
namespace {

OracleRay ray(double ox, double oy, double oz, double dx, double dy, double dz) {
  OracleRay r;
  r.o[0] = ox, r.o[1] = oy, r.o[2] = oz;
  r.d[0] = dx, r.d[1] = dy, r.d[2] = dz;
  return r;
}

TEST(DoubleOracle, DistanceInsideAndOutsideATriangle) {
  TriangleMesh m;
  m.add_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  const DoubleOracle oracle(m);
  const OracleTriangleHit in = oracle.intersect(ray(0.25, 0.25, 1, 0, 0, -1), 0);
  EXPECT_TRUE(in.inside());
  EXPECT_DOUBLE_EQ(in.t, 1.0);
  EXPECT_DOUBLE_EQ(in.outside, 0.0);
  EXPECT_NEAR(in.margin, 0.25, 1e-15);  // to the legs x = 0 and y = 0
  EXPECT_NEAR(in.origin_plane_distance, 1.0, 1e-15);
  EXPECT_NEAR(in.cos_angle, 1.0, 1e-15);
  // Beyond the hypotenuse x + y = 1 by (2.5 - 1) / sqrt(2).
  const OracleTriangleHit out = oracle.intersect(ray(2, 0.5, 1, 0, 0, -2), 0);
  EXPECT_FALSE(out.inside());
  EXPECT_DOUBLE_EQ(out.t, 0.5);  // t counts in units of |d| = 2
  EXPECT_NEAR(out.outside, 1.5 / std::sqrt(2.0), 1e-14);
  EXPECT_EQ(out.margin, 0.0);
  // Behind the origin: t < 0, still reported (the caller compares with tmin).
  EXPECT_DOUBLE_EQ(oracle.intersect(ray(0.25, 0.25, 1, 0, 0, 1), 0).t, -1.0);
  EXPECT_TRUE(oracle.intersect(ray(0.25, 0.25, 1, 1, 0, 0), 0).parallel);
}

TEST(DoubleOracle, DegenerateTrianglesAreNeverHit) {
  TriangleMesh m;
  m.add_triangle({0, 0, 0}, {1, 0, 0}, {2, 0, 0});
  const DoubleOracle oracle(m);
  EXPECT_TRUE(oracle.intersect(ray(0.5, 0, 1, 0, 0, -1), 0).degenerate);
  EXPECT_EQ(oracle.closest(ray(0.5, 0, 1, 0, 0, -1)).prim, HitStream::kNoHit);
}

TEST(DoubleOracle, ClosestIsBruteForceWithTiesToTheLowerIndex) {
  TriangleMesh m;
  m.add_triangle({-1, -1, 5}, {1, -1, 5}, {0, 1, 5});  // 0: far
  m.add_triangle({-1, -1, 2}, {1, -1, 2}, {0, 1, 2});  // 1 and 2: coplanar duplicates, nearer
  m.add_triangle({-1, -1, 2}, {1, -1, 2}, {0, 1, 2});
  m.add_triangle({-1, -1, -1}, {1, -1, -1}, {0, 1, -1});  // 3: behind
  const DoubleOracle oracle(m);
  const OracleClosest c = oracle.closest(ray(0, 0, 0, 0, 0, 1));
  EXPECT_EQ(c.prim, 1u);
  EXPECT_DOUBLE_EQ(c.t, 2.0);
  OracleRay short_ray = ray(0, 0, 0, 0, 0, 1);
  short_ray.tmax = 1.5;
  EXPECT_EQ(oracle.closest(short_ray).prim, HitStream::kNoHit);
  EXPECT_EQ(oracle.closest(ray(5, 5, 0, 0, 0, 1)).prim, HitStream::kNoHit);
  EXPECT_EQ(oracle.candidates(ray(0, 0, 0, 0, 0, 1), 1.9, 2.1, 0), (std::vector<uint32_t>{1, 2}));
  EXPECT_EQ(oracle.plane_sine(1, 2), 0.0);
}

TEST(DoubleOracle, PlaneSine) {
  TriangleMesh m;
  m.add_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});  // z = 0
  m.add_triangle({0, 0, 0}, {0, 1, 0}, {0, 0, 1});  // x = 0
  const DoubleOracle oracle(m);
  EXPECT_NEAR(oracle.plane_sine(0, 1), 1.0, 1e-15);
}

}  // namespace
}  // namespace dacrt::bench

namespace dacrt::bench {
namespace {

TEST(DoubleOracle, AnEdgeIsCoveredOnlyByANeighbourOnItsFarSideAsTheRaySeesIt) {
  TriangleMesh m;
  m.add_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});    // 0
  m.add_triangle({1, 0, 0}, {0, 1, 0}, {1, 1, 0});    // 1: across the hypotenuse, flat
  m.add_triangle({1, 0, 0}, {0, 1, 0}, {0.2f, 0.2f, 1});  // 2: folded back over 0 (a silhouette crease)
  m.add_triangle({5, 5, 0}, {6, 5, 0}, {5, 6, 0});    // 3: elsewhere
  const DoubleOracle oracle(m);
  const OracleRay down = ray(0.5, 0.49, 1, 0, 0, -1);  // just inside 0, near its hypotenuse
  const OracleTriangleHit h = oracle.intersect(down, 0);
  EXPECT_EQ(h.nearest_edge, 0);  // the hypotenuse, opposite vertex 0
  EXPECT_TRUE(oracle.edge_covered(down, 0, 0, {0, 1}));
  EXPECT_FALSE(oracle.edge_covered(down, 0, 0, {0, 2}));
  EXPECT_FALSE(oracle.edge_covered(down, 0, 0, {3}));
  EXPECT_FALSE(oracle.edge_covered(down, 0, 1, {1}));  // the leg x = 0 has no neighbour
}

}  // namespace
}  // namespace dacrt::bench
