// Tracer::set_cancel_flag, for every method and one or two threads: a flag raised during a trace that would take
// a minute stops it, set_scene keeps the previous scene, and once the flag is lowered the same tracer gives
// exactly a fresh tracer's answers (nothing of the cut-short call is left behind).
//
// No assertion races the clock. The flag rises 100 ms into a trace that needs tens of seconds on any machine, so
// it always rises mid-trace; the assertion is that the call comes back at all within a guard (kHangGuardMs) that
// is a fifth of the uncancelled time on the fastest machine we know and 100 times what a cancel needs (2-30 ms
// measured). How soon it came back is printed and recorded, not asserted.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <iostream>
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
/// single-threaded on the 2-core development machines, 65,536 random rays took 1.3 s (ours), 1.5 s (afra),
/// 3.3 s (embree) and 1.7 s (naive); kSlowRays is 32 times that (1.3 s x 32 = 42 s for the fastest method, half
/// that on two threads), 2M rays or about 200 MB with the tracers' working copies.
TriangleMesh overlapping_scene() { return testing::random_triangle_soup(3, 20000, 2.f); }
constexpr size_t kSlowRays = size_t(1) << 21;
const BBox3f kRegion{{-1.f, -1.f, -1.f}, {1.f, 1.f, 1.f}};

/// Only against a hang: an uncancelled kSlowRays trace takes over 20 s even on two threads.
constexpr double kHangGuardMs = 10000.0;

class TracerCancellation : public ::testing::TestWithParam<std::tuple<std::string, int>> {
 protected:
  std::unique_ptr<Tracer> make() const {
    TracerOptions options;
    options.threads = std::get<1>(GetParam());
    return make_tracer(std::get<0>(GetParam()), options);
  }
  bool is_dacrt() const { return std::get<0>(GetParam()) == "afra" || std::get<0>(GetParam()) == "ours"; }
};

TEST_P(TracerCancellation, FlagRaisedDuringATraceStopsItAndLeavesNothingBehind) {
  const TriangleMesh mesh = overlapping_scene();
  const std::unique_ptr<Tracer> tracer = make();
  std::atomic<bool> cancel{false};
  tracer->set_cancel_flag(&cancel);
  tracer->set_scene(mesh);
  const RayStream slow = testing::random_rays(4, kSlowRays, kRegion);

  HitStream hits;
  double latency_ms = 0;
  {
    testing::RaiseAfter raiser(cancel, std::chrono::milliseconds(100));
    tracer->trace_closest(slow, hits);
    latency_ms = raiser.ms_until(Clock::now());
  }
  ASSERT_GE(latency_ms, 0.0) << "a trace of " << kSlowRays << " rays through the overlapping scene ended within "
                             << "100 ms: the workload no longer outlasts the flag, make it larger";
  RecordProperty("cancel_latency_ms", std::to_string(latency_ms));
  std::cout << "the trace returned " << latency_ms << " ms after the flag rose\n";
  EXPECT_LT(latency_ms, kHangGuardMs) << "the flag did not stop the trace";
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
  EXPECT_LT(ms_between(start, Clock::now()), kHangGuardMs) << "the raised flag did not stop the traces";
  EXPECT_EQ(hits.size(), slow.size());
  EXPECT_EQ(occluded.size(), slow.size());
  // No ray met a triangle: the work itself was skipped, whatever the clock says.
  EXPECT_EQ(closest.ray_triangle_tests, 0u);
  EXPECT_EQ(any.ray_triangle_tests, 0u);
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
