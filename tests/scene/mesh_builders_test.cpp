#include "scene/mesh_builders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "math/affine3.h"
#include "scene/triangle_mesh.h"
#include "scene_test_support.h"

namespace dacrt {
namespace {

using scene_testing::duplicate_position_count;
using scene_testing::expect_near;
using scene_testing::watertightness_problem;

constexpr double kPi = std::numbers::pi;

/// Every closed builder's promise: watertight, wound outward, no duplicated vertex, valid.
void expect_closed(const TriangleMesh& mesh, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_NO_THROW(validate_mesh(mesh, what));
  EXPECT_EQ(watertightness_problem(mesh), "");
  EXPECT_EQ(duplicate_position_count(mesh), 0u);
  EXPECT_GT(signed_volume_times_six(mesh), 0.0) << "triangles must wind counter-clockwise seen from outside";
}

TEST(MeshBuilders, BoxIsClosedWithExactVolumeAndCount) {
  const BBox3f box{{-1.f, 0.f, 2.f}, {3.f, 0.5f, 2.25f}};
  for (int n : {1, 2, 5}) {
    const TriangleMesh mesh = make_box(box, n);
    expect_closed(mesh, "box");
    EXPECT_EQ(mesh.triangle_count(), size_t(12 * n * n));
    EXPECT_EQ(mesh.positions.size(), size_t(6 * n * n + 2));  // Euler: V = E - F + 2 with E = 3F/2
    EXPECT_NEAR(signed_volume_times_six(mesh) / 6.0, 4.0 * 0.5 * 0.25, 1e-5);
    const BBox3f b = mesh.bounds();
    EXPECT_EQ(b.lo, box.lo);
    EXPECT_EQ(b.hi, box.hi);
  }
}

TEST(MeshBuilders, UvSphereIsClosedAndOnTheSphere) {
  const Vec3f c{1.f, -2.f, 3.f};
  const TriangleMesh mesh = make_uv_sphere(c, 2.f, 12, 20);
  expect_closed(mesh, "uv sphere");
  EXPECT_EQ(mesh.triangle_count(), size_t(2 * 20 * 11));
  for (const Vec3f& p : mesh.positions) EXPECT_NEAR(length(p - c), 2.f, 1e-5f);
  // An inscribed polyhedron: a little less than the sphere's volume, closer as the tessellation refines.
  const double volume = signed_volume_times_six(mesh) / 6.0, sphere = 4.0 / 3.0 * kPi * 8.0;
  EXPECT_LT(volume, sphere);
  EXPECT_GT(volume, 0.93 * sphere);
  EXPECT_GT(signed_volume_times_six(make_uv_sphere(c, 2.f, 48, 96)) / 6.0, 0.995 * sphere);
}

TEST(MeshBuilders, IcosphereIsClosedForEverySubdivision) {
  for (int s = 0; s <= 4; ++s) {
    const TriangleMesh mesh = make_icosphere({0.f, 1.f, 0.f}, 0.5f, s);
    expect_closed(mesh, "icosphere");
    EXPECT_EQ(mesh.triangle_count(), size_t(20) << (2 * s));
    for (const Vec3f& p : mesh.positions) EXPECT_NEAR(length(p - Vec3f{0.f, 1.f, 0.f}), 0.5f, 1e-5f);
  }
}

TEST(MeshBuilders, CylinderAndConeAreClosedAlongAnyAxis) {
  for (const Vec3f& top : {Vec3f{0.f, 3.f, 0.f}, Vec3f{2.f, -1.f, 0.5f}, Vec3f{0.f, 0.f, -4.f}}) {
    const TriangleMesh cylinder = make_cylinder({0.f, 0.f, 0.f}, top, 0.5f, 16, 3);
    expect_closed(cylinder, "cylinder");
    EXPECT_EQ(cylinder.triangle_count(), size_t(2 * 16 * 4));
    const double h = length(top), prism = 0.5 * 16 * 0.25 * std::sin(2 * kPi / 16) * h;  // inscribed 16-gon
    EXPECT_NEAR(signed_volume_times_six(cylinder) / 6.0, prism, 1e-4 * prism);

    const TriangleMesh cone = make_cone({1.f, 1.f, 1.f}, Vec3f{1.f, 1.f, 1.f} + top, 0.7f, 24);
    expect_closed(cone, "cone");
    EXPECT_EQ(cone.triangle_count(), size_t(48));
    const double pyramid = 0.5 * 24 * 0.49 * std::sin(2 * kPi / 24) * h / 3.0;
    EXPECT_NEAR(signed_volume_times_six(cone) / 6.0, pyramid, 1e-4 * pyramid);
  }
}

TEST(MeshBuilders, TorusArchAndProfileAreClosed) {
  const TriangleMesh torus = make_torus({0.f, 0.f, 0.f}, 2.f, 0.5f, 32, 24);
  expect_closed(torus, "torus");
  EXPECT_EQ(torus.triangle_count(), size_t(2 * 32 * 24));
  // Pappus: 2 pi R * pi r^2; the inscribed polygons lose about 2% at this tessellation.
  EXPECT_NEAR(signed_volume_times_six(torus) / 6.0, 2 * kPi * kPi * 2.0 * 0.25, 0.03 * 2 * kPi * kPi * 0.5);

  const TriangleMesh arch = make_arch(1.f, 1.5f, 0.4f, 16);
  expect_closed(arch, "arch");
  EXPECT_EQ(arch.triangle_count(), size_t(8 * 16 + 4));
  EXPECT_FLOAT_EQ(arch.bounds().lo.y, 0.f);  // stands on y = 0
  EXPECT_NEAR(arch.bounds().hi.y, 1.5f, 1e-6f);

  // A unit square profile, given clockwise and counter-clockwise: both come out closed and outward.
  const std::vector<float> ccw = {0, 0, 1, 0, 1, 1, 0, 1}, cw = {0, 0, 0, 1, 1, 1, 1, 0};
  for (const auto* profile : {&ccw, &cw}) {
    const TriangleMesh prism = make_extruded_profile(*profile, -1.f, 2.f, 5);
    expect_closed(prism, "extruded profile");
    EXPECT_EQ(prism.triangle_count(), size_t(2 * 4 * 5 + 2 * 4));
    EXPECT_NEAR(signed_volume_times_six(prism) / 6.0, 3.0, 1e-5);
  }
}

TEST(MeshBuilders, HeightfieldFacesUpAndSamplesTheFunction) {
  auto height = [](float x, float z) { return 0.1f * x - 0.2f * z; };
  const TriangleMesh mesh = make_heightfield(-1.f, 0.f, 3.f, 2.f, 8, 4, height);
  EXPECT_EQ(mesh.triangle_count(), size_t(2 * 8 * 4));
  EXPECT_EQ(mesh.positions.size(), size_t(9 * 5));
  EXPECT_EQ(duplicate_position_count(mesh), 0u);
  for (const Vec3f& p : mesh.positions) EXPECT_FLOAT_EQ(p.y, height(p.x, p.z));
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3f n = cross(mesh.vertex(t, 1) - mesh.vertex(t, 0), mesh.vertex(t, 2) - mesh.vertex(t, 0));
    EXPECT_GT(n.y, 0.f) << "triangle " << t;
  }
  const BBox3f b = mesh.bounds();
  EXPECT_EQ(b.lo.x, -1.f);
  EXPECT_EQ(b.hi.x, 3.f);
  EXPECT_EQ(b.lo.z, 0.f);
  EXPECT_EQ(b.hi.z, 2.f);
  // An open sheet: its border edges have no opposite.
  EXPECT_NE(watertightness_problem(mesh), "");
}

TEST(MeshBuilders, TransformedMovesPointsAndKeepsMirroredMeshesOutward) {
  const TriangleMesh box = make_box({{0.f, 0.f, 0.f}, {1.f, 2.f, 3.f}}, 2);
  const Affine3f move = Affine3f::translation({1.f, 2.f, 3.f}) * Affine3f::rotation({0.f, 0.f, 1.f}, 0.5f * float(kPi)) *
                        Affine3f::scaling(2.f);
  const TriangleMesh moved = transformed(box, move);
  // Scale first, then a quarter turn about z (x -> y, y -> -x), then the translation.
  expect_near(move.apply_point({1.f, 0.f, 0.f}), {1.f, 4.f, 3.f});
  expect_near(move.apply_point({0.f, 1.f, 0.f}), {-1.f, 2.f, 3.f});
  expect_closed(moved, "moved box");
  EXPECT_NEAR(signed_volume_times_six(moved) / 6.0, 6.0 * 8.0, 1e-3);

  const TriangleMesh mirrored = transformed(box, Affine3f::scaling({-1.f, 1.f, 1.f}));
  EXPECT_LT(Affine3f::scaling({-1.f, 1.f, 1.f}).determinant(), 0.f);
  expect_closed(mirrored, "mirrored box");
  EXPECT_EQ(mirrored.bounds().lo.x, -1.f);
}

TEST(MeshBuilders, BadArgumentsThrowInvalidArgument) {
  EXPECT_THROW(make_box(BBox3f{}, 1), std::invalid_argument);
  EXPECT_THROW(make_box({{0.f, 0.f, 0.f}, {1.f, 1.f, 1.f}}, 0), std::invalid_argument);
  EXPECT_THROW(make_uv_sphere({0.f, 0.f, 0.f}, 1.f, 1, 8), std::invalid_argument);
  EXPECT_THROW(make_uv_sphere({0.f, 0.f, 0.f}, -1.f, 4, 8), std::invalid_argument);
  EXPECT_THROW(make_uv_sphere({0.f, 0.f, 0.f}, std::nanf(""), 4, 8), std::invalid_argument);
  EXPECT_THROW(make_icosphere({0.f, 0.f, 0.f}, 1.f, 9), std::invalid_argument);
  EXPECT_THROW(make_cylinder({0.f, 0.f, 0.f}, {0.f, 0.f, 0.f}, 1.f, 8), std::invalid_argument);
  EXPECT_THROW(make_cone({0.f, 0.f, 0.f}, {0.f, 1.f, 0.f}, 1.f, 2), std::invalid_argument);
  EXPECT_THROW(make_torus({0.f, 0.f, 0.f}, 1.f, 2.f, 8, 8), std::invalid_argument);
  EXPECT_THROW(make_arch(2.f, 1.f, 1.f, 8), std::invalid_argument);
  EXPECT_THROW(make_extruded_profile({0, 0, 1, 0}, 0.f, 1.f, 1), std::invalid_argument);
  EXPECT_THROW(make_heightfield(1.f, 0.f, 0.f, 1.f, 2, 2, [](float, float) { return 0.f; }), std::invalid_argument);
  EXPECT_THROW(make_parametric_grid(100000, 100000, [](float u, float v) { return Vec3f{u, v, 0.f}; }),
               std::invalid_argument);
  try {
    make_uv_sphere({0.f, 0.f, 0.f}, 1.f, 4, 2);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("segments"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dacrt
