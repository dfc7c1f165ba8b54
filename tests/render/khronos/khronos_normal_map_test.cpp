// The Khronos normal-map models (NormalTangentTest: tangents generated from the UVs; NormalTangentMirrorTest:
// the file's TANGENT, on UV-mirrored copies): each normal-mapped quad must shade like the real bumps beside
// it. Judged on the normal AOV (the first hit's world-space shading normal) of a front view: the mean normal
// of each half of a cell (left/right: x, top/bottom: y), which a flipped green channel, a mirrored frame or an
// ignored TANGENT turns around.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "render/khronos/khronos_cells.h"
#include "render/render_test_support.h"
#include "render/renderer.h"

namespace dacrt {
namespace {

using namespace khronos_testing;

/// Mean normal x of the left and right halves, mean y of the top and bottom halves.
std::array<double, 4> half_normals(const ImageRGBA& normal, const PixelRect& r) {
  std::array<double, 4> sum{}, count{};
  const int mx = (r.x0 + r.x1) / 2, my = (r.y0 + r.y1) / 2;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const float* n = normal.at(x, y);
      const size_t h = x < mx ? 0 : 1, v = y < my ? 2 : 3;
      sum[h] += n[0], count[h] += 1;
      sum[v] += n[1], count[v] += 1;
    }
  for (size_t k = 0; k < 4; ++k) sum[k] /= std::max(1.0, count[k]);
  return sum;
}

std::string describe(const std::array<double, 4>& h) {
  char text[120];
  std::snprintf(text, sizeof text, "left x %.3f, right x %.3f, top y %.3f, bottom y %.3f", h[0], h[1], h[2], h[3]);
  return text;
}

/// Every flat (normal-mapped) cell against the nearest real-bump cell to its left in the same row.
void expect_mapped_cells_shade_like_the_geometry(const RenderScene& scene, size_t expected_mapped) {
  std::vector<BBox3f> geometry, mapped;
  for (const BBox3f& part : components_of(scene, 0)) {
    const Vec3f size = part.hi - part.lo;
    if (size.x < 0.25f || size.x > 0.35f || size.y < 0.25f || size.y > 0.35f) continue;  // labels
    (size.z > 0.04f ? geometry : mapped).push_back(part);
  }
  ASSERT_EQ(mapped.size(), expected_mapped);
  BBox3f all;
  for (const BBox3f& b : geometry) all.extend(b);
  for (const BBox3f& b : mapped) all.extend(b);
  constexpr int kSize = 384;
  const CameraPose pose = front_camera(all, kSize, kSize, 20.f, 1.05f);
  const RenderResult result = render(scene, cell_settings(kSize, kSize, 4, pose));
  for (const BBox3f& cell : mapped) {
    const Vec3f c = (cell.lo + cell.hi) * 0.5f;
    const BBox3f* reference = nullptr;
    for (const BBox3f& g : geometry) {
      const Vec3f gc = (g.lo + g.hi) * 0.5f;
      if (std::fabs(gc.y - c.y) > 0.05f || gc.x >= c.x) continue;
      if (!reference || gc.x > (reference->lo.x + reference->hi.x) * 0.5f) reference = &g;
    }
    ASSERT_NE(reference, nullptr) << "no real-bump cell left of the cell at " << c.x << ", " << c.y;
    const auto want = half_normals(result.normal, cell_pixels(pose, kSize, kSize, *reference, 0.05f));
    const auto got = half_normals(result.normal, cell_pixels(pose, kSize, kSize, cell, 0.05f));
    const std::string both = "mapped cell at (" + std::to_string(c.x) + ", " + std::to_string(c.y) + "): " +
                             describe(got) + "; its bump: " + describe(want);
    // The bumps tilt their halves' normals by about 0.2 on average; a turned frame flips a sign.
    EXPECT_LT(want[0], -0.1) << both;
    EXPECT_GT(want[1], 0.1) << both;
    for (size_t k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], 0.06) << both;
  }
}

TEST(KhronosConformance, NormalTangentTestMappedCellsShadeLikeTheirBumps) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("NormalTangentTest", scene);
  ASSERT_TRUE(scene.tangents.empty()) << "the model has no TANGENT: the UVs' frame is what is tested";
  expect_mapped_cells_shade_like_the_geometry(scene, 15);
}

TEST(KhronosConformance, NormalTangentMirrorTestUsesTheFilesTangents) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("NormalTangentMirrorTest", scene);
  ASSERT_EQ(scene.tangents.size(), 4 * scene.mesh.positions.size());
  expect_mapped_cells_shade_like_the_geometry(scene, 30);
}

}  // namespace
}  // namespace dacrt
