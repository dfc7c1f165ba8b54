// --explain-mismatches' classes (bench/mismatch_explainer.h) on hand-made disagreements with known answers.

#include <gtest/gtest.h>

#include <cmath>

#include "mismatch_explainer.h"

namespace dacrt::bench {
namespace {

constexpr uint32_t kMiss = HitStream::kNoHit;

/// 0, 1: a floor quad at y = 0, 2, 3: a ceiling quad at y = 10 (both 2000 wide, split along x = z), 4: a copy of 2
/// (coplanar duplicate), 5: a small triangle at y = 7 around (1, 7, 0).
TriangleMesh room() {
  TriangleMesh m;
  const float h = 1000;
  for (const float y : {0.f, 10.f}) {
    m.add_triangle({-h, y, -h}, {h, y, -h}, {h, y, h});
    m.add_triangle({-h, y, -h}, {h, y, h}, {-h, y, h});
  }
  m.add_triangle({-h, 10, -h}, {h, 10, -h}, {h, 10, h});
  m.add_triangle({0, 7, -1}, {2, 7, -1}, {1, 7, 1});
  return m;
}

TEST(MismatchExplainer, ClassifiesTiesSelfHitsAndWrongAnswers) {
  const TriangleMesh mesh = room();
  const DoubleOracle oracle(mesh);
  RayStream rays;
  HitStream reference, other;
  std::vector<uint32_t> origins;
  const auto add = [&](Vec3f o, Vec3f d, uint32_t origin, uint32_t pr, float tr, uint32_t po, float to) {
    rays.push_back(o, d);
    reference.prim.push_back(pr), reference.t.push_back(tr);
    other.prim.push_back(po), other.t.push_back(to);
    origins.push_back(origin);
  };
  const float inf = INFINITY;
  // 0: agreement (not a disagreement at all).
  add({5, 5, 0}, {0, 1, 0}, kMiss, 2, 5.f, 2, 5.f);
  // 1: coplanar duplicates 2 and 4 of the ceiling, both at t = 5: a tie.
  add({5, 5, 0}, {0, 1, 0}, kMiss, 2, 5.f, 4, 5.f);
  // 2: leaving the floor upwards, 1e-3 above it; the reference reports the floor it starts from at t = 0 (behind
  // the start in exact arithmetic), the other the ceiling.
  add({5, 1e-3f, 0}, {0.6f, 0.8f, 0}, 0, 0, 0.f, 2, (10 - 1e-3f) / 0.8f);
  // 3: the other side finds nothing under the ceiling: wrong.
  add({5, 5, 0}, {0, 1, 0}, kMiss, 2, 5.f, kMiss, inf);
  // 4: the reference passes the small triangle at y = 7 and reports the ceiling: wrong.
  add({1, 5, 0}, {0, 1, 0}, kMiss, 2, 5.f, 5, 2.f);
  // 5: 1e-6 outside the open edge z = -1 of the small triangle (a float test may fairly take it), the reference
  // takes it, the other the ceiling behind: both defensible, an edge graze.
  add({1, 5, -1.000001f}, {0, 1, 0}, kMiss, 5, 2.f, 2, 5.f);
  const MismatchExplanation e = explain_mismatches(oracle, rays, reference, other, &origins, 100, HitTolerance{});
  EXPECT_EQ(e.disagreements, 5u);
  ASSERT_EQ(e.sample.size(), 5u);
  EXPECT_EQ(e.sample[0].ray, 1u);
  EXPECT_EQ(e.sample[0].verdict, DisagreementClass::tie);
  EXPECT_EQ(e.sample[0].detail, "coplanar triangles");
  EXPECT_EQ(e.sample[1].verdict, DisagreementClass::self_hit);
  EXPECT_EQ(e.sample[1].detail, "reference hits behind its start, the triangle it starts from");
  EXPECT_EQ(e.sample[2].verdict, DisagreementClass::other_wrong);
  EXPECT_EQ(e.sample[2].detail, "no hit where the oracle finds one well inside its edges");
  EXPECT_EQ(e.sample[3].verdict, DisagreementClass::reference_wrong);
  EXPECT_EQ(e.sample[3].detail, "missed a closer triangle well inside its edges");
  EXPECT_EQ(e.sample[3].truth.prim, 5u);
  EXPECT_EQ(e.sample[4].verdict, DisagreementClass::edge_graze);
  EXPECT_EQ(e.sample[4].detail, "other exact, reference within float error of an open edge");
  EXPECT_EQ(e.counts[size_t(DisagreementClass::tie)], 1u);
  EXPECT_EQ(e.counts[size_t(DisagreementClass::self_hit)], 1u);
  EXPECT_EQ(e.counts[size_t(DisagreementClass::unexplained)], 0u);

  // A sample smaller than the disagreements is spread over them, first one included.
  const MismatchExplanation two = explain_mismatches(oracle, rays, reference, other, &origins, 2, HitTolerance{});
  EXPECT_EQ(two.disagreements, 5u);
  ASSERT_EQ(two.sample.size(), 2u);
  EXPECT_EQ(two.sample[0].ray, 1u);
  EXPECT_EQ(two.sample[1].ray, 3u);  // disagreement 5 / 2 = 2 of [1, 2, 3, 4, 5]
}

TEST(MismatchExplainer, OriginOffsetBoundFollowsRayGeneration) {
  RayStream rays;
  rays.push_back({0, 0, 0}, {0, 0, 1});        // near 0: 1/65536 per component
  rays.push_back({1024, 0, 0}, {0, 0, 1});     // ulp(1024) = 2^-13, 256 of them = 2^-5
  EXPECT_NEAR(origin_offset_bound(rays, 0), std::sqrt(3.0) / 65536, 1e-12);
  EXPECT_NEAR(origin_offset_bound(rays, 1), std::sqrt(0x1p-10 + 2.0 / (65536.0 * 65536.0)), 1e-9);
}

}  // namespace
}  // namespace dacrt::bench
