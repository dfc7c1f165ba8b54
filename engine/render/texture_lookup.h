#pragma once
// glTF texture sampling (glTF 2.0 "Samplers"): the wrap modes, NEAREST / LINEAR filtering within a level, and
// mip-mapped minification driven by the UV footprint of a pixel, as pbrt-v4's MIPMap does for its trilinear
// filter (src/pbrt/util/mipmap.cpp): the level is log2 of the footprint's width in texels, and *_MIPMAP_LINEAR
// blends the two nearest levels. glTF UVs have their origin at the top-left of the image (spec 3.7.2.1), which
// is row 0 of an ImageRGBA.

#include <vector>

#include "image/image.h"
#include "render/texture_sampler.h"
#include "scene/render_scene.h"

namespace dacrt {

/// A texture and its coarser levels, each half the size of the one before, down to 1x1 (built once per
/// render, before any thread samples it; read-only afterwards).
class MipPyramid {
 public:
  MipPyramid() = default;
  /// `base` must outlive the pyramid. With `mipmaps` false only the base level exists.
  MipPyramid(const ImageRGBA& base, bool mipmaps);
  int levels() const { return 1 + int(coarser_.size()); }
  const ImageRGBA& level(int i) const { return i == 0 ? *base_ : coarser_[size_t(i) - 1]; }

 private:
  const ImageRGBA* base_ = nullptr;
  std::vector<ImageRGBA> coarser_;
};

/// How UV changes from one pixel to the next (camera-ray differentials); all zero: no footprint, so the
/// finest level is read with the magnification filter.
struct UvDerivatives {
  float dudx = 0.f, dvdx = 0.f, dudy = 0.f, dvdy = 0.f;
};

/// Texel index i of a row or column of n texels under `wrap` (OpenGL's rules, which glTF adopts).
int wrap_texel(int i, int n, TextureWrap wrap);

/// One level, filtered with `filter`: NEAREST reads the texel that contains (u, v); LINEAR blends the four
/// texels around it, their centres at (i + 0.5) / width. Non-finite UVs read (0, 0).
Rgba sample_level(const ImageRGBA& image, float u, float v, TextureWrap wrap_s, TextureWrap wrap_t,
                  TextureFilter filter);

/// The mip level (fractional) a footprint asks for: log2 of its width in texels of level 0, the larger of
/// the two pixel steps (pbrt-v4's isotropic width); negative means magnification.
float mip_level_of(const UvDerivatives& d, int width, int height);

/// The sampler applied at (u, v) with the footprint `d`: magnification (level <= 0) uses `mag` on level 0;
/// minification uses `min` on level 0 without mipmaps, else on the nearest level or blended between the two
/// nearest (between_levels), the level clamped to the pyramid.
Rgba sample_texture(const MipPyramid& texture, const TextureSampling& sampling, float u, float v,
                    const UvDerivatives& d);

}  // namespace dacrt
