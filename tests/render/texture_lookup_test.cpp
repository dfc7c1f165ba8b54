// Texture sampling (engine/render/texture_lookup.h): the glTF wrap modes, NEAREST and LINEAR filtering, the
// mip level of a footprint and trilinear blending, against values worked out by hand from tiny images.

#include <gtest/gtest.h>

#include <cmath>

#include "image/image_downsample.h"
#include "render/texture_lookup.h"
#include "scene/uv_transform.h"

namespace dacrt {
namespace {

/// A width x height image whose red channel is `values` (row-major), alpha 1.
ImageRGBA red_image(int width, int height, const std::vector<float>& values) {
  ImageRGBA image(width, height);
  for (size_t i = 0; i < values.size(); ++i) {
    image.pixels[4 * i] = values[i];
    image.pixels[4 * i + 3] = 1.f;
  }
  return image;
}

float red(const ImageRGBA& image, float u, float v, TextureWrap wrap, TextureFilter filter) {
  return sample_level(image, u, v, wrap, wrap, filter)[0];
}

TEST(TextureWrap, RepeatTakesTheIndexModuloTheSize) {
  EXPECT_EQ(wrap_texel(0, 4, TextureWrap::repeat), 0);
  EXPECT_EQ(wrap_texel(4, 4, TextureWrap::repeat), 0);
  EXPECT_EQ(wrap_texel(5, 4, TextureWrap::repeat), 1);
  EXPECT_EQ(wrap_texel(-1, 4, TextureWrap::repeat), 3);
  EXPECT_EQ(wrap_texel(-9, 4, TextureWrap::repeat), 3);
}

TEST(TextureWrap, ClampToEdgeHoldsTheBorderTexel) {
  EXPECT_EQ(wrap_texel(-1, 4, TextureWrap::clamp_to_edge), 0);
  EXPECT_EQ(wrap_texel(-100, 4, TextureWrap::clamp_to_edge), 0);
  EXPECT_EQ(wrap_texel(2, 4, TextureWrap::clamp_to_edge), 2);
  EXPECT_EQ(wrap_texel(4, 4, TextureWrap::clamp_to_edge), 3);
  EXPECT_EQ(wrap_texel(99, 4, TextureWrap::clamp_to_edge), 3);
}

TEST(TextureWrap, MirroredRepeatReversesEverySecondCopy) {
  // Texels 0 1 2 3 | 3 2 1 0 | 0 1 2 3 ... and, to the left, 0 1 2 3 mirrored: -1 -> 0, -4 -> 3, -5 -> 3.
  const int expected[] = {0, 1, 2, 3, 3, 2, 1, 0, 0, 1};
  for (int i = 0; i < 10; ++i) EXPECT_EQ(wrap_texel(i, 4, TextureWrap::mirrored_repeat), expected[i]) << i;
  EXPECT_EQ(wrap_texel(-1, 4, TextureWrap::mirrored_repeat), 0);
  EXPECT_EQ(wrap_texel(-2, 4, TextureWrap::mirrored_repeat), 1);
  EXPECT_EQ(wrap_texel(-4, 4, TextureWrap::mirrored_repeat), 3);
  EXPECT_EQ(wrap_texel(-5, 4, TextureWrap::mirrored_repeat), 3);
}

TEST(TextureFilter, NearestReadsTheTexelThatContainsTheUv) {
  const ImageRGBA image = red_image(2, 1, {0.f, 1.f});
  EXPECT_EQ(red(image, 0.49f, 0.5f, TextureWrap::repeat, TextureFilter::nearest), 0.f);
  EXPECT_EQ(red(image, 0.51f, 0.5f, TextureWrap::repeat, TextureFilter::nearest), 1.f);
  // u = 1.2 is texel 2.4: texel 0 repeated, texel 1 clamped, texel 1 mirrored (the second copy runs 1, 0).
  EXPECT_EQ(red(image, 1.2f, 0.5f, TextureWrap::repeat, TextureFilter::nearest), 0.f);
  EXPECT_EQ(red(image, 1.2f, 0.5f, TextureWrap::clamp_to_edge, TextureFilter::nearest), 1.f);
  EXPECT_EQ(red(image, 1.2f, 0.5f, TextureWrap::mirrored_repeat, TextureFilter::nearest), 1.f);
  EXPECT_EQ(red(image, 1.8f, 0.5f, TextureWrap::mirrored_repeat, TextureFilter::nearest), 0.f);
}

TEST(TextureFilter, LinearBlendsTheNeighboursAcrossTheBorderByTheWrapMode) {
  const ImageRGBA image = red_image(2, 1, {0.f, 1.f});
  // Between the texel centres 0.25 and 0.75: a straight blend.
  EXPECT_FLOAT_EQ(red(image, 0.5f, 0.5f, TextureWrap::repeat, TextureFilter::linear), 0.5f);
  EXPECT_FLOAT_EQ(red(image, 0.375f, 0.5f, TextureWrap::repeat, TextureFilter::linear), 0.25f);
  // u = 0 lies halfway between texel -1 and texel 0: repeat blends texel 1 with 0, clamp and mirror texel 0
  // with itself.
  EXPECT_FLOAT_EQ(red(image, 0.f, 0.5f, TextureWrap::repeat, TextureFilter::linear), 0.5f);
  EXPECT_FLOAT_EQ(red(image, 0.f, 0.5f, TextureWrap::clamp_to_edge, TextureFilter::linear), 0.f);
  EXPECT_FLOAT_EQ(red(image, 0.f, 0.5f, TextureWrap::mirrored_repeat, TextureFilter::linear), 0.f);
  // u = 1: texel 1 with texel 2, which is 0 repeated and 1 clamped or mirrored.
  EXPECT_FLOAT_EQ(red(image, 1.f, 0.5f, TextureWrap::repeat, TextureFilter::linear), 0.5f);
  EXPECT_FLOAT_EQ(red(image, 1.f, 0.5f, TextureWrap::clamp_to_edge, TextureFilter::linear), 1.f);
  EXPECT_FLOAT_EQ(red(image, 1.f, 0.5f, TextureWrap::mirrored_repeat, TextureFilter::linear), 1.f);
}

TEST(TextureFilter, WrapSAndWrapTApplyToTheirOwnAxis) {
  const ImageRGBA image = red_image(2, 2, {0.f, 1.f, 0.5f, 0.25f});
  // (1.2, 1.2): s clamps to column 1, t repeats to row 0.
  EXPECT_EQ(sample_level(image, 1.2f, 1.2f, TextureWrap::clamp_to_edge, TextureWrap::repeat, TextureFilter::nearest)[0],
            1.f);
  EXPECT_EQ(sample_level(image, 1.2f, 1.2f, TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureFilter::nearest)[0],
            0.5f);
}

TEST(TextureFilter, HugeAndNonFiniteUvsStayInRange) {
  const ImageRGBA image = red_image(2, 1, {0.f, 1.f});
  for (TextureWrap wrap : {TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureWrap::mirrored_repeat}) {
    for (float u : {1e9f, -1e9f, 3e38f, NAN, INFINITY}) {
      const float r = red(image, u, 0.5f, wrap, TextureFilter::linear);
      EXPECT_TRUE(r >= 0.f && r <= 1.f) << u;
    }
  }
  EXPECT_EQ(red(image, 1e9f, 0.5f, TextureWrap::clamp_to_edge, TextureFilter::nearest), 1.f);
  EXPECT_EQ(red(image, -1e9f, 0.5f, TextureWrap::clamp_to_edge, TextureFilter::nearest), 0.f);
}

TEST(MipLevels, DownsamplingAveragesEach2x2Block) {
  const ImageRGBA image = red_image(4, 2, {0.f, 1.f, 0.2f, 0.2f, 1.f, 0.f, 0.6f, 0.2f});
  const ImageRGBA half = downsample_half(image);
  ASSERT_EQ(half.width, 2);
  ASSERT_EQ(half.height, 1);
  EXPECT_NEAR(half.at(0, 0)[0], 0.5f, 1e-6f);
  EXPECT_NEAR(half.at(1, 0)[0], 0.3f, 1e-6f);
  EXPECT_NEAR(half.at(0, 0)[3], 1.f, 1e-6f);
  const MipPyramid pyramid(image, true);
  ASSERT_EQ(pyramid.levels(), 3);  // 4x2, 2x1, 1x1
  EXPECT_NEAR(pyramid.level(2).at(0, 0)[0], 0.4f, 1e-6f);
  EXPECT_EQ(MipPyramid(image, false).levels(), 1);
}

TEST(MipLevels, TheLevelIsLog2OfTheFootprintInTexels) {
  EXPECT_FLOAT_EQ(mip_level_of({1.f / 64.f, 0.f, 0.f, 1.f / 64.f}, 64, 64), 0.f);
  EXPECT_FLOAT_EQ(mip_level_of({0.f, 0.f, 0.f, 4.f / 64.f}, 64, 64), 2.f);
  // The larger step decides (pbrt-v4's isotropic width), each axis in its own texels.
  EXPECT_FLOAT_EQ(mip_level_of({8.f / 256.f, 0.f, 0.f, 1.f / 64.f}, 256, 64), 3.f);
  EXPECT_LT(mip_level_of({}, 64, 64), 0.f);  // no footprint: magnification
}

TEST(MipLevels, TrilinearBlendsTheTwoNearestLevels) {
  // A 4x4 checker of 0 and 1: level 0 at a texel centre is that texel, every coarser level is 0.5.
  std::vector<float> checker;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) checker.push_back(float((x + y) % 2));
  const ImageRGBA image = red_image(4, 4, checker);
  const MipPyramid pyramid(image, true);
  TextureSampling s;  // linear within levels, mipmaps, linear between levels
  const float u = 0.125f, v = 0.125f;  // the centre of texel (0, 0), whose value is 0
  const float step = std::sqrt(2.f) / 4.f;  // 1.414 texels of level 0: level 0.5
  const UvDerivatives half_level{step, 0.f, 0.f, step};
  EXPECT_NEAR(sample_texture(pyramid, s, u, v, {})[0], 0.f, 1e-6f);  // magnification: level 0
  EXPECT_NEAR(sample_texture(pyramid, s, u, v, half_level)[0], 0.25f, 1e-5f);
  EXPECT_NEAR(sample_texture(pyramid, s, u, v, {1.f, 0.f, 0.f, 1.f})[0], 0.5f, 1e-5f);  // past the last level
  // *_MIPMAP_NEAREST picks one level: 0.4 rounds to level 0, 0.6 to level 1.
  s.between_levels = TextureFilter::nearest;
  const float l04 = std::exp2(0.4f) / 4.f, l06 = std::exp2(0.6f) / 4.f;
  EXPECT_NEAR(sample_texture(pyramid, s, u, v, {l04, 0.f, 0.f, 0.f})[0], 0.f, 1e-6f);
  EXPECT_NEAR(sample_texture(pyramid, s, u, v, {l06, 0.f, 0.f, 0.f})[0], 0.5f, 1e-6f);
  // Without mipmaps minification reads level 0 with the min filter.
  s.mipmaps = false;
  EXPECT_NEAR(sample_texture(pyramid, s, u, v, half_level)[0], 0.f, 1e-6f);
}

TEST(MipLevels, MagnificationAndMinificationUseTheirOwnFilters) {
  const ImageRGBA image = red_image(2, 1, {0.f, 1.f});
  const MipPyramid pyramid(image, false);
  TextureSampling s;
  s.mag = TextureFilter::nearest;
  s.min = TextureFilter::linear;
  s.mipmaps = false;
  EXPECT_EQ(sample_texture(pyramid, s, 0.375f, 0.5f, {})[0], 0.f);  // nearest
  EXPECT_FLOAT_EQ(sample_texture(pyramid, s, 0.375f, 0.5f, {2.f, 0.f, 0.f, 0.f})[0], 0.25f);  // linear
}

TEST(UvTransformMatrix, OffsetRotationAndScaleAsTheExtensionDefinesThem) {
  float u = 0.f, v = 0.f;
  make_uv_transform(0.5f, 0.25f, 0.f, 1.f, 1.f).apply(u, v);
  EXPECT_FLOAT_EQ(u, 0.5f);
  EXPECT_FLOAT_EQ(v, 0.25f);
  u = 1.f, v = 1.f;
  make_uv_transform(0.f, 0.f, 0.f, 2.f, 3.f).apply(u, v);
  EXPECT_FLOAT_EQ(u, 2.f);
  EXPECT_FLOAT_EQ(v, 3.f);
  // Rotation by r: (1, 0) -> (cos r, -sin r) and (0, 1) -> (sin r, cos r).
  const float r = 0.3926991f;  // 22.5 degrees, TextureTransformTest's rotation
  u = 1.f, v = 0.f;
  make_uv_transform(0.f, 0.f, r, 1.f, 1.f).apply(u, v);
  EXPECT_NEAR(u, std::cos(r), 1e-6f);
  EXPECT_NEAR(v, -std::sin(r), 1e-6f);
  u = 0.f, v = 1.f;
  make_uv_transform(0.f, 0.f, r, 1.f, 1.f).apply(u, v);
  EXPECT_NEAR(u, std::sin(r), 1e-6f);
  EXPECT_NEAR(v, std::cos(r), 1e-6f);
  // All three: scale first, then rotate, then offset: (1, 0) -> offset + 1.5 (cos, -sin).
  u = 1.f, v = 0.f;
  make_uv_transform(-0.2f, -0.1f, 0.3f, 1.5f, 1.5f).apply(u, v);
  EXPECT_NEAR(u, -0.2f + 1.5f * std::cos(0.3f), 1e-6f);
  EXPECT_NEAR(v, -0.1f - 1.5f * std::sin(0.3f), 1e-6f);
  // Differences take the linear part only.
  float du = 1.f, dv = 0.f;
  make_uv_transform(0.7f, 0.7f, 0.f, 2.f, 1.f).apply_to_difference(du, dv);
  EXPECT_FLOAT_EQ(du, 2.f);
  EXPECT_FLOAT_EQ(dv, 0.f);
}

}  // namespace
}  // namespace dacrt
