// Watertightness of the whole pipeline (DACRT-NOTES §6.1, §6.3, §6.5): rays aimed exactly at the shared vertices
// and edges of closed meshes must hit, both with the brute-force oracle and through DACRT's conservative box
// filter, and afra/ours must return exactly the oracle's hits. Woop, Benthin and Wald (JCGT 2013) make the
// triangle test watertight along shared edges; the filter must not cull the rays that test would accept.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "math/affine3.h"
#include "scene/mesh_builders.h"
#include "support/test_scenes.h"

namespace dacrt {
namespace {

using testing::compare_hits;
using testing::HitComparison;

constexpr float kInf = std::numeric_limits<float>::infinity();
const char* const kDacrtMethods[] = {"afra", "ours"};

/// The scales at which every property must hold: DACRT-NOTES §6.4 reports artifacts that appear only once a scene
/// is far from the origin or far from unit size.
struct Placement {
  std::string name;
  Affine3f transform;
};

std::vector<Placement> placements() {
  return {{"unit", Affine3f::identity()},
          {"translated_1e5", Affine3f::translation({1e5f, -1e5f, 1e5f})},
          {"scaled_1em4", Affine3f::scaling(1e-4f)},
          {"scaled_1e4", Affine3f::scaling(1e4f)}};
}

std::string placement_name(const ::testing::TestParamInfo<Placement>& info) { return info.param.name; }
void PrintTo(const Placement& placement, std::ostream* os) { *os << placement.name; }

/// Every undirected edge of an indexed mesh, once.
std::vector<std::pair<uint32_t, uint32_t>> unique_edges(const TriangleMesh& mesh) {
  std::set<std::pair<uint32_t, uint32_t>> edges;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = mesh.indices[3 * t + c], b = mesh.indices[3 * t + (c + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  }
  return {edges.begin(), edges.end()};
}

/// The points rays aim at, computed in float from the (already placed) vertices: every vertex, every edge
/// midpoint and `random_per_edge` points at random parameters along each edge.
std::vector<Vec3f> targets_on_vertices_and_edges(const TriangleMesh& mesh, int random_per_edge, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::vector<Vec3f> targets(mesh.positions.begin(), mesh.positions.end());
  for (const auto& [i, j] : unique_edges(mesh)) {
    const Vec3f a = mesh.positions[i], b = mesh.positions[j];
    targets.push_back((a + b) * 0.5f);
    for (int k = 0; k < random_per_edge; ++k) targets.push_back(a + (b - a) * u(rng));
  }
  return targets;
}

/// A closed, convex (up to tessellation) mesh with a point well inside it.
struct ClosedMesh {
  std::string name;
  TriangleMesh mesh;
  Vec3f center;
  float radius;  ///< distance from center to the nearest surface point, roughly
};

std::vector<ClosedMesh> closed_meshes() {
  const Vec3f c{0.25f, -0.5f, 0.125f};
  return {
      {"icosphere", make_icosphere(c, 1.f, 3), c, 1.f},
      // A cube of 2x2 quads per face: vertices where four triangles of one face meet, and corners of three faces.
      {"box_2x2", make_box(BBox3f{c - Vec3f{1, 1, 1}, c + Vec3f{1, 1, 1}}, 2), c, 1.f},
      {"box_5x5_flat", make_box(BBox3f{c - Vec3f{1.f, 0.5f, 1.5f}, c + Vec3f{1.f, 0.5f, 1.5f}}, 5), c, 0.5f},
      // Poles on +-y: a fan of 16 triangles around each pole vertex.
      {"uv_sphere", make_uv_sphere(c, 1.f, 12, 16), c, 1.f},
  };
}

/// Traces with naive, then checks that afra and ours return exactly the same hits. Returns naive's hits.
HitStream trace_and_compare(const TriangleMesh& mesh, const RayStream& rays) {
  const HitStream expected = testing::trace_with("naive", mesh, rays);
  for (const char* method : kDacrtMethods) {
    const HitComparison c = compare_hits(expected, testing::trace_with(method, mesh, rays));
    EXPECT_EQ(c.mismatches, 0u) << method << " differs from naive on " << c.mismatches << " of " << c.rays
                                << " rays; first: " << c.first_mismatch;
  }
  return expected;
}

/// Every ray must hit, at t within `tolerance` of 1 (each ray's direction is target - origin, and the first
/// surface point along it is the target, up to the tessellation's departure from convexity).
void expect_all_hit_near_target(const RayStream& rays, const HitStream& hits, float tolerance, const char* what) {
  size_t misses = 0, far = 0;
  std::string first;
  for (size_t i = 0; i < rays.size(); ++i) {
    const bool miss = !hits.hit(i);
    const bool off = !miss && !(std::fabs(hits.t[i] - 1.f) <= tolerance);
    if (!miss && !off) continue;
    misses += miss;
    far += off;
    if (first.empty()) {
      const Vec3f o = rays.origin(i), d = rays.direction(i);
      first = "ray " + std::to_string(i) + " origin (" + std::to_string(o.x) + ", " + std::to_string(o.y) + ", " +
              std::to_string(o.z) + ") direction (" + std::to_string(d.x) + ", " + std::to_string(d.y) + ", " +
              std::to_string(d.z) + ") t " + std::to_string(hits.t[i]);
    }
  }
  EXPECT_EQ(misses, 0u) << what << ": " << misses << " of " << rays.size() << " rays pass through; first: " << first;
  EXPECT_EQ(far, 0u) << what << ": " << far << " rays hit far from their target; first: " << first;
}

/// Shadow rays see the same watertightness: every ray is occluded, for naive and both DACRT methods.
void expect_all_occluded(const TriangleMesh& mesh, const RayStream& rays) {
  for (const char* method : {"naive", "afra", "ours"}) {
    auto tracer = make_tracer(method);
    tracer->set_scene(mesh);
    OcclusionStream occluded;
    tracer->trace_any(rays, occluded);
    ASSERT_EQ(occluded.size(), rays.size()) << method;
    const size_t open = size_t(std::count(occluded.begin(), occluded.end(), 0));
    EXPECT_EQ(open, 0u) << method << ": " << open << " of " << rays.size() << " shadow rays pass through";
  }
}

class WatertightClosedMesh : public ::testing::TestWithParam<Placement> {};

// From points inside, aimed at every vertex and at points on every edge: no ray may leave the mesh unhit.
TEST_P(WatertightClosedMesh, RaysFromInsideThroughVerticesAndEdgesAllHit) {
  const Affine3f& placement = GetParam().transform;
  std::mt19937_64 rng(17);
  std::normal_distribution<float> normal;
  for (const ClosedMesh& shape : closed_meshes()) {
    SCOPED_TRACE(shape.name);
    const TriangleMesh mesh = transformed(shape.mesh, placement);
    const std::vector<Vec3f> targets = targets_on_vertices_and_edges(mesh, 2, 5);
    // The centre and three points off it (at most 0.3 of the inner radius), so that rays reach vertices and
    // edges from several angles, not only radially.
    std::vector<Vec3f> origins = {placement.apply_point(shape.center)};
    for (int k = 0; k < 3; ++k) {
      const Vec3f g{normal(rng), normal(rng), normal(rng)};
      origins.push_back(placement.apply_point(shape.center + normalize(g) * (0.3f * shape.radius)));
    }
    RayStream rays;
    for (const Vec3f& o : origins) {
      for (const Vec3f& p : targets) rays.push_back(o, p - o, 0.f, kInf);
    }
    const HitStream hits = trace_and_compare(mesh, rays);
    expect_all_hit_near_target(rays, hits, 0.05f, "rays from inside");
    expect_all_occluded(mesh, rays);
  }
}

// From outside, along the line from far beyond each vertex/edge point through it towards the centre: the ray
// enters the mesh at that point, so it must hit there.
TEST_P(WatertightClosedMesh, RaysFromOutsideThroughVerticesAndEdgesAllHit) {
  const Affine3f& placement = GetParam().transform;
  for (const ClosedMesh& shape : closed_meshes()) {
    SCOPED_TRACE(shape.name);
    const TriangleMesh mesh = transformed(shape.mesh, placement);
    const Vec3f c = placement.apply_point(shape.center);
    RayStream rays;
    for (const Vec3f& p : targets_on_vertices_and_edges(mesh, 2, 9)) {
      for (float beyond : {2.5f, 7.f}) {
        const Vec3f o = c + (p - c) * beyond;
        rays.push_back(o, p - o, 0.f, kInf);
      }
    }
    const HitStream hits = trace_and_compare(mesh, rays);
    expect_all_hit_near_target(rays, hits, 0.05f, "rays from outside");
  }
}

INSTANTIATE_TEST_SUITE_P(Watertight, WatertightClosedMesh, ::testing::ValuesIn(placements()), placement_name);

/// A fan of `spokes` triangles around the vertex `hub` (index 0); the rim lies `rim_drop` below the hub plane, so
/// rim_drop = 0 gives a flat disc and rim_drop > 0 a cone with its apex at the hub.
TriangleMesh make_fan(int spokes, float rim_drop) {
  TriangleMesh mesh;
  mesh.positions.push_back({0.f, 0.f, 0.f});
  for (int s = 0; s < spokes; ++s) {
    const float phi = 2.f * 3.14159265f * float(s) / float(spokes);
    mesh.positions.push_back({std::cos(phi), std::sin(phi), -rim_drop});
  }
  for (int s = 0; s < spokes; ++s) {
    mesh.indices.insert(mesh.indices.end(), {0u, uint32_t(1 + s), uint32_t(1 + (s + 1) % spokes)});
  }
  return mesh;
}

class WatertightFan : public ::testing::TestWithParam<Placement> {};

// Rays from above and below, aimed exactly at the hub shared by every triangle of the fan, or at points on the
// spokes (edges shared by two fan triangles): each must hit the fan at its target.
TEST_P(WatertightFan, RaysThroughTheSharedVertexAndSpokesAllHit) {
  const Affine3f& placement = GetParam().transform;
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (float rim_drop : {0.f, 0.3f}) {
    for (int spokes : {3, 7, 32}) {
      SCOPED_TRACE("rim_drop " + std::to_string(rim_drop) + ", spokes " + std::to_string(spokes));
      const TriangleMesh mesh = transformed(make_fan(spokes, rim_drop), placement);
      const Vec3f hub = mesh.positions[0];
      std::vector<Vec3f> targets(64, hub);
      for (int s = 1; s <= spokes; ++s) {
        for (int k = 0; k < 4; ++k) targets.push_back(hub + (mesh.positions[s] - hub) * (0.02f + 0.5f * u(rng)));
      }
      RayStream rays;
      for (const Vec3f& p : targets) {
        // Elevations of 40..80 degrees above or below the hub's plane, steeper than any flank of the cone (for
        // rim_drop 0.3 the steepest is a 3-spoke face: slope 0.3 / cos(60 deg) = 0.6, 31 degrees), so that the
        // hub is never on the silhouette and the first surface met is the target.
        const float elevation = (40.f + 40.f * u(rng)) * 3.14159265f / 180.f, azimuth = 6.2831853f * u(rng);
        const float side = u(rng) < 0.5f ? 1.f : -1.f, distance = 0.5f + 3.f * u(rng);
        const Vec3f offset{std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                           side * std::sin(elevation)};
        const Vec3f o = placement.apply_point(offset * distance) + (p - hub);
        rays.push_back(o, p - o, 0.f, kInf);
      }
      const HitStream hits = trace_and_compare(mesh, rays);
      expect_all_hit_near_target(rays, hits, 0.05f, "rays at the fan");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Watertight, WatertightFan, ::testing::ValuesIn(placements()), placement_name);

}  // namespace
}  // namespace dacrt
