// Tracer::set_cancel_flag, for every method and one or two threads: a raised flag stops a trace that would take
// seconds within a second of being raised, set_scene keeps the previous scene, and once the flag is lowered the
// same tracer gives exactly a fresh tracer's answers (nothing of the cut-short call is left behind).

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <tuple>

#include "support/raise_after.h"
#include "support/test_scenes.h"
#include "trace/tracer.h"

namespace dacrt {
namespace {

using Clock = std::chrono::steady_clock;
double ms_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

/// 20,000 random triangles each about as large as the whole scene: nearly every box meets nearly every ray, so
/// neither DACRT's partition nor Embree's BVH can prune, and closest-hit traces are slow for every method. Measured
/// single-threaded on the 2-core development machine, 65,536 random rays took 1.3 s (ours), 1.5 s (afra),
/// 3.3 s (embree) and 1.7 s (naive); kSlowRays is twice that.
TriangleMesh overlapping_scene() { return testing::random_triangle_soup(3, 20000, 2.f); }
constexpr size_t kSlowRays = 131072;
const BBox3f kRegion{{-1.f, -1.f, -1.f}, {1.f, 1.f, 1.f}};

/// Generous: the service's requirement is "stops within a second", and a cancelled call needs only milliseconds.
constexpr double kCancelBoundMs = 1000.0;

class TracerCancellation : public ::testing::TestWithParam<std::tuple<std::string, int>> {
 protected:
  std::unique_ptr<Tracer> make() const {
    TracerOptions options;
    options.threads = std::get<1>(GetParam());
    return make_tracer(std::get<0>(GetParam()), options);
  }
  bool is_dacrt() const { return std::get<0>(GetParam()) == "afra" || std::get<0>(GetParam()) == "ours"; }
};

TEST_P(TracerCancellation, FlagRaisedDuringATraceStopsItWithinASecondAndLeavesNothingBehind) {
  const TriangleMesh mesh = overlapping_scene();
  const std::unique_ptr<Tracer> tracer = make();
  std::atomic<bool> cancel{false};
  tracer->set_cancel_flag(&cancel);
  tracer->set_scene(mesh);
  const RayStream slow = testing::random_rays(4, kSlowRays, kRegion);

  testing::RaiseAfter raiser(cancel, std::chrono::milliseconds(100));
  HitStream hits;
  tracer->trace_closest(slow, hits);
  const double latency_ms = raiser.ms_until(Clock::now());
  EXPECT_GE(latency_ms, 0.0) << "the trace ended before the flag was raised: the test proves nothing";
  EXPECT_LT(latency_ms, kCancelBoundMs);
  EXPECT_EQ(hits.size(), slow.size());

  // The same tracer, flag lowered: exactly what a fresh tracer returns.
  cancel.store(false);
  const RayStream rays = testing::random_rays(5, 512, kRegion);
  HitStream again;
  OcclusionStream occluded;
  tracer->trace_closest(rays, again);
  tracer->trace_any(rays, occluded);
  const std::unique_ptr<Tracer> fresh = make();
  fresh->set_scene(mesh);
  HitStream expected;
  OcclusionStream expected_occluded;
  fresh->trace_closest(rays, expected);
  fresh->trace_any(rays, expected_occluded);
  const testing::HitComparison c = testing::compare_hits(expected, again);
  EXPECT_EQ(c.mismatches, 0u) << c.first_mismatch;
  EXPECT_EQ(occluded, expected_occluded);
}

TEST_P(TracerCancellation, FlagRaisedBeforehandStopsTracesAtOnce) {
  const std::unique_ptr<Tracer> tracer = make();
  tracer->set_scene(overlapping_scene());
  std::atomic<bool> cancel{true};
  tracer->set_cancel_flag(&cancel);
  const RayStream slow = testing::random_rays(4, kSlowRays, kRegion);
  HitStream hits;
  OcclusionStream occluded;
  const Clock::time_point start = Clock::now();
  const TraceStats closest = tracer->trace_closest(slow, hits);
  const TraceStats any = tracer->trace_any(slow, occluded);
  EXPECT_LT(ms_between(start, Clock::now()), kCancelBoundMs);
  EXPECT_EQ(hits.size(), slow.size());
  EXPECT_EQ(occluded.size(), slow.size());
  if (is_dacrt()) {  // the recursion did not enter a single node
    EXPECT_EQ(closest.nodes, 0u);
    EXPECT_EQ(any.nodes, 0u);
  }
}

TEST_P(TracerCancellation, SetSceneWithTheFlagRaisedKeepsThePreviousScene) {
  // Scene A: a triangle in z = 0; scene B: one in z = 1. A ray straight down from z = 2 meets B first.
  TriangleMesh a, b;
  a.add_triangle({-1.f, -1.f, 0.f}, {1.f, -1.f, 0.f}, {0.f, 1.f, 0.f});
  b.add_triangle({-1.f, -1.f, 1.f}, {1.f, -1.f, 1.f}, {0.f, 1.f, 1.f});
  RayStream rays;
  rays.push_back({0.f, 0.f, 2.f}, {0.f, 0.f, -1.f});
  const std::unique_ptr<Tracer> tracer = make();
  std::atomic<bool> cancel{false};
  tracer->set_cancel_flag(&cancel);
  tracer->set_scene(a);
  cancel.store(true);
  tracer->set_scene(b);
  cancel.store(false);
  HitStream hits;
  tracer->trace_closest(rays, hits);
  ASSERT_TRUE(hits.hit(0));
  EXPECT_FLOAT_EQ(hits.t[0], 2.f) << "scene A's triangle";
  tracer->set_scene(b);
  tracer->trace_closest(rays, hits);
  ASSERT_TRUE(hits.hit(0));
  EXPECT_FLOAT_EQ(hits.t[0], 1.f) << "scene B's triangle, once set_scene runs uncancelled";
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, TracerCancellation,
                         ::testing::Combine(::testing::Values("naive", "afra", "ours", "embree"),
                                            ::testing::Values(1, 2)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + std::to_string(std::get<1>(info.param)) +
                                  "_threads";
                         });

}  // namespace
}  // namespace dacrt
