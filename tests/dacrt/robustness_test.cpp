// The adversarial inputs of DACRT-NOTES §6.5, end to end through make_tracer: axis-aligned geometry with signed-
// zero directions (zero-thickness boxes, §6.1), rays starting on or running along planes, grazing rays, scenes far
// from unit scale, degenerate triangles, bad input and inputs that would make a naive recursion unbounded.
// Everywhere afra and ours must return exactly what the brute-force oracle returns.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "math/affine3.h"
#include "scene/mesh_builders.h"
#include "support/test_scenes.h"

namespace dacrt {
namespace {

using testing::compare_hits;
using testing::HitComparison;
using testing::trace_with;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
const char* const kDacrtMethods[] = {"afra", "ours"};

/// Traces with naive, then checks that afra and ours return exactly the same hits. Returns naive's hits.
HitStream trace_and_compare(const TriangleMesh& mesh, const RayStream& rays) {
  const HitStream expected = trace_with("naive", mesh, rays);
  for (const char* method : kDacrtMethods) {
    const HitComparison c = compare_hits(expected, trace_with(method, mesh, rays));
    EXPECT_EQ(c.mismatches, 0u) << method << " differs from naive on " << c.mismatches << " of " << c.rays
                                << " rays; first: " << c.first_mismatch;
  }
  return expected;
}

std::string describe_ray(const RayStream& rays, size_t i) {
  const Vec3f o = rays.origin(i), d = rays.direction(i);
  char text[256];
  std::snprintf(text, sizeof text, "ray %zu origin (%.9g, %.9g, %.9g) direction (%.9g, %.9g, %.9g)", i, o.x, o.y,
                o.z, d.x, d.y, d.z);
  return text;
}

/// Counts the rays that break an expectation and keeps the first one's description, so that a failure says how
/// many rays and which one in a single message.
class Violations {
 public:
  Violations(const RayStream& rays, const HitStream& hits) : rays_(rays), hits_(hits) {}
  void check(bool ok, size_t i, const std::string& expected) {
    if (ok || count_++ > 0) return;
    first_ = describe_ray(rays_, i) + ": expected " + expected + ", got " +
             (hits_.hit(i) ? "prim " + std::to_string(hits_.prim[i]) + " at t " + std::to_string(hits_.t[i])
                           : std::string("a miss"));
  }
  size_t count() const { return count_; }
  std::string report() const {
    return std::to_string(count_) + " of " + std::to_string(rays_.size()) + " rays; first: " + first_;
  }

 private:
  const RayStream& rays_;
  const HitStream& hits_;
  size_t count_ = 0;
  std::string first_;
};

/// The point with coordinate `a_value` on axis a and (u, v) on the two axes that follow it cyclically.
Vec3f on_axes(int a, float a_value, float u, float v) {
  Vec3f p;
  p[a] = a_value;
  p[(a + 1) % 3] = u;
  p[(a + 2) % 3] = v;
  return p;
}

/// The square [-1, 1]^2 of the plane {axis a = coord}, tiled by `cells` x `cells` quads with shared vertices:
/// vertices where six triangles meet, shared edges along the tile lines and the diagonals, and a bounding box
/// of zero thickness for every node that DACRT makes of it.
TriangleMesh tiled_square(int a, float coord, int cells) {
  TriangleMesh mesh;
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      const float u = -1.f + 2.f * float(i) / float(cells), v = -1.f + 2.f * float(j) / float(cells);
      mesh.positions.push_back(on_axes(a, coord, u, v));
    }
  }
  const auto index = [cells](int i, int j) { return uint32_t(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      mesh.indices.insert(mesh.indices.end(), {index(i, j), index(i + 1, j), index(i + 1, j + 1)});
      mesh.indices.insert(mesh.indices.end(), {index(i, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  }
  return mesh;
}

/// Dyadic grid coordinates -1.5, -1.375, ..., 1.5: they include the square's border, its tile lines (multiples
/// of 0.25 for 8 cells) and points just outside; every one is exact in float.
std::vector<float> grid_coordinates() {
  std::vector<float> c;
  for (int k = -12; k <= 12; ++k) c.push_back(float(k) / 8.f);
  return c;
}

/// +0 or -0 by bit.
float signed_zero(int negative) { return negative ? -0.f : 0.f; }

/// A direction of length `length` along +-axis a whose other two components are +0 or -0 (bits 0 and 1 of
/// `zero_signs`).
Vec3f axis_direction(int a, float signed_length, int zero_signs) {
  return on_axes(a, signed_length, signed_zero(zero_signs & 1), signed_zero(zero_signs & 2));
}

/// Where (u, v) lies relative to the square [-1, 1]^2.
enum class Where { inside, border, outside };
Where square_location(float u, float v) {
  const float m = std::fmax(std::fabs(u), std::fabs(v));
  return m < 1.f ? Where::inside : (m == 1.f ? Where::border : Where::outside);
}

/// Rays along the axis perpendicular to a tiled square in the plane {a = 0.25}, from 1.25 before it, with every
/// sign combination of the zero components and three lengths (t = 1.25 / length, exact). `where` of each ray's
/// (u, v) goes to `locations`.
RayStream axis_rays_at_square(int a, std::vector<Where>& locations, std::vector<float>& expected_t) {
  RayStream rays;
  for (float u : grid_coordinates()) {
    for (float v : grid_coordinates()) {
      for (int zero_signs = 0; zero_signs < 4; ++zero_signs) {
        for (float length : {1.f, 2.f, 0.5f}) {
          for (float sign : {1.f, -1.f}) {
            rays.push_back(on_axes(a, 0.25f - sign * 1.25f, u, v), axis_direction(a, sign * length, zero_signs));
            locations.push_back(square_location(u, v));
            expected_t.push_back(1.25f / length);
          }
        }
      }
    }
  }
  return rays;
}

// Rays along the axis perpendicular to a tiled square, with signed-zero components: the rays through the open
// square hit (also on its inner tile lines and vertices, shared by two to six triangles), at the exact distance;
// the rays outside the closed square miss.
TEST(RobustAxisAligned, SignedZeroDirectionsOnATiledSquare) {
  for (int a = 0; a < 3; ++a) {
    SCOPED_TRACE("axis " + std::to_string(a));
    std::vector<Where> where;
    std::vector<float> expected_t;
    const RayStream rays = axis_rays_at_square(a, where, expected_t);
    const HitStream hits = trace_and_compare(tiled_square(a, 0.25f, 8), rays);
    Violations inside(rays, hits), outside(rays, hits);
    for (size_t i = 0; i < rays.size(); ++i) {
      const std::string expected = "a hit at t " + std::to_string(expected_t[i]);
      if (where[i] == Where::inside) inside.check(hits.hit(i) && hits.t[i] == expected_t[i], i, expected);
      if (where[i] == Where::outside) outside.check(!hits.hit(i), i, "a miss");
    }
    EXPECT_EQ(inside.count(), 0u) << inside.report();
    EXPECT_EQ(outside.count(), 0u) << outside.report();
  }
}

// The closed triangle contains its edges: for these exactly representable rays and vertices the exact answer on
// the square's border is a hit, which Woop et al.'s test gives when the shear of an axis-aligned ray is exactly 0
// (its edge functions are then exactly 0 and accepted).
TEST(RobustAxisAligned, SignedZeroDirectionsOnATiledSquaresBorderHit) {
  for (int a = 0; a < 3; ++a) {
    SCOPED_TRACE("axis " + std::to_string(a));
    std::vector<Where> where;
    std::vector<float> expected_t;
    const RayStream rays = axis_rays_at_square(a, where, expected_t);
    const HitStream hits = trace_and_compare(tiled_square(a, 0.25f, 8), rays);
    Violations border(rays, hits);
    for (size_t i = 0; i < rays.size(); ++i) {
      const std::string expected = "a hit at t " + std::to_string(expected_t[i]);
      if (where[i] == Where::border) border.check(hits.hit(i) && hits.t[i] == expected_t[i], i, expected);
    }
    EXPECT_EQ(border.count(), 0u) << border.report();
  }
}

/// Rays along every axis from outside a closed box [-1, 1]^3 of 2x2 quads per face, 1 before its face.
RayStream axis_rays_at_box(std::vector<Where>& locations) {
  RayStream rays;
  for (int a = 0; a < 3; ++a) {
    for (float u : grid_coordinates()) {
      for (float v : grid_coordinates()) {
        for (int zero_signs = 0; zero_signs < 4; ++zero_signs) {
          for (float sign : {1.f, -1.f}) {
            rays.push_back(on_axes(a, -2.f * sign, u, v), axis_direction(a, sign, zero_signs));
            locations.push_back(square_location(u, v));
          }
        }
      }
    }
  }
  return rays;
}

TEST(RobustAxisAligned, SignedZeroDirectionsOnAClosedBox) {
  std::vector<Where> where;
  const RayStream rays = axis_rays_at_box(where);
  const HitStream hits = trace_and_compare(make_box(BBox3f{{-1, -1, -1}, {1, 1, 1}}, 2), rays);
  Violations inside(rays, hits), outside(rays, hits);
  for (size_t i = 0; i < rays.size(); ++i) {
    if (where[i] == Where::inside) inside.check(hits.hit(i) && hits.t[i] == 1.f, i, "a hit at t 1");
    if (where[i] == Where::outside) outside.check(!hits.hit(i), i, "a miss");
  }
  EXPECT_EQ(inside.count(), 0u) << inside.report();
  EXPECT_EQ(outside.count(), 0u) << outside.report();
}

// Rays exactly along the box's edges lie in a side face's plane (never hit there, determinant 0) and touch the
// face they run into at its rim: the exact answer is a hit at t = 1.
TEST(RobustAxisAligned, SignedZeroDirectionsAlongAClosedBoxsEdgesHit) {
  std::vector<Where> where;
  const RayStream rays = axis_rays_at_box(where);
  const HitStream hits = trace_and_compare(make_box(BBox3f{{-1, -1, -1}, {1, 1, 1}}, 2), rays);
  Violations border(rays, hits);
  for (size_t i = 0; i < rays.size(); ++i) {
    if (where[i] == Where::border) border.check(hits.hit(i) && hits.t[i] == 1.f, i, "a hit at t 1");
  }
  EXPECT_EQ(border.count(), 0u) << border.report();
}

// Origins exactly on the plane of a tiled square, with directions whose largest component is the plane's normal
// axis (so the watertight test's z axis is the normal and every vertex is at depth exactly 0, which makes the 2D
// test exact): the rays in the closed square, border included, hit at t = 0; the others miss.
TEST(RobustOnPlane, RaysStartingOnASquaresPlaneHitAtZero) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> tangent(-0.9f, 0.9f);
  for (int a = 0; a < 3; ++a) {
    SCOPED_TRACE("axis " + std::to_string(a));
    RayStream rays;
    for (float u : grid_coordinates()) {
      for (float v : grid_coordinates()) {
        for (int zero_signs = 0; zero_signs < 4; ++zero_signs) {
          for (float sign : {1.f, -1.f}) {
            rays.push_back(on_axes(a, -0.5f, u, v), axis_direction(a, sign, zero_signs));
            rays.push_back(on_axes(a, -0.5f, u, v), on_axes(a, sign, tangent(rng), tangent(rng)));
          }
        }
      }
    }
    const HitStream hits = trace_and_compare(tiled_square(a, -0.5f, 8), rays);
    Violations v(rays, hits);
    for (size_t i = 0; i < rays.size(); ++i) {
      const Vec3f o = rays.origin(i);
      if (square_location(o[(a + 1) % 3], o[(a + 2) % 3]) == Where::outside) {
        v.check(!hits.hit(i), i, "a miss");
      } else {
        v.check(hits.hit(i) && hits.t[i] == 0.f, i, "a hit at t 0");
      }
    }
    EXPECT_EQ(v.count(), 0u) << v.report();
  }
}

// Origins on the faces of a closed box (grid points, including the faces' edges and the box's corners): along the
// face normal, in or out, the ray hits its own face at t = 0 (exact, as above); into the box at any angle, it hits.
TEST(RobustOnPlane, RaysStartingOnBoxFaces) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> u01(0.f, 1.f), tangent(-1.f, 1.f);
  RayStream rays;
  std::vector<int> kind;  // 0: along the normal (a hit at t = 0 expected), 1: into the box (a hit), 2: anything
  for (int a = 0; a < 3; ++a) {
    for (float side : {-1.f, 1.f}) {
      for (int i = -4; i <= 4; ++i) {
        for (int j = -4; j <= 4; ++j) {
          const float u = float(i) / 4.f, v = float(j) / 4.f;
          const Vec3f o = on_axes(a, side, u, v);
          for (int zero_signs = 0; zero_signs < 4; ++zero_signs) {
            rays.push_back(o, axis_direction(a, -side, zero_signs));  // inward normal
            kind.push_back(0);
            rays.push_back(o, axis_direction(a, side, zero_signs));  // outward normal
            kind.push_back(0);
          }
          // Into the box, the normal component at least 0.05; on a face's edge the tangent component there
          // points back over the face, so that the ray does not leave the box at once.
          const auto inward_tangent = [&](float c) { return std::fabs(c) == 1.f ? -c * u01(rng) : tangent(rng); };
          rays.push_back(o, on_axes(a, -side * (0.05f + u01(rng)), inward_tangent(u), inward_tangent(v)));
          kind.push_back(1);
          rays.push_back(o, on_axes(a, side * (0.05f + u01(rng)), tangent(rng), tangent(rng)));
          kind.push_back(2);
        }
      }
    }
  }
  const HitStream hits = trace_and_compare(make_box(BBox3f{{-1, -1, -1}, {1, 1, 1}}, 2), rays);
  Violations v(rays, hits);
  for (size_t i = 0; i < rays.size(); ++i) {
    if (kind[i] == 0) v.check(hits.hit(i) && hits.t[i] == 0.f, i, "a hit at t 0");
    if (kind[i] == 1) v.check(hits.hit(i), i, "a hit");
  }
  EXPECT_EQ(v.count(), 0u) << v.report();
}

// Rays in the plane of a box face (the face's normal component +0 or -0), from outside the box or from a point of
// the face: they slide along the face (determinant 0, never hit) and touch the perpendicular face they run into
// at its rim, where the exact answer is a hit. DACRT's child boxes here are as thin as the face, so only a
// conservative filter keeps these rays.
TEST(RobustOnPlane, RaysAlongAFacePlaneHitThePerpendicularFaceAtItsRim) {
  RayStream rays;
  std::vector<float> expected_t;
  for (int a = 0; a < 3; ++a) {
    for (float side : {-1.f, 1.f}) {
      for (int b : {(a + 1) % 3, (a + 2) % 3}) {
        const int c = 3 - a - b;
        for (float sign : {1.f, -1.f}) {
          for (int k = -4; k <= 4; ++k) {
            for (float start : {-3.f, -0.5f, 0.f, 0.75f}) {  // along b, relative to the direction's sign
              for (int zero_signs = 0; zero_signs < 4; ++zero_signs) {
                Vec3f o, d;
                o[a] = side;
                o[b] = start * sign;
                o[c] = float(k) / 4.f;
                d[a] = signed_zero(zero_signs & 1);
                d[b] = sign;
                d[c] = signed_zero(zero_signs & 2);
                rays.push_back(o, d);
                // From outside, the face b = -sign is met first; from the face, b = +sign.
                expected_t.push_back(start < -1.f ? -1.f - start : 1.f - start);
              }
            }
          }
        }
      }
    }
  }
  const HitStream hits = trace_and_compare(make_box(BBox3f{{-1, -1, -1}, {1, 1, 1}}, 2), rays);
  Violations v(rays, hits);
  for (size_t i = 0; i < rays.size(); ++i) {
    v.check(hits.hit(i) && hits.t[i] == expected_t[i], i, "a hit at t " + std::to_string(expected_t[i]));
  }
  EXPECT_EQ(v.count(), 0u) << v.report();
}

// Rays lying in the plane of a tiled square (normal component +0 or -0, origin on the plane) never hit it: the
// kernel's rule (kernels_impl.h) is that det == 0, the ray in the triangle's plane, is no hit, as in Woop et al.
TEST(RobustOnPlane, RaysInsideASquaresPlaneNeverHitIt) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> coord(-2.f, 2.f);
  std::normal_distribution<float> normal;
  for (int a = 0; a < 3; ++a) {
    SCOPED_TRACE("axis " + std::to_string(a));
    RayStream rays;
    for (int i = 0; i < 2000; ++i) {
      const Vec3f o = on_axes(a, 0.375f, i % 3 == 0 ? float(i % 17 - 8) / 8.f : coord(rng), coord(rng));
      Vec3f d = on_axes(a, signed_zero(i & 1), normal(rng), normal(rng));
      if (i % 5 == 0) d = on_axes(a, signed_zero(i & 1), 1.f, signed_zero(i & 2));  // also axis-aligned
      rays.push_back(o, d);
    }
    const HitStream hits = trace_and_compare(tiled_square(a, 0.375f, 8), rays);
    Violations v(rays, hits);
    for (size_t i = 0; i < rays.size(); ++i) v.check(!hits.hit(i), i, "a miss");
    EXPECT_EQ(v.count(), 0u) << v.report();
  }
}

// Grazing rays, nearly parallel to a tiled square in the plane y = 0 (slopes down to 1e-7): each hits where it
// crosses the plane when that point is clearly inside the square, and misses when it is clearly outside.
TEST(RobustGrazing, NearlyParallelRaysHitWhereTheyCrossThePlane) {
  const TriangleMesh mesh = tiled_square(1, 0.f, 8);  // axis 1: the plane y = 0, (z, x) in [-1, 1]^2
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> crossing(-2.f, 2.f), lateral(-1.5f, 1.5f);
  RayStream rays;
  for (float slope : {1e-7f, -1e-7f, 3e-7f, -1e-6f, 1e-5f, -1e-3f}) {
    for (float along : {1.f, -1.f}) {
      for (int i = 0; i < 400; ++i) {
        const float ox = -10.f * along, xc = crossing(rng);
        const float oy = -slope * (xc - ox) * along;
        rays.push_back({ox, oy, lateral(rng)}, {along, slope, i % 2 ? 0.f : -0.f});
      }
    }
  }
  // Exactly parallel, just off the plane: never hit.
  for (int i = 0; i < 100; ++i) rays.push_back({-10.f, i % 2 ? 1e-6f : -1e-6f, lateral(rng)}, {1.f, 0.f, 0.f});
  const HitStream hits = trace_and_compare(mesh, rays);
  Violations v(rays, hits);
  size_t checked_hits = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    const double dy = rays.dy[i];
    if (dy == 0.0) {
      v.check(!hits.hit(i), i, "a miss");
      continue;
    }
    // Where the float ray (exactly) crosses y = 0, in double.
    const double t = -double(rays.oy[i]) / dy;
    const double x = double(rays.ox[i]) + t * double(rays.dx[i]), z = rays.oz[i];
    const double margin = 1e-3;
    if (t > 0 && std::fabs(x) < 1 - margin && std::fabs(z) < 1 - margin) {
      v.check(hits.hit(i) && std::fabs(hits.t[i] - t) <= 1e-5 * t, i, "a hit at t " + std::to_string(t));
      ++checked_hits;
    } else if (t <= 0 || std::fabs(x) > 1 + margin || std::fabs(z) > 1 + margin) {
      v.check(!hits.hit(i), i, "a miss");
    }
  }
  EXPECT_EQ(v.count(), 0u) << v.report();
  EXPECT_GT(checked_hits, rays.size() / 10);
}

// From inside a closed box, in random and in axis-aligned directions: every ray hits the box's surface.
TEST(RobustInside, RaysFromInsideAClosedBoxAllHitItsSurface) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<float> inside(-0.999f, 0.999f);
  std::normal_distribution<float> normal;
  RayStream rays;
  for (int i = 0; i < 4000; ++i) {
    const Vec3f o{inside(rng), inside(rng), inside(rng)};
    rays.push_back(o, i % 4 == 0 ? axis_direction(i % 3, i % 8 < 4 ? 1.f : -1.f, (i / 8) % 4)
                                 : Vec3f{normal(rng), normal(rng), normal(rng)});
  }
  const HitStream hits = trace_and_compare(make_box(BBox3f{{-1, -1, -1}, {1, 1, 1}}, 3), rays);
  Violations v(rays, hits);
  for (size_t i = 0; i < rays.size(); ++i) {
    const bool on_surface =
        hits.hit(i) && std::fabs(max_abs_component(rays.origin(i) + rays.direction(i) * hits.t[i]) - 1.f) <= 1e-5f;
    v.check(on_surface, i, "a hit on the box's surface");
  }
  EXPECT_EQ(v.count(), 0u) << v.report();
}

// ---- Scenes far from unit scale -------------------------------------------------------------------------------

struct Placement {
  std::string name;
  Affine3f transform;
};

std::string placement_name(const ::testing::TestParamInfo<Placement>& info) { return info.param.name; }
void PrintTo(const Placement& placement, std::ostream* os) { *os << placement.name; }

/// A ray set made in the scene's own frame, then carried by the placement: origins as points, directions as
/// vectors. Camera rays, random rays and rays leaving the surfaces that the camera rays hit (tiny offsets, which
/// at 1e5 fall below the float spacing: origins on the surface).
RayStream placed_rays(const TriangleMesh& unit_mesh, const Vec3f& eye, const Vec3f& target, const Affine3f& placement) {
  RayStream unit = testing::camera_rays(eye, target, 80, 60);
  const HitStream primary_hits = trace_with("naive", unit_mesh, unit);
  const RayStream secondary = testing::rays_leaving_surfaces(19, unit, primary_hits, unit_mesh);
  const RayStream random = testing::random_rays(29, 3000, BBox3f{{-2, -0.5f, -2}, {2, 2.5f, 2}});
  for (const RayStream* more : {&secondary, &random}) {
    for (size_t i = 0; i < more->size(); ++i) unit.push_back(more->origin(i), more->direction(i));
  }
  RayStream placed;
  for (size_t i = 0; i < unit.size(); ++i) {
    placed.push_back(placement.apply_point(unit.origin(i)), placement.apply_vector(unit.direction(i)));
  }
  return placed;
}

class RobustPlacedScene : public ::testing::TestWithParam<Placement> {};

TEST_P(RobustPlacedScene, ClosedShapesAndOpenRoomEqualNaive) {
  const Affine3f& placement = GetParam().transform;
  struct SceneCase {
    const char* name;
    TriangleMesh mesh;
    Vec3f eye, target;
  };
  const SceneCase scenes[] = {
      {"closed_shapes", testing::closed_shapes_scene(41, 20), {0.3f, 0.4f, 3.5f}, {0.f, 0.f, 0.f}},
      {"open_room", testing::open_room_scene(43), {0.2f, 1.2f, 1.8f}, {-0.3f, 0.6f, -2.f}},
  };
  for (const SceneCase& scene : scenes) {
    SCOPED_TRACE(scene.name);
    const TriangleMesh mesh = transformed(scene.mesh, placement);
    const RayStream rays = placed_rays(scene.mesh, scene.eye, scene.target, placement);
    const HitStream hits = trace_and_compare(mesh, rays);
    size_t hit_count = 0;
    for (size_t i = 0; i < hits.size(); ++i) hit_count += hits.hit(i);
    EXPECT_GT(hit_count, rays.size() / 20) << "too few hits for the comparison to mean much";
  }
}

INSTANTIATE_TEST_SUITE_P(Robust, RobustPlacedScene,
                         ::testing::Values(Placement{"unit", Affine3f::identity()},
                                           Placement{"translated_1e5", Affine3f::translation({1e5f, 1e5f, -1e5f})},
                                           Placement{"scaled_1em4", Affine3f::scaling(1e-4f)},
                                           Placement{"scaled_1e4", Affine3f::scaling(1e4f)}),
                         placement_name);

// ---- Degenerate triangles ------------------------------------------------------------------------------------

/// Triangles of zero area, with exactly representable vertices: all three vertices equal, two equal (in each
/// position), and exactly collinear ones (along an axis, along the diagonal, along a general dyadic direction,
/// with the middle vertex in each position).
TriangleMesh degenerate_triangles() {
  TriangleMesh mesh;
  const Vec3f a{0.5f, -0.25f, 0.125f}, b{-0.75f, 0.5f, 0.25f};
  const Vec3f axis{0.25f, 0.f, 0.f}, diagonal{0.125f, 0.125f, 0.125f}, general{0.25f, 0.5f, -0.375f};
  mesh.add_triangle(a, a, a);
  mesh.add_triangle(b, b, b);
  mesh.add_triangle(a, a, b);
  mesh.add_triangle(a, b, a);
  mesh.add_triangle(b, a, a);
  for (const Vec3f& step : {axis, diagonal, general}) {
    for (const Vec3f& p : {a, b}) {
      const Vec3f q = p + step, r = p + step * 2.f;  // exact: dyadic with few bits
      mesh.add_triangle(p, q, r);
      mesh.add_triangle(q, p, r);
      mesh.add_triangle(p, r, q);
    }
  }
  return mesh;
}

/// Rays aimed at the vertices and along the segments of `mesh`'s triangles from random origins, rays along each
/// segment's own line, and axis-aligned rays through the vertices; tmax alternates between infinity and 10.
RayStream rays_at_triangles(const TriangleMesh& mesh, uint64_t seed, int per_triangle) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::normal_distribution<float> normal;
  RayStream rays;
  auto add = [&](const Vec3f& o, const Vec3f& d) { rays.push_back(o, d, 0.f, rays.size() % 2 ? 10.f : kInf); };
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3f v[3] = {mesh.vertex(t, 0), mesh.vertex(t, 1), mesh.vertex(t, 2)};
    for (int k = 0; k < per_triangle; ++k) {
      const Vec3f e0 = v[k % 3], e1 = v[(k + 1) % 3];
      const Vec3f target = k % 4 == 0 ? e0 : (k % 4 == 1 ? (e0 + e1) * 0.5f : e0 + (e1 - e0) * u(rng));
      const Vec3f o = target + Vec3f{normal(rng), normal(rng), normal(rng)} * 2.f;
      add(o, target - o);
    }
    for (int c = 0; c < 3; ++c) {
      const Vec3f d = v[(c + 1) % 3] - v[c];
      if (d.x != 0.f || d.y != 0.f || d.z != 0.f) {
        add(v[c] - d * 2.f, d);  // along the segment's line, through both vertices
        add(v[c], d);            // starting on a vertex
      }
      for (int a = 0; a < 3; ++a) add(v[c] - axis_direction(a, 1.f, c), axis_direction(a, 1.f, c));
    }
  }
  return rays;
}

/// "point", "two equal" or "collinear": which kind of zero-area triangle `tri` is.
std::string degenerate_kind(const TriangleMesh& mesh, size_t tri) {
  const Vec3f a = mesh.vertex(tri, 0), b = mesh.vertex(tri, 1), c = mesh.vertex(tri, 2);
  if (a == b && b == c) return "point";
  if (a == b || b == c || a == c) return "two equal";
  return "collinear";
}

/// Checks that ray i missed with t exactly its tmax (so never NaN).
void check_untouched_miss(Violations& v, const RayStream& rays, const HitStream& hits, size_t i) {
  v.check(!hits.hit(i) && std::memcmp(&hits.t[i], &rays.tmax[i], sizeof(float)) == 0, i,
          "a miss with t = tmax = " + std::to_string(rays.tmax[i]));
}

// Rays aimed exactly at the vertices and segments of zero-area triangles, along their lines and through their
// vertices along the axes: none hits (triangle_mesh.h: degenerate triangles are allowed, never hit), and each
// miss reports t = tmax, never NaN. Reported per kind of triangle, since only the kernel's det == 0 rule decides.
TEST(RobustDegenerate, ZeroAreaTrianglesAreNeverHitAndGiveNoNaN) {
  const TriangleMesh mesh = degenerate_triangles();
  const RayStream rays = rays_at_triangles(mesh, 37, 40);
  for (const std::string method : {"naive", "afra", "ours"}) {
    SCOPED_TRACE(method);
    const HitStream hits = trace_with(method, mesh, rays);
    Violations nan_t(rays, hits), point(rays, hits), two_equal(rays, hits), collinear(rays, hits);
    for (size_t i = 0; i < rays.size(); ++i) {
      nan_t.check(!std::isnan(hits.t[i]), i, "a t that is not NaN");
      if (!hits.hit(i)) {
        check_untouched_miss(nan_t, rays, hits, i);
        continue;
      }
      const std::string kind = degenerate_kind(mesh, hits.prim[i]);
      (kind == "point" ? point : kind == "two equal" ? two_equal : collinear).check(false, i, "a miss");
    }
    EXPECT_EQ(nan_t.count(), 0u) << nan_t.report();
    EXPECT_EQ(point.count(), 0u) << "hits on triangles with three equal vertices: " << point.report();
    EXPECT_EQ(two_equal.count(), 0u) << "hits on triangles with two equal vertices: " << two_equal.report();
    EXPECT_EQ(collinear.count(), 0u) << "hits on triangles with collinear vertices: " << collinear.report();
  }
}

// Degenerate triangles in front of a real one do not block it: the rays go through them to the wall behind.
TEST(RobustDegenerate, ZeroAreaTrianglesDoNotOccludeWhatIsBehind) {
  const TriangleMesh degenerate = degenerate_triangles();
  TriangleMesh mesh = degenerate;
  TriangleMesh wall = tiled_square(2, -8.f, 1);
  for (Vec3f& p : wall.positions) p = {p.x * 20.f, p.y * 20.f, p.z};  // 40 wide, behind everything
  mesh.append(wall);
  RayStream rays;
  for (size_t t = 0; t < degenerate.triangle_count(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const Vec3f target = degenerate.vertex(t, c);
      for (const Vec3f& o : {Vec3f{0.1f, 0.2f, 4.f}, Vec3f{-1.f, 0.5f, 3.f}, target + Vec3f{0.f, -0.f, 2.f}}) {
        rays.push_back(o, target - o);
      }
    }
  }
  const HitStream hits = trace_and_compare(mesh, rays);
  Violations v(rays, hits);
  for (size_t i = 0; i < rays.size(); ++i) {
    v.check(hits.hit(i) && hits.prim[i] >= degenerate.triangle_count(), i, "a hit on the wall behind");
  }
  EXPECT_EQ(v.count(), 0u) << v.report();
}

// A soup with degenerate triangles interleaved (after every fourth triangle): afra and ours equal naive, nothing
// hits a degenerate triangle and no t is NaN.
TEST(RobustDegenerate, SoupWithDegenerateTrianglesMixedIn) {
  const TriangleMesh soup = testing::random_triangle_soup(31, 3000);
  TriangleMesh mesh, degenerate;
  std::vector<bool> is_degenerate;
  for (size_t t = 0; t < soup.triangle_count(); ++t) {
    mesh.add_triangle(soup.vertex(t, 0), soup.vertex(t, 1), soup.vertex(t, 2));
    is_degenerate.push_back(false);
    if (t % 4 != 3) continue;
    const Vec3f p = soup.vertex(t, t % 3);
    // A point, two equal vertices, or three on a line parallel to x (y and z identical, so exactly collinear).
    const Vec3f q = t % 12 == 3 ? p : Vec3f{p.x + 0.03f, p.y, p.z};
    const Vec3f r = t % 12 == 11 ? Vec3f{p.x - 0.05f, p.y, p.z} : q;
    mesh.add_triangle(p, q, r);
    degenerate.add_triangle(p, q, r);
    is_degenerate.push_back(true);
  }
  RayStream rays = testing::random_rays(47, 8000, BBox3f{{-1.2f, -1.2f, -1.2f}, {1.2f, 1.2f, 1.2f}});
  const RayStream aimed = rays_at_triangles(degenerate, 53, 8);
  for (size_t i = 0; i < aimed.size(); ++i) rays.push_back(aimed.origin(i), aimed.direction(i), 0.f, aimed.tmax[i]);
  const HitStream hits = trace_and_compare(mesh, rays);
  Violations nan_t(rays, hits), point_or_two_equal(rays, hits), collinear(rays, hits);
  size_t hit_count = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    nan_t.check(!std::isnan(hits.t[i]), i, "a t that is not NaN");
    if (!hits.hit(i)) continue;
    ++hit_count;
    if (!is_degenerate[hits.prim[i]]) continue;
    Violations& kind = degenerate_kind(mesh, hits.prim[i]) == "collinear" ? collinear : point_or_two_equal;
    kind.check(false, i, "no hit on a degenerate triangle");
  }
  EXPECT_EQ(nan_t.count(), 0u) << nan_t.report();
  EXPECT_EQ(point_or_two_equal.count(), 0u) << point_or_two_equal.report();
  EXPECT_EQ(collinear.count(), 0u) << "hits on collinear triangles: " << collinear.report();
  EXPECT_GT(hit_count, rays.size() / 10);
}

// ---- Bad input -----------------------------------------------------------------------------------------------

TEST(RobustInput, NonFiniteSceneCoordinatesThrowSceneError) {
  for (const std::string& method : tracer_names()) {
    for (float bad : {kNaN, kInf, -kInf}) {
      for (int axis = 0; axis < 3; ++axis) {
        TriangleMesh mesh = tiled_square(2, 0.f, 2);
        mesh.positions[4][axis] = bad;
        auto tracer = make_tracer(method);
        EXPECT_THROW(tracer->set_scene(mesh), SceneError) << method << ", value " << bad << " on axis " << axis;
      }
    }
  }
}

TEST(RobustInput, BadRaysThrowRayErrorNamingTheRay) {
  struct BadRay {
    const char* what;
    Vec3f origin, direction;
    float tmin;
  };
  const BadRay bad_rays[] = {
      {"NaN origin", {kNaN, 0.f, 2.f}, {0.f, 0.f, -1.f}, 0.f},
      {"infinite origin", {0.f, kInf, 2.f}, {0.f, 0.f, -1.f}, 0.f},
      {"zero direction", {0.f, 0.f, 2.f}, {0.f, 0.f, 0.f}, 0.f},
      {"negative zero direction", {0.f, 0.f, 2.f}, {-0.f, 0.f, -0.f}, 0.f},
      {"negative tmin", {0.f, 0.f, 2.f}, {0.f, 0.f, -1.f}, -1e-3f},
  };
  for (const std::string& method : tracer_names()) {
    auto tracer = make_tracer(method);
    tracer->set_scene(tiled_square(2, 0.f, 2));
    for (const BadRay& bad : bad_rays) {
      SCOPED_TRACE(method + ", " + bad.what);
      RayStream rays;
      for (int i = 0; i < 12; ++i) rays.push_back({0.1f * float(i) - 0.5f, 0.25f, 2.f}, {0.f, 0.f, -1.f});
      rays.set(7, bad.origin, bad.direction, bad.tmin, kInf);
      for (bool any : {false, true}) {
        try {
          HitStream hits;
          OcclusionStream occluded;
          if (any) tracer->trace_any(rays, occluded); else tracer->trace_closest(rays, hits);
          ADD_FAILURE() << (any ? "trace_any" : "trace_closest") << " accepted the bad ray";
        } catch (const RayError& e) {
          EXPECT_NE(std::string(e.what()).find("ray 7"), std::string::npos) << e.what();
        }
      }
    }
  }
}

// ---- Bounded recursion ---------------------------------------------------------------------------------------

struct DepthCase {
  std::string name;
  TriangleMesh mesh;
  RayStream rays;
};

/// Triangles of random shapes whose bounds are all centred exactly on the origin: for each axis one vertex sits
/// at -e and one at +e, the third in between, so (lo + hi) / 2 is exactly 0 and binning cannot separate them.
DepthCase all_centroids_equal() {
  std::mt19937_64 rng(59);
  std::uniform_real_distribution<float> extent(0.05f, 1.f), between(-1.f, 1.f);
  DepthCase c{"all_centroids_equal", {}, {}};
  for (int i = 0; i < 3000; ++i) {
    const float a = extent(rng), b = extent(rng), e = extent(rng);
    c.mesh.add_triangle({-a, between(rng) * b, -e}, {a, -b, between(rng) * e}, {between(rng) * a, b, e});
  }
  c.rays = testing::random_rays(61, 4096, BBox3f{{-1.5f, -1.5f, -1.5f}, {1.5f, 1.5f, 1.5f}});
  return c;
}

/// 5,000 copies of one triangle (the same three vertices): every ray that hits it ties on all of them.
DepthCase duplicated_triangle() {
  DepthCase c{"duplicated_triangle", {}, {}};
  c.mesh.positions = {{-1.f, -1.f, 0.2f}, {1.f, -0.5f, -0.1f}, {0.f, 1.f, 0.f}};
  for (int i = 0; i < 5000; ++i) c.mesh.indices.insert(c.mesh.indices.end(), {0u, 1u, 2u});
  c.rays = testing::camera_rays({0.f, 0.f, 3.f}, {0.f, 0.f, 0.f}, 64, 64);
  return c;
}

/// One triangle spanning [-50, 50]^2 among 10,000 tiny ones: its bounds swallow every split's box.
DepthCase huge_among_tiny() {
  DepthCase c{"huge_among_tiny", {}, {}};
  const TriangleMesh tiny = testing::random_triangle_soup(67, 10000, 0.002f);
  for (size_t t = 0; t < tiny.triangle_count(); ++t) {
    if (t == 5000) c.mesh.add_triangle({-50.f, -50.f, 0.1f}, {50.f, -50.f, 0.3f}, {0.f, 60.f, -0.2f});
    c.mesh.add_triangle(tiny.vertex(t, 0), tiny.vertex(t, 1), tiny.vertex(t, 2));
  }
  c.rays = testing::random_rays(71, 4096, BBox3f{{-1.f, -1.f, -1.f}, {1.f, 1.f, 1.f}});
  return c;
}

/// 120 copies of one triangle perpendicular to x, at x = 2^-i: the centroids differ only in x, and each binning
/// step over their range separates only the few largest (16 bins span 4 powers of two), so without the median
/// fallback the recursion would be about a quarter as deep as the triangle count.
DepthCase exponential_centroids() {
  DepthCase c{"exponential_centroids", {}, {}};
  std::mt19937_64 rng(73);
  std::uniform_real_distribution<float> jitter(-0.05f, 0.05f), lateral(-0.2f, 0.2f);
  for (int i = 0; i < 120; ++i) {
    const float x = std::ldexp(1.f, -i);
    c.mesh.add_triangle({x, -0.3f, -0.3f}, {x, 0.3f, -0.1f}, {x, 0.f, 0.3f});
  }
  for (int i = 0; i < 4096; ++i) {
    const float along = i % 2 ? 1.f : -1.f;  // from below x = 0 towards +x, and from x = 2 towards -x
    const Vec3f o{along > 0 ? -1.f : 2.f, lateral(rng), lateral(rng)};
    c.rays.push_back(o, {along, 0.01f * jitter(rng), 0.01f * jitter(rng)});
  }
  return c;
}

TEST(RobustDepth, RecursionDepthIsBoundedAndHitsEqualNaive) {
  const DepthCase cases[] = {all_centroids_equal(), duplicated_triangle(), huge_among_tiny(), exponential_centroids()};
  for (const DepthCase& c : cases) {
    const HitStream expected = trace_with("naive", c.mesh, c.rays);
    size_t hit_count = 0;
    for (size_t i = 0; i < expected.size(); ++i) hit_count += expected.hit(i);
    EXPECT_GT(hit_count, c.rays.size() / 10) << c.name << ": too few hits to exercise the recursion";
    const double triangles = double(c.mesh.triangle_count());
    for (int median_split_depth : {DacrtConfig{}.median_split_depth, 4}) {
      for (const char* method : kDacrtMethods) {
        SCOPED_TRACE(c.name + ", " + method + ", median_split_depth " + std::to_string(median_split_depth));
        TracerOptions options;
        options.dacrt.median_split_depth = median_split_depth;
        TraceStats stats;
        const HitStream hits = trace_with(method, c.mesh, c.rays, options, false, &stats);
        const HitComparison cmp = compare_hits(expected, hits);
        EXPECT_EQ(cmp.mismatches, 0u) << cmp.first_mismatch;
        const double bound = median_split_depth + std::ceil(std::log2(triangles)) + 2;
        EXPECT_LE(double(stats.max_depth), bound);
        EXPECT_GT(stats.nodes, 1u) << "the recursion never split";
      }
    }
  }
}

// ---- Trivial sizes -------------------------------------------------------------------------------------------

TEST(RobustTrivial, EmptyRayStream) {
  for (const std::string& method : tracer_names()) {
    auto tracer = make_tracer(method);
    tracer->set_scene(tiled_square(1, 0.f, 2));
    const RayStream rays;
    HitStream hits;
    hits.resize(5);  // stale content must go
    OcclusionStream occluded(5, 1);
    EXPECT_NO_THROW(tracer->trace_closest(rays, hits)) << method;
    EXPECT_EQ(hits.size(), 0u) << method;
    EXPECT_NO_THROW(tracer->trace_any(rays, occluded)) << method;
    EXPECT_EQ(occluded.size(), 0u) << method;
  }
}

TEST(RobustTrivial, EmptySceneMissesEverything) {
  const RayStream rays = testing::random_rays(79, 100, BBox3f{{-1, -1, -1}, {1, 1, 1}});
  for (const std::string& method : tracer_names()) {
    SCOPED_TRACE(method);
    auto tracer = make_tracer(method);
    tracer->set_scene(TriangleMesh{});
    HitStream hits;
    tracer->trace_closest(rays, hits);
    ASSERT_EQ(hits.size(), rays.size());
    Violations v(rays, hits);
    for (size_t i = 0; i < rays.size(); ++i) check_untouched_miss(v, rays, hits, i);
    EXPECT_EQ(v.count(), 0u) << v.report();
    OcclusionStream occluded;
    tracer->trace_any(rays, occluded);
    ASSERT_EQ(occluded.size(), rays.size());
    for (size_t i = 0; i < rays.size(); ++i) EXPECT_EQ(occluded[i], 0) << describe_ray(rays, i);
  }
}

// One triangle, (0,0,0), (1,0,0), (0,1,0) in z = 0, and rays along -z over a dyadic grid: the points inside the
// triangle hit at t = 2, those outside the closed triangle miss (its border: the border tests above). Enough rays
// that ours samples.
TEST(RobustTrivial, SingleTriangle) {
  TriangleMesh mesh;
  mesh.add_triangle({0.f, 0.f, 0.f}, {1.f, 0.f, 0.f}, {0.f, 1.f, 0.f});
  RayStream rays;
  for (int i = -8; i <= 40; ++i) {
    for (int j = -8; j <= 40; ++j) rays.push_back({float(i) / 32.f, float(j) / 32.f, 2.f}, {0.f, -0.f, -1.f});
  }
  const HitStream hits = trace_and_compare(mesh, rays);
  Violations v(rays, hits);
  for (size_t i = 0; i < rays.size(); ++i) {
    const float x = rays.ox[i], y = rays.oy[i];  // x + y is exact for these dyadic points
    if (x > 0.f && y > 0.f && x + y < 1.f) v.check(hits.hit(i) && hits.t[i] == 2.f, i, "a hit at t 2");
    if (x < 0.f || y < 0.f || x + y > 1.f) v.check(!hits.hit(i), i, "a miss");
  }
  EXPECT_EQ(v.count(), 0u) << v.report();
}

}  // namespace
}  // namespace dacrt
