// The Khronos glTF test-pattern models in ../shared/scenes/khronos/, rendered small under a white sky and
// judged automatically: each "Test" cell must look like its "Sample pass" cell (mean colour, shares of green
// check and red cross pixels), or, where a model has no pass column, like what its README says a pass is.
// The cells come from the models' own geometry (khronos_cells.h). Each test skips when ../shared is absent.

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

Vec3f centre_of(const BBox3f& b) { return (b.lo + b.hi) * 0.5f; }

/// The union of boxes.
BBox3f union_of(const std::vector<BBox3f>& boxes) {
  BBox3f out;
  for (const BBox3f& b : boxes) out.extend(b);
  return out;
}

// TextureSettingsTest: each row's mesh holds its "Test" patch (for the single/double-sided rows, a wrong-way
// face in front of a second patch) at x in [0, 0.9] and its "Sample pass" patch, whose UVs stay inside
// [0, 1] so that no sampler setting matters, at x in [2.15, 3.05].
TEST(KhronosConformance, TextureSettingsTestCellsMatchTheirSamplePass) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("TextureSettingsTest", scene);
  constexpr int kSize = 160;
  const CameraPose pose = front_camera(scene.mesh.bounds(), kSize, kSize);
  const ImageRGBA image = render(scene, cell_settings(kSize, kSize, 4, pose)).albedo;
  for (const char* material : {"SingleSidedMaterial", "DoubleSidedMaterial", "TextureClampMaterialS",
                               "TextureClampMaterialT", "TextureRepeatMaterialS", "TextureRepeatMaterialT",
                               "TextureMirrorMaterialS", "TextureMirrorMaterialT"}) {
    std::vector<BBox3f> parts = components_of(scene, material_named(scene, material));
    ASSERT_GE(parts.size(), 2u) << material;
    std::sort(parts.begin(), parts.end(),
              [](const BBox3f& a, const BBox3f& b) { return centre_of(a).x < centre_of(b).x; });
    const BBox3f pass = parts.back();
    const BBox3f test = union_of({parts.begin(), parts.end() - 1});
    expect_cell_like(image, cell_pixels(pose, kSize, kSize, test), cell_pixels(pose, kSize, kSize, pass), material);
  }
}

// VertexColorTest: the upper row of checks is multiplied by red, green and blue COLOR_0, the lower row
// ("sample pass") by white; with COLOR_0 applied each upper check looks like the one below it.
TEST(KhronosConformance, VertexColorTestChecksMatchTheirSamplePass) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("VertexColorTest", scene);
  constexpr int kSize = 128;
  std::vector<BBox3f> checks;
  for (const BBox3f& part : components_of(scene, material_named(scene, "VC_Checks_Mat"))) {
    if (part.hi.x - part.lo.x < 1.f) checks.push_back(part);  // not the slab behind them
  }
  ASSERT_EQ(checks.size(), 6u);
  std::sort(checks.begin(), checks.end(), [](const BBox3f& a, const BBox3f& b) {
    const Vec3f ca = centre_of(a), cb = centre_of(b);
    return (ca.y > 0.f) != (cb.y > 0.f) ? ca.y > cb.y : ca.x < cb.x;  // upper row first, left to right
  });
  const CameraPose pose = front_camera(union_of(checks), kSize, kSize, 30.f, 1.2f);
  const ImageRGBA image = render(scene, cell_settings(kSize, kSize, 4, pose)).albedo;
  const char* names[] = {"red", "green", "blue"};
  for (size_t k = 0; k < 3; ++k) {
    expect_cell_like(image, cell_pixels(pose, kSize, kSize, checks[k]), cell_pixels(pose, kSize, kSize, checks[k + 3]),
                     std::string("the ") + names[k] + " check");
  }
}

// BoxVertexColors: a grey material (0.8) whose COLOR_0 colours the box; with COLOR_0 ignored it is plain grey.
TEST(KhronosConformance, BoxVertexColorsColourTheBox) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("BoxVertexColors", scene);
  ASSERT_EQ(scene.colors.size(), 4 * scene.mesh.positions.size());
  constexpr int kSize = 48;
  RenderSettings settings = cell_settings(kSize, kSize, 1, frame_bounds(scene.mesh.bounds()));
  settings.aovs = true;
  const RenderResult result = render(scene, settings);
  size_t covered = 0, coloured = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float* a = result.albedo.at(x, y);
      if (result.color.at(x, y)[3] < 1.f) continue;
      ++covered;
      // The albedo AOV is base colour x COLOR_0: never above the factor 0.8, and not grey.
      for (int c = 0; c < 3; ++c) EXPECT_LE(a[c], 0.8f + 1e-5f);
      coloured += std::max({a[0], a[1], a[2]}) - std::min({a[0], a[1], a[2]}) > 0.1f;
    }
  ASSERT_GT(covered, 100u);
  EXPECT_GT(double(coloured), 0.9 * double(covered)) << coloured << " of " << covered << " box pixels are coloured";
}

// UnlitTest: KHR_materials_unlit shows the base colour whatever the light: every pixel well inside an object
// is exactly its linear base colour, (1, 0.2176, 0) for the orange one and (0, 0.2176, 1) for the blue one.
TEST(KhronosConformance, UnlitTestObjectsShowTheirBaseColourUniformly) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("UnlitTest", scene);
  constexpr int kSize = 96;
  const CameraPose pose = front_camera(scene.mesh.bounds(), kSize, kSize, 30.f, 1.3f);
  const ImageRGBA image = render(scene, cell_settings(kSize, kSize, 2, pose)).color;
  for (const char* name : {"Orange", "Blue"}) {
    const int m = material_named(scene, name);
    const float* base = scene.materials[size_t(m)].base_color;
    const PixelRect r = cell_pixels(pose, kSize, kSize, union_of(components_of(scene, m)), 0.3f);
    ASSERT_GT(r.area(), 50) << name;
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x)
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(image.at(x, y)[c], base[c], 1e-5f) << name << " at " << x << ", " << y;
  }
}

// MultiUVTest: the emissive texture reads TEXCOORD_1. The render must equal that of the same scene with
// TEXCOORD_1's values moved into TEXCOORD_0 and the slot reading set 0, and differ from reading TEXCOORD_0.
TEST(KhronosConformance, MultiUvTestEmissiveTextureReadsTexcoord1) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("MultiUVTest", scene);
  ASSERT_EQ(scene.materials[0].emissive_texture.tex_coord, 1);
  ASSERT_FALSE(scene.extra_uvs.empty());
  constexpr int kSize = 64;
  RenderSettings settings = cell_settings(kSize, kSize, 2, scene.cameras.at(0));
  settings.environment = {0.f, 0.f, 0.f};  // emission alone
  settings.bounces = 0;
  RenderScene emissive_only = scene;
  emissive_only.materials[0].base_color_texture = {};
  const ImageRGBA image = render(emissive_only, settings).color;

  RenderScene moved = emissive_only;
  moved.uvs = moved.extra_uvs[0];
  moved.materials[0].emissive_texture.tex_coord = 0;
  EXPECT_TRUE(render_testing::bit_identical(image, render(moved, settings).color));

  RenderScene wrong_set = emissive_only;
  wrong_set.materials[0].emissive_texture.tex_coord = 0;
  const ImageRGBA wrong = render(wrong_set, settings).color;
  double difference = 0.0;
  for (size_t i = 0; i < image.pixels.size(); ++i) difference += std::fabs(image.pixels[i] - wrong.pixels[i]);
  EXPECT_GT(difference / double(kSize * kSize), 0.02);
}

/// Cells of TextureTransformTest: the quad of `material` (the shape's own material) and the markers whose
/// centres lie inside it.
struct TransformQuad {
  BBox3f quad;
  std::vector<std::pair<std::string, Vec3f>> markers;  ///< "Correct" / "NotSupported" / "Error", centre
};

TransformQuad transform_quad(const RenderScene& scene, const char* material) {
  TransformQuad q;
  q.quad = union_of(components_of(scene, material_named(scene, material)));
  for (const char* marker : {"Correct", "NotSupported", "Error"}) {
    for (const BBox3f& b : components_of(scene, material_named(scene, marker))) {
      const Vec3f c = centre_of(b);
      if (c.x > q.quad.lo.x - 0.1f && c.x < q.quad.hi.x + 0.1f && c.y > q.quad.lo.y - 0.1f && c.y < q.quad.hi.y + 0.1f) {
        q.markers.push_back({marker, c});
      }
    }
  }
  return q;
}

/// The share of dark (arrow) pixels in a 3x3 pixel box at `p`.
double dark_share_at(const CameraPose& pose, const ImageRGBA& image, const Vec3f& p) {
  float x, y;
  if (!project(pose, image.width, image.height, p, x, y)) return 0.0;
  int dark = 0, n = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int px = std::clamp(int(x) + dx, 0, image.width - 1), py = std::clamp(int(y) + dy, 0, image.height - 1);
      const float* c = image.at(px, py);
      dark += std::max({c[0], c[1], c[2]}) < 0.15f;
      ++n;
    }
  return double(dark) / n;
}

// TextureTransformTest: the top row shows the green "U", the blue "V" and the cyan "UV" quadrant of its
// texture (a yellow one means the offset was ignored); in the bottom row the arrow, rotated and scaled about
// the UV origin (the quad's top-left corner), points at the green "Correct" marker, not at the yellow "not
// supported" or red "error" ones.
TEST(KhronosConformance, TextureTransformTestOffsetsRotationAndScale) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("TextureTransformTest", scene);
  constexpr int kWidth = 192, kHeight = 128;
  const CameraPose pose = front_camera(scene.mesh.bounds(), kWidth, kHeight);
  const ImageRGBA image = render(scene, cell_settings(kWidth, kHeight, 4, pose)).albedo;
  struct Expected {
    const char* material;
    int dominant[2];  ///< channels that must each exceed twice the remaining one
  };
  for (const Expected& e : {Expected{"Offset U", {1, 1}}, Expected{"Offset V", {2, 2}}, Expected{"Offset UV", {1, 2}}}) {
    const BBox3f quad = union_of(components_of(scene, material_named(scene, e.material)));
    const CellLook look = look_of(image, cell_pixels(pose, kWidth, kHeight, quad, 0.15f));
    const std::string what = std::string(e.material) + ": " + describe(look);
    for (int c = 0; c < 3; ++c) {
      if (c == e.dominant[0] || c == e.dominant[1]) continue;
      EXPECT_GT(look.mean[e.dominant[0]], 2.0 * look.mean[c]) << what;
      EXPECT_GT(look.mean[e.dominant[1]], 2.0 * look.mean[c]) << what;
    }
  }
  for (const char* material : {"Rotation", "Scale", "All"}) {
    const TransformQuad q = transform_quad(scene, material);
    ASSERT_FALSE(q.markers.empty()) << material;
    const Vec3f origin{q.quad.lo.x, q.quad.hi.y, q.quad.hi.z};  // UV (0, 0): the top-left corner
    for (const auto& [marker, centre] : q.markers) {
      // Just short of the marker, on the line from the UV origin: the arrow's head when it points there.
      const Vec3f probe = origin + (centre - origin) * 0.85f;
      const double dark = dark_share_at(pose, image, probe);
      if (marker == "Correct") {
        EXPECT_GT(dark, 0.3) << material << ": the arrow does not reach the green marker";
      } else {
        EXPECT_LT(dark, 0.3) << material << ": the arrow points at the " << marker << " marker";
      }
    }
  }
}

// The renderer's culling and texture paths are its own, so every tracer gives the same image, bit for bit.
TEST(KhronosConformance, TextureSettingsTestIsIdenticalForAfraOursAndEmbree) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("TextureSettingsTest", scene);
  constexpr int kSize = 64;
  const CameraPose pose = front_camera(scene.mesh.bounds(), kSize, kSize);
  const ImageRGBA ours = render(scene, cell_settings(kSize, kSize, 2, pose, "ours")).color;
  for (const char* method : {"afra", "embree"}) {
    EXPECT_TRUE(render_testing::bit_identical(ours, render(scene, cell_settings(kSize, kSize, 2, pose, method)).color))
        << method;
  }
}

}  // namespace
}  // namespace dacrt
