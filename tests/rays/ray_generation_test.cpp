// Camera rays (count, order, field of view, determinism) and secondary rays (mirror law, origin offsets at
// several scene scales, the cosine distribution of diffuse bounces).

#include "rays/ray_generation.h"

#include "trace/tracer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <ostream>
#include <random>
#include <vector>

namespace dacrt {
namespace {

struct DVec {
  double x, y, z;
};
DVec to_d(const Vec3f& v) { return {v.x, v.y, v.z}; }
DVec sub(const DVec& a, const DVec& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double ddot(const DVec& a, const DVec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
DVec dcross(const DVec& a, const DVec& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// The camera basis as make_primary_rays documents it: forward, right = forward x up, true up.
struct Basis {
  Vec3f forward, right, up;
};
Basis camera_basis(const CameraPose& c) {
  const Vec3f f = normalize(c.target - c.eye);
  const Vec3f r = normalize(cross(f, c.up));
  return {f, r, cross(r, f)};
}

bool same_stream(const RayStream& a, const RayStream& b) {
  return a.ox == b.ox && a.oy == b.oy && a.oz == b.oz && a.dx == b.dx && a.dy == b.dy && a.dz == b.dz &&
         a.tmin == b.tmin && a.tmax == b.tmax;
}

const CameraPose kTiltedCamera{{3.f, 2.f, 5.f}, {-1.f, 0.5f, 2.f}, {0.f, 1.f, 0.f}, 60.f};

TEST(PrimaryRays, CountOriginsAndSegments) {
  const RayStream rays = make_primary_rays(kTiltedCamera, 7, 5, 3, 1);
  ASSERT_EQ(rays.size(), 7u * 5u * 3u);
  EXPECT_NO_THROW(validate_rays(rays));
  for (size_t i = 0; i < rays.size(); ++i) {
    EXPECT_EQ(rays.origin(i), kTiltedCamera.eye);
    EXPECT_EQ(rays.tmin[i], 0.f);
    EXPECT_EQ(rays.tmax[i], std::numeric_limits<float>::infinity());
  }
}

// Each ray, projected back onto the screen, lands inside its own pixel: this checks the pixel-major, scanline
// order, that the jitter stays in the pixel, and with it that every direction lies inside the field of view.
TEST(PrimaryRays, UnitDirectionsLandInTheirPixelInsideTheFieldOfView) {
  const int width = 48, height = 20, spp = 4;
  const RayStream rays = make_primary_rays(kTiltedCamera, width, height, spp, 7);
  const Basis b = camera_basis(kTiltedCamera);
  const double half_h = std::tan(kTiltedCamera.vertical_fov_degrees * std::numbers::pi / 360.0);
  const double half_w = half_h * width / height;
  for (size_t i = 0; i < rays.size(); ++i) {
    const Vec3f d = rays.direction(i);
    ASSERT_NEAR(length(d), 1.f, 1e-6f);
    const double z = dot(d, b.forward);
    ASSERT_GT(z, 0.0);
    const double sx = dot(d, b.right) / z / half_w, sy = dot(d, b.up) / z / half_h;
    ASSERT_LE(std::fabs(sx), 1.0 + 1e-5) << "ray " << i << " outside the horizontal field of view";
    ASSERT_LE(std::fabs(sy), 1.0 + 1e-5) << "ray " << i << " outside the vertical field of view";
    const size_t pixel = i / spp;
    const double px = (sx + 1.0) * 0.5 * width, py = (1.0 - sy) * 0.5 * height;
    const double x = double(pixel % width), y = double(pixel / width);
    ASSERT_GE(px, x - 1e-3) << "ray " << i;
    ASSERT_LE(px, x + 1 + 1e-3) << "ray " << i;
    ASSERT_GE(py, y - 1e-3) << "ray " << i;
    ASSERT_LE(py, y + 1 + 1e-3) << "ray " << i;
  }
}

TEST(PrimaryRays, CenterPixelLooksAtTheTarget) {
  const int size = 101, spp = 8;  // odd, so one pixel straddles the optical axis
  const RayStream rays = make_primary_rays(kTiltedCamera, size, size, spp, 3);
  const Vec3f to_target = normalize(kTiltedCamera.target - kTiltedCamera.eye);
  const double half_h = std::tan(kTiltedCamera.vertical_fov_degrees * std::numbers::pi / 360.0);
  const double pixel_half_diagonal = std::atan(std::sqrt(2.0) * half_h / size);
  const size_t first = (size_t(size / 2) * size + size / 2) * spp;
  for (size_t i = first; i < first + spp; ++i) {
    const double angle = std::acos(std::fmin(1.0, dot(rays.direction(i), to_target)));
    EXPECT_LE(angle, pixel_half_diagonal * 1.001) << "sample " << i - first;
  }
  // The top-left pixel looks up and to the left.
  const Basis b = camera_basis(kTiltedCamera);
  EXPECT_GT(dot(rays.direction(0), b.up), 0.f);
  EXPECT_LT(dot(rays.direction(0), b.right), 0.f);
}

TEST(PrimaryRays, JitterCoversThePixel) {
  // One pixel, many samples: screen positions are uniform over [-1, 1]^2 (mean 0, extremes near the edges).
  const CameraPose camera{{0.f, 0.f, 0.f}, {0.f, 0.f, -1.f}, {0.f, 1.f, 0.f}, 90.f};
  const RayStream rays = make_primary_rays(camera, 1, 1, 4096, 11);
  double sum_x = 0, min_x = 2, max_x = -2;
  for (size_t i = 0; i < rays.size(); ++i) {
    const double sx = rays.dx[i] / -rays.dz[i];  // tan(45 deg) = 1, so this is the screen coordinate
    sum_x += sx;
    min_x = std::fmin(min_x, sx);
    max_x = std::fmax(max_x, sx);
  }
  // Uniform on [-1, 1]: standard deviation 1/sqrt(3), so 5 sigma of the mean of 4096 is 0.045.
  EXPECT_NEAR(sum_x / rays.size(), 0.0, 0.045);
  EXPECT_LT(min_x, -0.99);
  EXPECT_GT(max_x, 0.99);
}

TEST(PrimaryRays, DeterministicPerSeed) {
  const RayStream a = make_primary_rays(kTiltedCamera, 64, 64, 2, 42);
  const RayStream b = make_primary_rays(kTiltedCamera, 64, 64, 2, 42);
  const RayStream c = make_primary_rays(kTiltedCamera, 64, 64, 2, 43);
  EXPECT_TRUE(same_stream(a, b));
  size_t differing = 0;
  for (size_t i = 0; i < a.size(); ++i) differing += a.direction(i) == c.direction(i) ? 0 : 1;
  EXPECT_GT(differing, a.size() * 99 / 100);
}

TEST(PrimaryRays, RefusesBadInput) {
  EXPECT_THROW(make_primary_rays(kTiltedCamera, 0, 4, 1, 0), std::invalid_argument);
  EXPECT_THROW(make_primary_rays(kTiltedCamera, 4, 4, 0, 0), std::invalid_argument);
  EXPECT_THROW(make_primary_rays(kTiltedCamera, 65536, 65536, 2, 0), std::invalid_argument);
  CameraPose c = kTiltedCamera;
  c.target = c.eye;
  EXPECT_THROW(make_primary_rays(c, 4, 4, 1, 0), std::invalid_argument);
  c = kTiltedCamera;
  c.up = c.target - c.eye;
  EXPECT_THROW(make_primary_rays(c, 4, 4, 1, 0), std::invalid_argument);
  c = kTiltedCamera;
  c.vertical_fov_degrees = 180.f;
  EXPECT_THROW(make_primary_rays(c, 4, 4, 1, 0), std::invalid_argument);
  c.vertical_fov_degrees = 0.f;
  EXPECT_THROW(make_primary_rays(c, 4, 4, 1, 0), std::invalid_argument);
}

/// One tilted triangle at `center`, edges of length ~`scale`, and `count` rays from both sides at points
/// inside it, with hits (t from a double-precision plane intersection, rounded to float as a tracer's would be).
struct TriangleScene {
  TriangleMesh mesh;
  RayStream rays;
  HitStream hits;
  DVec a, normal;  // the triangle's plane, in double
};

TriangleScene make_triangle_scene(const Vec3f& center, float scale, float eye_distance, size_t count,
                                  uint32_t seed) {
  TriangleScene s;
  const Vec3f a = center + Vec3f{-0.6f, -0.5f, 0.3f} * scale;
  const Vec3f b = center + Vec3f{0.7f, -0.2f, -0.4f} * scale;
  const Vec3f c = center + Vec3f{-0.1f, 0.8f, 0.2f} * scale;
  s.mesh.add_triangle(a, b, c);
  s.a = to_d(a);
  s.normal = dcross(sub(to_d(b), s.a), sub(to_d(c), s.a));
  const double len = std::sqrt(ddot(s.normal, s.normal));
  s.normal = {s.normal.x / len, s.normal.y / len, s.normal.z / len};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (size_t i = 0; i < count; ++i) {
    // A point inside the triangle and an eye on a random side, off the normal by a random amount.
    float w1 = u(rng), w2 = u(rng);
    if (w1 + w2 > 1.f) w1 = 1.f - w1, w2 = 1.f - w2;
    const DVec q = {s.a.x + w1 * (double(b.x) - a.x) + w2 * (double(c.x) - a.x),
                    s.a.y + w1 * (double(b.y) - a.y) + w2 * (double(c.y) - a.y),
                    s.a.z + w1 * (double(b.z) - a.z) + w2 * (double(c.z) - a.z)};
    const double side = (i % 2) ? 1.0 : -1.0;
    const DVec off = {side * s.normal.x + (u(rng) - 0.5), side * s.normal.y + (u(rng) - 0.5),
                      side * s.normal.z + (u(rng) - 0.5)};
    const double off_len = std::sqrt(ddot(off, off));
    const Vec3f eye{float(q.x + off.x / off_len * eye_distance), float(q.y + off.y / off_len * eye_distance),
                    float(q.z + off.z / off_len * eye_distance)};
    const Vec3f dir = normalize(Vec3f{float(q.x), float(q.y), float(q.z)} - eye);
    const DVec o = to_d(eye), d = to_d(dir);
    const double t = ddot(s.normal, sub(s.a, o)) / ddot(s.normal, d);
    s.rays.push_back(eye, dir);
    s.hits.t.push_back(float(t));
    s.hits.prim.push_back(0);
  }
  return s;
}

/// Signed distance of p from the triangle's plane, in double, positive on the side the ray came from.
double distance_on_incoming_side(const TriangleScene& s, size_t i, const Vec3f& p) {
  const double eye_side = ddot(sub(to_d(s.rays.origin(i)), s.a), s.normal) > 0 ? 1.0 : -1.0;
  return eye_side * ddot(sub(to_d(p), s.a), s.normal);
}

TEST(MirrorRays, ReflectionAngleEqualsIncidence) {
  const TriangleScene s = make_triangle_scene({0.3f, -0.2f, 0.1f}, 1.f, 3.f, 2000, 5);
  const RayStream out = make_mirror_rays(s.rays, s.hits, s.mesh);
  ASSERT_EQ(out.size(), s.rays.size());
  EXPECT_NO_THROW(validate_rays(out));
  const Vec3f n{float(s.normal.x), float(s.normal.y), float(s.normal.z)};
  for (size_t i = 0; i < out.size(); ++i) {
    const Vec3f d = s.rays.direction(i), r = out.direction(i);
    ASSERT_NEAR(length(r), 1.f, 1e-6f);
    // Equal angles with the normal, on opposite sides of the plane ...
    ASSERT_NEAR(dot(r, n), -dot(d, n), 2e-6f) << "ray " << i;
    // ... and the same tangential part: r - d is along the normal.
    const Vec3f diff = r - d;
    ASSERT_NEAR(length(diff - n * dot(diff, n)), 0.f, 2e-6f) << "ray " << i;
    EXPECT_EQ(out.tmin[i], 0.f);
    EXPECT_EQ(out.tmax[i], std::numeric_limits<float>::infinity());
  }
}

// The origin lies strictly on the outgoing side of the triangle's plane (checked in double) and near the true
// hit point, at every scene scale; for a mirror ray the outgoing side is the one the primary ray came from.
struct ScaleCase {
  const char* name;
  Vec3f center;
  float scale, eye_distance;
};

void PrintTo(const ScaleCase& c, std::ostream* os) { *os << c.name; }

class MirrorOriginScale : public ::testing::TestWithParam<ScaleCase> {};

TEST_P(MirrorOriginScale, OriginOnTheOutgoingSideNearTheHit) {
  const ScaleCase& c = GetParam();
  const TriangleScene s = make_triangle_scene(c.center, c.scale, c.eye_distance, 4000, 9);
  std::vector<uint32_t> parent;
  const RayStream out = make_mirror_rays(s.rays, s.hits, s.mesh, &parent);
  ASSERT_EQ(out.size(), s.rays.size());
  const double coordinate = max_abs_component(c.center) + c.scale;
  for (size_t k = 0; k < out.size(); ++k) {
    const size_t i = parent[k];
    const double dist = distance_on_incoming_side(s, i, out.origin(k));
    ASSERT_GT(dist, 0.0) << c.name << " ray " << i;
    // 256 ulps of the largest coordinate, or 1/65536 near zero, bound the step.
    ASSERT_LT(dist, std::fmax(1.01 / 65536.0, 300.0 * coordinate * 0x1p-23)) << c.name << " ray " << i;
    ASSERT_GT(ddot(to_d(out.direction(k)), s.normal) * ddot(sub(to_d(s.rays.origin(i)), s.a), s.normal), 0.0)
        << "the reflected ray leaves towards the incoming side";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scales, MirrorOriginScale,
    ::testing::Values(ScaleCase{"near_zero", {0.f, 0.f, 0.f}, 1.f, 2.f},
                      ScaleCase{"far_1e5", {1e5f, -1e5f, 1e5f}, 100.f, 300.f},
                      ScaleCase{"tiny_1em4", {0.f, 0.f, 0.f}, 1e-4f, 3e-4f},
                      ScaleCase{"tiny_far_from_camera", {0.01f, 0.f, -0.02f}, 1e-4f, 1e5f},
                      ScaleCase{"unit_far_from_camera", {0.f, 0.f, 0.f}, 1.f, 1e5f}),
    [](const ::testing::TestParamInfo<ScaleCase>& info) { return std::string(info.param.name); });

// End to end through the brute-force tracer: a tilted grid of triangles whose vertices are exactly coplanar
// (z - c.z = (x - c.x) / 2 with power-of-two steps), hit from both sides. Every mirror and diffuse ray leaves the
// plane, so it must miss every triangle, its own and its neighbours across shared edges, at every scale.
struct GridCase {
  const char* name;
  Vec3f center;
  float step;  // a power of two no finer than the coordinates' ulp, so the grid is exact
  float eye_distance;
};

void PrintTo(const GridCase& c, std::ostream* os) { *os << c.name; }

class SecondaryRaysLeaveTheSurface : public ::testing::TestWithParam<GridCase> {};

TEST_P(SecondaryRaysLeaveTheSurface, NoRayHitsTheCoplanarGridItLeaves) {
  const GridCase& c = GetParam();
  const int cells = 8;
  TriangleMesh mesh;
  const auto vertex = [&](int i, int j) {
    const float dx = c.step * float(i - cells / 2), dy = c.step * float(j - cells / 2);
    return Vec3f{c.center.x + dx, c.center.y + dy, c.center.z + 0.5f * dx};
  };
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < cells; ++j) {
      mesh.add_triangle(vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1));
      mesh.add_triangle(vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1));
    }
  }
  const Vec3f normal = normalize(Vec3f{-0.5f, 0.f, 1.f});
  std::mt19937 rng(31);
  std::uniform_real_distribution<float> u(-0.45f, 0.45f), tilt(-0.6f, 0.6f);
  RayStream primary;
  const float extent = c.step * cells;
  for (int k = 0; k < 3000; ++k) {
    // Aim at a random grid point, including vertices and edges now and then (multiples of the step).
    float a = u(rng) * extent, b = u(rng) * extent;
    if (k % 5 == 0) a = c.step * std::round(a / c.step), b = c.step * std::round(b / c.step);
    const Vec3f target{c.center.x + a, c.center.y + b, c.center.z + 0.5f * a};
    const float side = (k % 2) ? 1.f : -1.f;
    const Vec3f off = normalize(normal * side + Vec3f{tilt(rng), tilt(rng), tilt(rng)});
    const Vec3f eye = target + off * c.eye_distance;
    primary.push_back(eye, normalize(target - eye));
  }
  auto tracer = make_tracer("naive");
  tracer->set_scene(mesh);
  HitStream hits;
  tracer->trace_closest(primary, hits);
  size_t primary_hits = 0;
  for (size_t i = 0; i < hits.size(); ++i) primary_hits += hits.hit(i);
  ASSERT_GT(primary_hits, primary.size() * 9 / 10) << "the test's camera rays should hit the grid";
  for (const bool mirror : {true, false}) {
    const RayStream secondary = mirror ? make_mirror_rays(primary, hits, mesh)
                                       : make_diffuse_rays(primary, hits, mesh, 77);
    ASSERT_EQ(secondary.size(), primary_hits);
    HitStream again;
    tracer->trace_closest(secondary, again);
    size_t self_hits = 0;
    for (size_t i = 0; i < again.size(); ++i) self_hits += again.hit(i);
    EXPECT_EQ(self_hits, 0u) << c.name << (mirror ? " mirror" : " diffuse") << " rays hit the surface they leave";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scales, SecondaryRaysLeaveTheSurface,
    ::testing::Values(GridCase{"unit", {0.25f, -0.5f, 0.125f}, 0x1p-3f, 2.f},
                      GridCase{"far_1e5", {1e5f, -1e5f, 1e5f}, 8.f, 200.f},
                      GridCase{"tiny_1em4", {0.f, 0.f, 0.f}, 0x1p-16f, 3e-4f},
                      GridCase{"tiny_far_from_camera", {0.f, 0.f, 0.f}, 0x1p-16f, 10.f}),
    [](const ::testing::TestParamInfo<GridCase>& info) { return std::string(info.param.name); });

TEST(MirrorRays, MissesProduceNoRayAndParentsMapBack) {
  const TriangleScene all_hit = make_triangle_scene({0.f, 0.f, 0.f}, 1.f, 2.f, 6, 1);
  const RayStream full = make_mirror_rays(all_hit.rays, all_hit.hits, all_hit.mesh);
  HitStream hits = all_hit.hits;
  hits.prim[1] = hits.prim[4] = hits.prim[5] = HitStream::kNoHit;
  std::vector<uint32_t> parent{99};  // overwritten, not appended to
  const RayStream out = make_mirror_rays(all_hit.rays, hits, all_hit.mesh, &parent);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(parent, (std::vector<uint32_t>{0, 2, 3}));
  for (size_t k = 0; k < out.size(); ++k) {
    EXPECT_EQ(out.origin(k), full.origin(parent[k]));
    EXPECT_EQ(out.direction(k), full.direction(parent[k]));
  }
}

TEST(MirrorRays, RefusesMismatchedHits) {
  TriangleScene s = make_triangle_scene({0.f, 0.f, 0.f}, 1.f, 2.f, 4, 1);
  HitStream short_hits = s.hits;
  short_hits.resize(3);
  EXPECT_THROW(make_mirror_rays(s.rays, short_hits, s.mesh), std::invalid_argument);
  s.hits.prim[2] = 1;  // the mesh has one triangle
  EXPECT_THROW(make_mirror_rays(s.rays, s.hits, s.mesh), std::invalid_argument);
  EXPECT_THROW(make_diffuse_rays(s.rays, s.hits, s.mesh, 0), std::invalid_argument);
}

TEST(OffsetRayOrigin, StepsToTheNormalsSideByAFewUlps) {
  const float coordinates[] = {0.f, -0.f, 1e-30f, 1e-5f, -0.02f, 0.03125f, -0.5f, 3.f, -7e3f, 1e5f, -1e5f, 3e7f};
  std::mt19937 rng(17);
  std::normal_distribution<float> g;
  std::uniform_int_distribution<int> pick(0, int(std::size(coordinates)) - 1);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3f n = normalize(Vec3f{g(rng), g(rng), g(rng)});
    const Vec3f p{coordinates[pick(rng)], coordinates[pick(rng)], coordinates[pick(rng)]};
    const Vec3f o = offset_ray_origin(p, n);
    ASSERT_GT(ddot(sub(to_d(o), to_d(p)), to_d(n)), 0.0) << "trial " << trial;
    for (int axis = 0; axis < 3; ++axis) {
      const double step = double(o[axis]) - double(p[axis]);
      // Each component moves with the sign of its normal component (or not at all), by at most 256 ulps or
      // 1/65536.
      ASSERT_GE(step * n[axis], 0.0) << "trial " << trial << " axis " << axis;
      const double ulp = std::nextafter(std::fabs(p[axis]), INFINITY) - std::fabs(p[axis]);
      ASSERT_LE(std::fabs(step), std::fmax(1.0 / 65536.0, 257.0 * ulp)) << "trial " << trial << " axis " << axis;
    }
  }
}

/// n rays straight-ish at a large triangle, all hits, for the diffuse statistics.
TriangleScene many_hits(size_t n) { return make_triangle_scene({0.f, 1.f, 0.f}, 10.f, 4.f, n, 23); }

TEST(DiffuseRays, CosineDistributedInTheIncomingHemisphere) {
  const size_t n = 100000;
  const TriangleScene s = many_hits(n);
  std::vector<uint32_t> parent;
  const RayStream out = make_diffuse_rays(s.rays, s.hits, s.mesh, 5, &parent);
  ASSERT_EQ(out.size(), n);
  EXPECT_NO_THROW(validate_rays(out));
  // A tangent frame of the plane, to check the azimuth is unbiased.
  const DVec tangent = dcross(s.normal, DVec{0, 0, 1});
  const double tangent_len = std::sqrt(ddot(tangent, tangent));
  double sum_cos = 0, sum_cos2 = 0, sum_tangent = 0;
  for (size_t k = 0; k < n; ++k) {
    const size_t i = parent[k];
    const double side = ddot(sub(to_d(s.rays.origin(i)), s.a), s.normal) > 0 ? 1.0 : -1.0;
    const DVec d = to_d(out.direction(k));
    ASSERT_NEAR(std::sqrt(ddot(d, d)), 1.0, 1e-6);
    const double cos_theta = side * ddot(d, s.normal);
    ASSERT_GT(cos_theta, 0.0) << "ray " << k << " leaves into the wrong hemisphere";
    ASSERT_GT(distance_on_incoming_side(s, i, out.origin(k)), 0.0);
    sum_cos += cos_theta;
    sum_cos2 += cos_theta * cos_theta;
    sum_tangent += ddot(d, tangent) / tangent_len;
  }
  // With density cos(theta)/pi: E[cos] = 2/3 (variance 1/18), E[cos^2] = 1/2 (variance 1/12), and a tangent
  // component has mean 0 (variance 1/4). Bounds are 5 standard errors of the mean.
  const double se = 5.0 / std::sqrt(double(n));
  EXPECT_NEAR(sum_cos / n, 2.0 / 3.0, se * std::sqrt(1.0 / 18.0));
  EXPECT_NEAR(sum_cos2 / n, 0.5, se * std::sqrt(1.0 / 12.0));
  EXPECT_NEAR(sum_tangent / n, 0.0, se * 0.5);
}

TEST(DiffuseRays, DeterministicPerSeed) {
  const TriangleScene s = many_hits(5000);
  const RayStream a = make_diffuse_rays(s.rays, s.hits, s.mesh, 1);
  const RayStream b = make_diffuse_rays(s.rays, s.hits, s.mesh, 1);
  const RayStream c = make_diffuse_rays(s.rays, s.hits, s.mesh, 2);
  EXPECT_TRUE(same_stream(a, b));
  size_t differing = 0;
  for (size_t i = 0; i < a.size(); ++i) differing += a.direction(i) == c.direction(i) ? 0 : 1;
  EXPECT_GT(differing, a.size() * 99 / 100);
  // Same origins: only the bounce is random.
  EXPECT_EQ(a.ox, c.ox);
}

}  // namespace
}  // namespace dacrt
