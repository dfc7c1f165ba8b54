// The Khronos models of alpha modes and UV orientation, judged against their own textures: a front view's
// albedo AOV over each test quad must show the part of the texture its UVs select — all of it for OPAQUE,
// only texels with alpha >= alphaCutoff for MASK (AlphaBlendModeTest), the named corner of the template for
// TextureCoordinateTest (a flipped v shows the wrong corner).

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "render/khronos/khronos_cells.h"
#include "render/render_test_support.h"
#include "render/renderer.h"

namespace dacrt {
namespace {

using namespace khronos_testing;

/// AlphaBlendModeTest's stripes are saturated blue and yellow; the bed behind them and the black border are not.
bool striped(const float* c) {
  const float hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
  return hi > 0.1f && (hi - lo) > 0.4f * hi;
}

/// The share of the texels inside UV bounds `uv` (shrunk by `inset` per side) that are striped and, when
/// `cutoff` > 0, have alpha >= cutoff.
double texture_share(const ImageRGBA& tex, const BBox3f& uv, float inset, float cutoff) {
  const float du = (uv.hi.x - uv.lo.x) * inset, dv = (uv.hi.y - uv.lo.y) * inset;
  const int x0 = int((uv.lo.x + du) * float(tex.width)), x1 = int((uv.hi.x - du) * float(tex.width));
  const int y0 = int((uv.lo.y + dv) * float(tex.height)), y1 = int((uv.hi.y - dv) * float(tex.height));
  double hits = 0, all = 0;
  for (int y = std::max(0, y0); y < std::min(tex.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(tex.width, x1); ++x) {
      const float* t = tex.at(x, y);
      hits += striped(t) && (cutoff <= 0.f || t[3] >= cutoff);
      ++all;
    }
  return all > 0 ? hits / all : 0.0;
}

double image_share(const ImageRGBA& image, const PixelRect& r) {
  double hits = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) hits += striped(image.at(x, y));
  return r.area() > 0 ? hits / r.area() : 0.0;
}

TEST(KhronosConformance, AlphaBlendModeTestOpaqueIgnoresAlphaAndMaskCutsAtItsCutoff) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("AlphaBlendModeTest", scene);
  constexpr int kWidth = 480, kHeight = 128;
  constexpr float kInset = 0.08f;
  struct Case {
    const char* material;
    float cutoff;  ///< 0: opaque, alpha ignored
  };
  for (const Case c : {Case{"MatOpaque", 0.f}, Case{"MatCutoff25", 0.25f}, Case{"MatCutoffDefault", 0.5f},
                       Case{"MatCutoff75", 0.75f}}) {
    const int m = material_named(scene, c.material);
    const Material& material = scene.materials[size_t(m)];
    ASSERT_TRUE(material.base_color_texture.present()) << c.material;
    if (c.cutoff > 0.f) {
      EXPECT_FLOAT_EQ(material.alpha_cutoff, c.cutoff) << c.material;
    }
    // The tall quad of the material (MatOpaque also has the decals and arrow marks).
    BBox3f quad;
    for (const BBox3f& part : components_of(scene, m)) {
      if (part.hi.y - part.lo.y > quad.hi.y - quad.lo.y || quad.lo.x > quad.hi.x) quad = part;
    }
    ASSERT_GT(quad.hi.y - quad.lo.y, 1.5f) << c.material;
    const CameraPose pose = front_camera(quad, kWidth, kHeight, 20.f, 1.1f);
    const ImageRGBA albedo = render(scene, cell_settings(kWidth, kHeight, 4, pose)).albedo;
    // UV bounds of the quad alone: its material's other parts read other texels, so take its corners' UVs.
    BBox3f uv;
    for (size_t t = 0; t < scene.mesh.triangle_count(); ++t) {
      if (int(scene.triangle_material[t]) != m) continue;
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        const Vec3f p = scene.mesh.vertex(t, k);
        inside = inside && p.y >= quad.lo.y - 1e-4f && p.y <= quad.hi.y + 1e-4f && p.x >= quad.lo.x - 1e-4f &&
                 p.x <= quad.hi.x + 1e-4f && p.z >= quad.lo.z - 1e-4f && p.z <= quad.hi.z + 1e-4f;
      }
      if (!inside) continue;
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = scene.mesh.indices[3 * t + size_t(k)];
        uv.extend(Vec3f{scene.uvs[2 * v], scene.uvs[2 * v + 1], 0.f});
      }
    }
    const ImageRGBA& texture = scene.textures[size_t(material.base_color_texture.texture)];
    const double want = texture_share(texture, uv, kInset, c.cutoff);
    const double got = image_share(albedo, cell_pixels(pose, kWidth, kHeight, quad, kInset));
    EXPECT_NEAR(got, want, 0.05) << c.material << ": striped share of the rendered quad vs its texture";
    if (c.cutoff > 0.f) {
      EXPECT_LT(want, texture_share(texture, uv, kInset, 0.f) - 0.1) << c.material << ": the cutoff must matter";
    }
  }
}

/// Where the dark pixels of a rectangle are: their share, and their centroid as fractions of the rectangle
/// (x right, y down). Dark: the brightest channel under half of `white`.
struct Darkness {
  double share = 0, x = 0, y = 0;
};

Darkness darkness(const ImageRGBA& image, const PixelRect& r, float white) {
  Darkness d;
  double n = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const float* p = image.at(x, y);
      if (std::max({p[0], p[1], p[2]}) >= 0.5f * white) continue;
      d.x += (x + 0.5 - r.x0) / (r.x1 - r.x0);
      d.y += (y + 0.5 - r.y0) / (r.y1 - r.y0);
      ++n;
    }
  if (n > 0) d.x /= n, d.y /= n;
  d.share = r.area() > 0 ? n / r.area() : 0.0;
  return d;
}

TEST(KhronosConformance, TextureCoordinateTestEachQuadShowsItsCornerOfTheTemplate) {
  DACRT_LOAD_KHRONOS_MODEL_OR_SKIP("TextureCoordinateTest", scene);
  constexpr int kSize = 192;
  const CameraPose pose = front_camera(scene.mesh.bounds(), kSize, kSize, 30.f, 1.05f);
  const ImageRGBA albedo = render(scene, cell_settings(kSize, kSize, 4, pose)).albedo;
  struct Quad {
    const char* material;
    bool top, left;  ///< where the quad sits in the model, and the template corner its UVs must select
  };
  for (const Quad q : {Quad{"TopLeftMat", true, true}, Quad{"TopRightMat", true, false},
                       Quad{"BottomLeftMat", false, true}, Quad{"BottomRightMat", false, false}}) {
    const int m = material_named(scene, q.material);
    const Material& material = scene.materials[size_t(m)];
    ASSERT_TRUE(material.base_color_texture.present()) << q.material;
    const std::vector<BBox3f> parts = components_of(scene, m);
    ASSERT_EQ(parts.size(), 1u) << q.material;
    const BBox3f& quad = parts[0];
    const BBox3f all = scene.mesh.bounds();
    const Vec3f c = (quad.lo + quad.hi) * 0.5f, centre = (all.lo + all.hi) * 0.5f;
    EXPECT_EQ(c.y > centre.y, q.top) << q.material;
    EXPECT_EQ(c.x < centre.x, q.left) << q.material;
    // glTF UVs: (0, 0) is the image's top-left texel (glTF 2.0, "Images"), so the top-left quad reads u, v < 0.5.
    const BBox3f uv = uv_bounds_of(scene, m);
    EXPECT_EQ(uv.hi.y <= 0.5f, q.top) << q.material << " reads v in " << uv.lo.y << ".." << uv.hi.y;
    EXPECT_EQ(uv.hi.x <= 0.5f, q.left) << q.material << " reads u in " << uv.lo.x << ".." << uv.hi.x;
    // The template is grey marks on white (the colour is the factor): the rendered quad's dark pixels must sit
    // where the dark texels of its UV region do, as fractions of the quad from its top-left corner (the
    // checkered corner and the label of the named corner; a flipped u or v moves them across).
    const ImageRGBA& tex = scene.textures[size_t(material.base_color_texture.texture)];
    const Darkness want = darkness(
        tex, PixelRect{int(uv.lo.x * float(tex.width)), int(uv.lo.y * float(tex.height)),
                       int(uv.hi.x * float(tex.width)), int(uv.hi.y * float(tex.height))},
        1.f);
    const Darkness got = darkness(albedo, cell_pixels(pose, kSize, kSize, quad, 0.0f),
                                  std::max({material.base_color[0], material.base_color[1], material.base_color[2]}));
    const std::string both = std::string(q.material) + ": dark share " + std::to_string(got.share) + " at (" +
                             std::to_string(got.x) + ", " + std::to_string(got.y) + "), its texels " +
                             std::to_string(want.share) + " at (" + std::to_string(want.x) + ", " +
                             std::to_string(want.y) + ")";
    EXPECT_GT(want.share, 0.03) << both;
    EXPECT_NEAR(got.share, want.share, 0.03) << both;
    EXPECT_NEAR(got.x, want.x, 0.1) << both;
    EXPECT_NEAR(got.y, want.y, 0.1) << both;
    // A flip would move the centroid across the middle: the named corner's marks are off-centre toward it.
    EXPECT_EQ(want.y < 0.5, q.top) << both;
    EXPECT_EQ(want.x < 0.5, q.left) << both;
  }
}

}  // namespace
}  // namespace dacrt
