// The Khronos models of scene structure: node rotations as quaternions and as matrices (OrientationTest),
// sparse accessors, non-indexed primitives, cameras, double-sided planes and a sphere grid of the
// metallic-roughness model. Judged on the loaded world-space geometry against the models' baked-in answers,
// and on small renders where the answer is an image property.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/khronos/khronos_cells.h"
#include "render/render_test_support.h"
#include "render/renderer.h"

namespace dacrt {
namespace {

using namespace khronos_testing;

float distance_to_box(const Vec3f& p, const BBox3f& b) {
  const float dx = std::max({b.lo.x - p.x, 0.f, p.x - b.hi.x});
  const float dy = std::max({b.lo.y - p.y, 0.f, p.y - b.hi.y});
  const float dz = std::max({b.lo.z - p.z, 0.f, p.z - b.hi.z});
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// OrientationTest: each arrow (a node rotated by a quaternion, or by a matrix) lies on a face of the 10-unit
// cube and must point at the target of its colour, whose position is baked into its vertices. The arrow's
// point is its vertex farthest from the face's centre; a transposed rotation turns it the other way.
TEST(KhronosConformance, OrientationTestArrowsPointAtTheirTargets) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("OrientationTest", scene);
  for (const char* material : {"MatX1", "MatX2", "MatY1", "MatY2", "MatZ1", "MatZ2"}) {
    std::vector<std::vector<Vec3f>> parts = component_vertices(scene, material_named(scene, material));
    ASSERT_EQ(parts.size(), 2u) << material;
    auto box_of = [](const std::vector<Vec3f>& part) {
      BBox3f b;
      for (const Vec3f& p : part) b.extend(p);
      return b;
    };
    auto diagonal = [&](const std::vector<Vec3f>& part) { return length(box_of(part).hi - box_of(part).lo); };
    if (diagonal(parts[0]) > diagonal(parts[1])) std::swap(parts[0], parts[1]);  // the target is the smaller
    const BBox3f target = box_of(parts[0]);
    const BBox3f arrow = box_of(parts[1]);
    // The face: the axis on which the arrow is thinnest, on the side where it lies.
    const Vec3f size = arrow.hi - arrow.lo, centre = (arrow.lo + arrow.hi) * 0.5f;
    Vec3f face{0, 0, 0};
    if (size.x <= size.y && size.x <= size.z) face.x = centre.x;
    else if (size.y <= size.z) face.y = centre.y;
    else face.z = centre.z;
    Vec3f point = parts[1][0];
    for (const Vec3f& p : parts[1]) {
      if (length(p - face) > length(point - face)) point = p;
    }
    const float length_of_arrow = length(point - face);
    EXPECT_GT(length_of_arrow, 2.f) << material;
    EXPECT_LT(distance_to_box(point, target), 0.02f * length_of_arrow)
        << material << ": the arrow points at (" << point.x << ", " << point.y << ", " << point.z
        << "), its target spans (" << target.lo.x << ", " << target.lo.y << ", " << target.lo.z << ") - ("
        << target.hi.x << ", " << target.hi.y << ", " << target.hi.z << ")";
  }
}

// SimpleSparseAccessor: a 7 x 2 grid of vertices in z = 0 whose POSITION accessor is sparse: vertices 8, 10
// and 12 of the upper row are replaced by (1, 2, 0), (3, 3, 0) and (5, 4, 0), raising three peaks.
TEST(KhronosConformance, SimpleSparseAccessorRaisesThreePeaks) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("SimpleSparseAccessor", scene);
  EXPECT_EQ(scene.mesh.triangle_count(), 12u);
  const std::vector<Vec3f>& p = scene.mesh.positions;
  auto has = [&](const Vec3f& q) { return std::find(p.begin(), p.end(), q) != p.end(); };
  for (const Vec3f q : {Vec3f{1, 2, 0}, Vec3f{3, 3, 0}, Vec3f{5, 4, 0}}) EXPECT_TRUE(has(q)) << q.x << ", " << q.y;
  for (const Vec3f q : {Vec3f{1, 1, 0}, Vec3f{3, 1, 0}, Vec3f{5, 1, 0}}) EXPECT_FALSE(has(q)) << q.x << ", " << q.y;
  for (const Vec3f q : {Vec3f{0, 1, 0}, Vec3f{2, 1, 0}, Vec3f{6, 1, 0}, Vec3f{6, 0, 0}}) EXPECT_TRUE(has(q));
  const BBox3f b = scene.mesh.bounds();
  EXPECT_EQ(b.hi.y, 4.f);
  EXPECT_EQ(b.hi.x, 6.f);
}

// TriangleWithoutIndices: three vertices, no indices, no NORMAL, no material: one triangle drawn in vertex
// order, shaded flat (glTF 2.0 "Meshes": flat normals where NORMAL is absent), single-sided as the default
// material is, so it faces +z and is invisible from behind.
TEST(KhronosConformance, TriangleWithoutIndicesIsOneFlatSingleSidedTriangle) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("TriangleWithoutIndices", scene);
  ASSERT_EQ(scene.mesh.triangle_count(), 1u);
  EXPECT_EQ(scene.mesh.vertex(0, 0), (Vec3f{0, 0, 0}));
  EXPECT_EQ(scene.mesh.vertex(0, 1), (Vec3f{1, 0, 0}));
  EXPECT_EQ(scene.mesh.vertex(0, 2), (Vec3f{0, 1, 0}));
  constexpr int kSize = 64;
  const BBox3f box = scene.mesh.bounds();
  const CameraPose front = front_camera(box, kSize, kSize);
  const RenderResult seen = render(scene, cell_settings(kSize, kSize, 1, front));
  size_t covered = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (seen.color.at(x, y)[3] < 1.f) continue;
      ++covered;
      const float* n = seen.normal.at(x, y);
      ASSERT_EQ(n[0], 0.f);
      ASSERT_EQ(n[1], 0.f);
      ASSERT_EQ(n[2], 1.f) << "flat: the face normal everywhere";
    }
  EXPECT_GT(covered, size_t(kSize * kSize) / 4);  // half of the framed square, less the margin
  CameraPose back = front;
  back.eye.z = 2.f * back.target.z - back.eye.z;
  const RenderResult behind = render(scene, cell_settings(kSize, kSize, 1, back));
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) ASSERT_EQ(behind.color.at(x, y)[3], 0.f) << "seen from behind at " << x << ", " << y;
}

// TwoSidedPlane: a doubleSided plane with a normal map: seen from either side it shows the same texture, and
// its shading normals face the viewer.
TEST(KhronosConformance, TwoSidedPlaneLooksTheSameFromBothSides) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("TwoSidedPlane", scene);
  ASSERT_TRUE(scene.materials[0].double_sided);
  const BBox3f box = scene.mesh.bounds();
  const Vec3f size = box.hi - box.lo, centre = (box.lo + box.hi) * 0.5f;
  // The plane's normal axis is its thinnest.
  const int axis = size.x <= size.y && size.x <= size.z ? 0 : (size.y <= size.z ? 1 : 2);
  constexpr int kSize = 64;
  CameraPose pose;
  pose.target = centre;
  pose.vertical_fov_degrees = 30.f;
  const float distance = 1.2f * std::max({size.x, size.y, size.z}) / std::tan(15.f * 3.14159265f / 180.f);
  pose.up = axis == 1 ? Vec3f{0, 0, 1} : Vec3f{0, 1, 0};
  CellLook looks[2];
  for (int side = 0; side < 2; ++side) {
    Vec3f offset{0, 0, 0};
    (axis == 0 ? offset.x : axis == 1 ? offset.y : offset.z) = side == 0 ? distance : -distance;
    pose.eye = centre + offset;
    const RenderResult result = render(scene, cell_settings(kSize, kSize, 4, pose));
    const PixelRect r{kSize / 3, kSize / 3, 2 * kSize / 3, 2 * kSize / 3};
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) {
        ASSERT_EQ(result.color.at(x, y)[3], 1.f) << "side " << side << " at " << x << ", " << y;
        const float* n = result.normal.at(x, y);
        ASSERT_GT(n[0] * offset.x + n[1] * offset.y + n[2] * offset.z, 0.f) << "side " << side;
      }
    looks[side] = look_of(result.albedo, r);
  }
  // The back shows the texture mirrored; the mean over the centre stays close.
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(looks[0].mean[c], looks[1].mean[c], 0.05) << describe(looks[0]) << " / " << describe(looks[1]);
}

// Cameras: a perspective camera (yfov 0.7 rad, aspect 1) and an orthographic one, both at (0.5, 0.5, 3)
// looking down -z at a unit square tilted 45 degrees about x. The perspective one is used; the orthographic
// one is skipped with a warning (README, glTF support). Through the perspective camera the square projects
// where the pinhole model puts it.
TEST(KhronosConformance, CamerasPerspectiveCameraSeesTheSquareWhereItProjects) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("Cameras", scene);
  ASSERT_EQ(scene.cameras.size(), 1u);
  const CameraPose& pose = scene.cameras[0];
  EXPECT_NEAR(pose.vertical_fov_degrees, 0.7 * 180.0 / 3.14159265358979, 1e-3);
  EXPECT_EQ(pose.eye, (Vec3f{0.5f, 0.5f, 3.f}));
  EXPECT_NEAR(pose.target.x, 0.5f, 1e-6f);
  EXPECT_NEAR(pose.target.y, 0.5f, 1e-6f);
  EXPECT_LT(pose.target.z, pose.eye.z);
  EXPECT_TRUE(std::any_of(scene.warnings.begin(), scene.warnings.end(),
                          [](const std::string& w) { return w.find("orthographic") != std::string::npos; }));
  constexpr int kSize = 64;
  const RenderResult result = render(scene, cell_settings(kSize, kSize, 1, pose));
  const PixelRect inside = cell_pixels(pose, kSize, kSize, scene.mesh.bounds(), 0.08f);
  const PixelRect outside = cell_pixels(pose, kSize, kSize, scene.mesh.bounds(), -0.08f);
  ASSERT_GT(inside.area(), 200);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const bool in = x >= inside.x0 && x < inside.x1 && y >= inside.y0 && y < inside.y1;
      const bool out = x < outside.x0 || x >= outside.x1 || y < outside.y0 || y >= outside.y1;
      if (in) {
        ASSERT_EQ(result.color.at(x, y)[3], 1.f) << x << ", " << y;
      }
      if (out) {
        ASSERT_EQ(result.color.at(x, y)[3], 0.f) << x << ", " << y;
      }
    }
}

// MetalRoughSpheresNoTextures: spheres of metallic 0..1 and roughness 0..1 with one grey base colour, under a
// white sky and nothing else: no sphere may shine brighter than the sky (energy conservation, a white
// furnace), and none is black.
TEST(KhronosConformance, MetalRoughSpheresNoTexturesStayBelowTheSky) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("MetalRoughSpheresNoTextures", scene);
  constexpr int kSize = 96;
  const CameraPose pose = front_camera(scene.mesh.bounds(), kSize, kSize, 30.f, 1.05f);
  RenderSettings settings = cell_settings(kSize, kSize, 16, pose);
  settings.bounces = 8;
  settings.threads = 2;  // the image does not depend on it
  const RenderResult result = render(scene, settings);
  double sum = 0;
  size_t covered = 0, bright = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float* c = result.color.at(x, y);
      if (c[3] < 1.f) continue;
      ++covered;
      const double mean = (c[0] + c[1] + c[2]) / 3.0;
      sum += mean;
      bright += mean > 1.05;
    }
  ASSERT_GT(covered, size_t(kSize * kSize) / 5);
  EXPECT_LT(double(bright), 0.01 * double(covered)) << "pixels brighter than the sky";
  EXPECT_GT(sum / double(covered), 0.3);
  EXPECT_LE(sum / double(covered), 1.0);
}

}  // namespace
}  // namespace dacrt
