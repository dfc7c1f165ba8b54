#include "embree_ref/embree_tracer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "support/embree_isa.h"
#include "support/raise_after.h"
#include "support/test_scenes.h"

// Every test that traces or builds runs once per Embree ISA (support/embree_isa.h). Distances are compared with
// EmbreeDistanceEq, Embree's own tolerance, not bit for bit: its kernels differ per ISA.

namespace dacrt {
namespace {

using testing::EmbreeDistanceEq;

constexpr float kInf = std::numeric_limits<float>::infinity();

// The square [-1,1]^2 in the plane z = 0, split along its diagonal: triangle 0 below y = x, triangle 1 above.
TriangleMesh make_quad() {
  TriangleMesh mesh;
  mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

// The cube [-1,1]^3 as 12 triangles, two per face.
TriangleMesh make_box() {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.positions.push_back({i & 1 ? 1.f : -1.f, i & 2 ? 1.f : -1.f, i & 4 ? 1.f : -1.f});
  }
  mesh.indices = {0, 2, 3, 0, 3, 1,   // z = -1
                  4, 5, 7, 4, 7, 6,   // z = +1
                  0, 1, 5, 0, 5, 4,   // y = -1
                  2, 6, 7, 2, 7, 3,   // y = +1
                  0, 4, 6, 0, 6, 2,   // x = -1
                  1, 3, 7, 1, 7, 5};  // x = +1
  return mesh;
}

// Origins in [-3,3]^3 (some inside the box); half the rays aim at a point near the box, half go anywhere; tmax
// from just past the origin to beyond the box. The stream mixes hits, misses and segments that stop short.
RayStream random_rays_around_box(size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> position(-3.f, 3.f), target(-1.2f, 1.2f), segment(0.1f, 8.f);
  std::normal_distribution<float> gaussian;
  RayStream rays;
  for (size_t i = 0; i < count; ++i) {
    const Vec3f o{position(rng), position(rng), position(rng)};
    Vec3f d;
    do {
      d = i % 2 == 0 ? Vec3f{target(rng), target(rng), target(rng)} - o
                     : Vec3f{gaussian(rng), gaussian(rng), gaussian(rng)};
    } while (dot(d, d) < 1e-6f);
    rays.push_back(o, normalize(d), 0.f, i % 4 < 2 ? kInf : segment(rng));
  }
  return rays;
}

class EmbreeTracerIsa : public testing::EmbreeIsaTest {
 protected:
  /// A tracer on this test's ISA with `embree`'s other options.
  std::unique_ptr<EmbreeTracer> tracer_for(const TriangleMesh& mesh, int threads = 1, EmbreeOptions embree = {}) {
    TracerOptions options;
    options.threads = threads;
    auto tracer = std::make_unique<EmbreeTracer>(options, embree_options(embree));
    tracer->set_scene(mesh);
    return tracer;
  }
};

HitStream closest(Tracer& tracer, const RayStream& rays) {
  HitStream hits;
  tracer.trace_closest(rays, hits);
  return hits;
}

TEST(EmbreeTracer, NameIsEmbree) {
  EXPECT_EQ(EmbreeTracer(TracerOptions{}).name(), "embree");
  EXPECT_EQ(make_embree_tracer(TracerOptions{})->name(), "embree");
}

TEST_P(EmbreeTracerIsa, HitsTheTriangleUnderTheRayAtExactDistance) {
  auto tracer = tracer_for(make_quad());
  RayStream rays;
  rays.push_back({1.f / 3, -1.f / 3, 2}, {0, 0, -1});   // centroid of triangle 0, from above
  rays.push_back({-1.f / 3, 1.f / 3, -2}, {0, 0, 1});   // centroid of triangle 1, from below
  rays.push_back({0.5f, -0.25f, 4}, {0, 0, -2});        // non-unit direction: t counts in units of |d|
  const HitStream hits = closest(*tracer, rays);
  ASSERT_EQ(hits.size(), 3u);
  EXPECT_EQ(hits.prim[0], 0u);
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, hits.t[0], 2.f);
  EXPECT_EQ(hits.prim[1], 1u);
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, hits.t[1], 2.f);
  EXPECT_EQ(hits.prim[2], 0u);
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, hits.t[2], 2.f);
}

TEST_P(EmbreeTracerIsa, QuadCentreOnTheSharedEdgeHitsOneOfItsTriangles) {
  // Embree makes no promise which of two triangles at equal t it returns; it must return one (no crack).
  auto tracer = tracer_for(make_quad());
  RayStream rays;
  rays.push_back({0, 0, 2}, {0, 0, -1});
  const HitStream hits = closest(*tracer, rays);
  EXPECT_TRUE(hits.prim[0] == 0u || hits.prim[0] == 1u) << hits.prim[0];
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, hits.t[0], 2.f);
}

TEST_P(EmbreeTracerIsa, MissReturnsNoHitAndTmax) {
  auto tracer = tracer_for(make_quad());
  RayStream rays;
  rays.push_back({5, 5, 2}, {0, 0, -1});              // beside the quad
  rays.push_back({0.5f, -0.5f, 2}, {0, 0, 1}, 0, 7);  // pointing away
  rays.push_back({0.5f, -0.5f, 2}, {1, 0, 0});        // parallel to the plane
  const HitStream hits = closest(*tracer, rays);
  for (size_t i = 0; i < rays.size(); ++i) {
    EXPECT_EQ(hits.prim[i], HitStream::kNoHit) << "ray " << i;
    EXPECT_EQ(hits.t[i], rays.tmax[i]) << "ray " << i;
  }
}

TEST_P(EmbreeTracerIsa, SegmentLimitsExcludeHitsOutsideThem) {
  auto tracer = tracer_for(make_quad());
  RayStream rays;
  rays.push_back({0.5f, -0.5f, 2}, {0, 0, -1}, 0.f, 1.5f);   // stops short of the plane
  rays.push_back({0.5f, -0.5f, 2}, {0, 0, -1}, 2.5f, kInf);  // starts beyond it
  rays.push_back({0.5f, -0.5f, 2}, {0, 0, -1}, 1.5f, 2.5f);  // straddles it
  const HitStream hits = closest(*tracer, rays);
  EXPECT_EQ(hits.prim[0], HitStream::kNoHit);
  EXPECT_EQ(hits.t[0], 1.5f);
  EXPECT_EQ(hits.prim[1], HitStream::kNoHit);
  EXPECT_EQ(hits.t[1], kInf);
  EXPECT_EQ(hits.prim[2], 0u);
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, hits.t[2], 2.f);

  OcclusionStream occluded;
  tracer->trace_any(rays, occluded);
  EXPECT_EQ(occluded, (OcclusionStream{0, 0, 1}));
}

TEST_P(EmbreeTracerIsa, OriginOnTheSurfaceCountsOnlyInRobustModeAndSegmentEndsHoldBeyondTolerance) {
  // Embree's default depth test is tnear < t <= tfar; robust mode takes tnear <= t. Cross-checks against the
  // DACRT tracers, which accept t == tmin (an origin on a surface with tmin = 0), depend on knowing this. Only
  // the origin-on-the-surface case is exact on every ISA (the distance's numerator is exactly 0); a segment end
  // at the true distance 2 may fall either side of Embree's computed t (1.99999988 with the AVX2 kernels, 2 with
  // AVX-512), so the ends are tested just beyond Embree's tolerance on each side.
  const float below = 2.f * (1.f - 1e-5f), above = 2.f * (1.f + 1e-5f);
  RayStream rays;
  rays.push_back({0.5f, -0.5f, 0}, {0, 0, -1}, 0.f, kInf);      // 0: starts on the quad
  rays.push_back({0.5f, -0.5f, 2}, {0, 0, -1}, 0.f, below);     // 1: ends just before it
  rays.push_back({0.5f, -0.5f, 2}, {0, 0, -1}, 0.f, above);     // 2: ends just past it
  rays.push_back({0.5f, -0.5f, 2}, {0, 0, -1}, below, 3.f);     // 3: starts just before it
  rays.push_back({0.5f, -0.5f, 2}, {0, 0, -1}, above, 3.f);     // 4: starts just past it
  EmbreeOptions robust_options;
  robust_options.robust = true;
  for (const bool robust : {false, true}) {
    auto tracer = tracer_for(make_quad(), 1, robust ? robust_options : EmbreeOptions{});
    const HitStream hits = closest(*tracer, rays);
    if (robust) {
      EXPECT_EQ(hits.prim[0], 0u);
      EXPECT_EQ(hits.t[0], 0.f);
    } else {
      EXPECT_EQ(hits.prim[0], HitStream::kNoHit);
    }
    EXPECT_EQ(hits.prim[1], HitStream::kNoHit) << "robust " << robust;
    EXPECT_EQ(hits.prim[2], 0u) << "robust " << robust;
    EXPECT_PRED_FORMAT2(EmbreeDistanceEq, hits.t[2], 2.f);
    EXPECT_EQ(hits.prim[3], 0u) << "robust " << robust;
    EXPECT_PRED_FORMAT2(EmbreeDistanceEq, hits.t[3], 2.f);
    EXPECT_EQ(hits.prim[4], HitStream::kNoHit) << "robust " << robust;
  }
}

TEST_P(EmbreeTracerIsa, BoxFacesAreHitFromOutside) {
  auto tracer = tracer_for(make_box());
  RayStream rays;
  rays.push_back({0.25f, 0.5f, -5}, {0, 0, 1});   // z = -1 face at t = 4
  rays.push_back({0.25f, 0.5f, 5}, {0, 0, -1});   // z = +1 face
  rays.push_back({-3, 0.1f, 0.2f}, {1, 0, 0});    // x = -1 face at t = 2
  rays.push_back({0.1f, 0.2f, 0.3f}, {0, 1, 0});  // from inside: y = +1 face at t = 0.8
  const HitStream hits = closest(*tracer, rays);
  EXPECT_TRUE(hits.prim[0] == 0u || hits.prim[0] == 1u) << hits.prim[0];
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, hits.t[0], 4.f);
  EXPECT_TRUE(hits.prim[1] == 2u || hits.prim[1] == 3u) << hits.prim[1];
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, hits.t[1], 4.f);
  EXPECT_TRUE(hits.prim[2] == 8u || hits.prim[2] == 9u) << hits.prim[2];
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, hits.t[2], 2.f);
  EXPECT_TRUE(hits.prim[3] == 6u || hits.prim[3] == 7u) << hits.prim[3];
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, hits.t[3], 0.8f);
}

TEST_P(EmbreeTracerIsa, OcclusionAgreesWithClosestHitOnRandomRays) {
  auto tracer = tracer_for(make_box());
  const RayStream rays = random_rays_around_box(10000, 7);
  const HitStream hits = closest(*tracer, rays);
  OcclusionStream occluded;
  tracer->trace_any(rays, occluded);
  ASSERT_EQ(occluded.size(), rays.size());
  size_t hit_count = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(occluded[i] != 0, hits.hit(i)) << "ray " << i;
    if (!hits.hit(i)) continue;
    ++hit_count;
    ASSERT_LT(hits.prim[i], 12u);
    ASSERT_GT(hits.t[i], rays.tmin[i]);
    ASSERT_LE(hits.t[i], rays.tmax[i]);
    // The hit point lies on the box surface: one coordinate at +-1, the others inside.
    const Vec3f p = rays.origin(i) + rays.direction(i) * hits.t[i];
    ASSERT_NEAR(max_abs_component(p), 1.f, 1e-5f) << "ray " << i;
  }
  // The mix is what makes the agreement meaningful.
  EXPECT_GT(hit_count, rays.size() / 5);
  EXPECT_LT(hit_count, rays.size() * 4 / 5);
}

TEST_P(EmbreeTracerIsa, TwoThreadsGiveTheSameResultsAsOne) {
  const RayStream rays = random_rays_around_box(10000, 11);
  // A small odd chunk size gives many tasks and a partial last chunk.
  EmbreeOptions small_chunks;
  small_chunks.chunk_rays = 37;
  auto one = tracer_for(make_box(), 1);
  auto two = tracer_for(make_box(), 2, small_chunks);
  const HitStream a = closest(*one, rays), b = closest(*two, rays);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(a.prim[i], b.prim[i]) << "ray " << i;
    ASSERT_EQ(a.t[i], b.t[i]) << "ray " << i;
  }
  OcclusionStream oa, ob;
  one->trace_any(rays, oa);
  two->trace_any(rays, ob);
  EXPECT_EQ(oa, ob);
}

TEST_P(EmbreeTracerIsa, RobustFlagAgreesOnClearHits) {
  EmbreeOptions robust;
  robust.robust = true;
  auto tracer = tracer_for(make_box(), 1, robust);
  auto plain = tracer_for(make_box());
  const RayStream rays = random_rays_around_box(2000, 3);
  const HitStream a = closest(*tracer, rays), b = closest(*plain, rays);
  size_t differing = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    // Edge and corner hits may go to either neighbour; whether a face was hit, and where, must agree.
    differing += a.hit(i) != b.hit(i);
    if (a.hit(i) && b.hit(i)) {
      EXPECT_NEAR(a.t[i], b.t[i], 1e-5f * b.t[i]) << "ray " << i;
    }
  }
  EXPECT_EQ(differing, 0u);
}

TEST_P(EmbreeTracerIsa, SetSceneReplacesTheScene) {
  auto tracer = tracer_for(make_quad());
  RayStream rays;
  rays.push_back({0.5f, -0.5f, 5}, {0, 0, -1});
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, closest(*tracer, rays).t[0], 5.f);
  tracer->set_scene(make_box());
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, closest(*tracer, rays).t[0], 4.f);
  EXPECT_GE(tracer->build_ms(), 0.0);
}

TEST_P(EmbreeTracerIsa, CancelFlagRaisedDuringABuildKeepsThePreviousSceneAndLeavesNoError) {
  // 2M small random triangles: a BVH build of 1.2-1.5 s on one thread of the 2-core development machines, and
  // the flag rises 200 ms after set_scene begins (validation and copying take ~20 ms of that). What the tracer
  // promises, whenever during the call the flag rises: the previous scene stays, no error is left behind, and the
  // next set_scene works. How soon the build stops (Embree's progress monitor; measured 2-30 ms) is printed, not
  // asserted: that would race the clock.
  const TriangleMesh big = testing::random_triangle_soup(8, 2000000, 0.01f);
  auto tracer = tracer_for(make_quad());
  std::atomic<bool> cancel{false};
  tracer->set_cancel_flag(&cancel);
  double latency_ms = 0;
  {
    testing::RaiseAfter raiser(cancel, std::chrono::milliseconds(200));
    tracer->set_scene(big);
    latency_ms = raiser.ms_until(testing::RaiseAfter::Clock::now());
  }
  if (latency_ms < 0) GTEST_SKIP() << "the build ended before the flag rose: this machine is too fast for the test";
  RecordProperty("cancel_latency_ms", std::to_string(latency_ms));
  std::cout << "set_scene returned " << latency_ms << " ms after the flag rose\n";
  cancel.store(false);
  RayStream rays;
  rays.push_back({0.5f, -0.5f, 5}, {0, 0, -1});
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, closest(*tracer, rays).t[0], 5.f);  // still the quad
  tracer->set_scene(make_box());  // the cancelled build left no error behind
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, closest(*tracer, rays).t[0], 4.f);
}

TEST_P(EmbreeTracerIsa, EmptyMeshIsMissedByEveryRay) {
  auto tracer = tracer_for(TriangleMesh{});
  const RayStream rays = random_rays_around_box(100, 5);
  const HitStream hits = closest(*tracer, rays);
  OcclusionStream occluded;
  tracer->trace_any(rays, occluded);
  for (size_t i = 0; i < rays.size(); ++i) {
    EXPECT_EQ(hits.prim[i], HitStream::kNoHit);
    EXPECT_EQ(hits.t[i], rays.tmax[i]);
    EXPECT_EQ(occluded[i], 0);
  }
}

TEST_P(EmbreeTracerIsa, EmptyRayStreamGivesEmptyResults) {
  auto tracer = tracer_for(make_box(), 2);
  HitStream hits;
  hits.resize(3);  // stale contents must go
  const TraceStats stats = tracer->trace_closest(RayStream{}, hits);
  EXPECT_EQ(hits.size(), 0u);
  EXPECT_EQ(stats.rays, 0u);
  OcclusionStream occluded(3, 1);
  EXPECT_EQ(tracer->trace_any(RayStream{}, occluded).rays, 0u);
  EXPECT_TRUE(occluded.empty());
}

TEST_P(EmbreeTracerIsa, StatsCountRaysAndLeaveDacrtCountersAtZero) {
  auto tracer = tracer_for(make_box());
  const RayStream rays = random_rays_around_box(1000, 9);
  HitStream hits;
  const TraceStats stats = tracer->trace_closest(rays, hits);
  EXPECT_EQ(stats.rays, 1000u);
  EXPECT_GE(stats.trace_ms, 0.0);
  EXPECT_EQ(stats.traverse_ms, stats.trace_ms);
  EXPECT_EQ(stats.setup_ms, 0.0);
  EXPECT_EQ(stats.ray_box_tests + stats.ray_triangle_tests + stats.nodes + stats.leaves, 0u);
}

TEST_P(EmbreeTracerIsa, NanRayOriginThrowsRayError) {
  auto tracer = tracer_for(make_quad());
  RayStream rays;
  rays.push_back({0, 0, 2}, {0, 0, -1});
  rays.push_back({std::nanf(""), 0, 2}, {0, 0, -1});
  HitStream hits;
  OcclusionStream occluded;
  EXPECT_THROW(tracer->trace_closest(rays, hits), RayError);
  EXPECT_THROW(tracer->trace_any(rays, occluded), RayError);
}

TEST_P(EmbreeTracerIsa, NanVertexThrowsSceneErrorAndKeepsThePreviousScene) {
  auto tracer = tracer_for(make_quad());
  TriangleMesh bad = make_box();
  bad.positions[5].y = std::nanf("");
  EXPECT_THROW(tracer->set_scene(bad), SceneError);
  RayStream rays;
  rays.push_back({0.5f, -0.5f, 5}, {0, 0, -1});
  EXPECT_PRED_FORMAT2(EmbreeDistanceEq, closest(*tracer, rays).t[0], 5.f);  // still the quad
}

TEST(EmbreeTracer, TracingBeforeSetSceneThrows) {
  EmbreeTracer tracer{TracerOptions{}};
  RayStream rays;
  rays.push_back({0, 0, 2}, {0, 0, -1});
  HitStream hits;
  EXPECT_THROW(tracer.trace_closest(rays, hits), std::logic_error);
}

TEST(EmbreeTracer, BadOptionsThrowInvalidArgument) {
  TracerOptions no_threads;
  no_threads.threads = 0;
  EXPECT_THROW(EmbreeTracer{no_threads}, std::invalid_argument);
  EmbreeOptions no_chunk;
  no_chunk.chunk_rays = 0;
  EXPECT_THROW(EmbreeTracer(TracerOptions{}, no_chunk), std::invalid_argument);
}

TEST(EmbreeTracer, RefusedDeviceConfigThrowsRuntimeError) {
  // Embree cannot parse the thread count, so rtcNewDevice fails: that must be an exception, not an exit.
  EmbreeOptions bad;
  bad.device_config = "threads=several";
  try {
    EmbreeTracer tracer(TracerOptions{}, bad);
    FAIL() << "Embree accepted the config";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("threads=several"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(EveryIsa, EmbreeTracerIsa, ::testing::ValuesIn(kAllCpuIsas), testing::embree_isa_name);

}  // namespace
}  // namespace dacrt
