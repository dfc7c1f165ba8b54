#include "render/texture_lookup.h"

#include <algorithm>
#include <cmath>

#include "image/image_downsample.h"

namespace dacrt {

MipPyramid::MipPyramid(const ImageRGBA& base, bool mipmaps) : base_(&base) {
  if (!mipmaps) return;
  const ImageRGBA* previous = &base;
  while (previous->width > 1 || previous->height > 1) {
    coarser_.push_back(downsample_half(*previous));
    previous = &coarser_.back();
  }
}

int wrap_texel(int i, int n, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::clamp_to_edge:
      return i < 0 ? 0 : (i >= n ? n - 1 : i);
    case TextureWrap::mirrored_repeat: {
      // Period 2n: the first copy as stored, the second mirrored (texel n-1 again, then n-2, ...).
      int j = i % (2 * n);
      if (j < 0) j += 2 * n;
      return j < n ? j : 2 * n - 1 - j;
    }
    case TextureWrap::repeat:
      break;
  }
  const int j = i % n;
  return j < 0 ? j + n : j;
}

namespace {

/// floor(c) as an int that stays in range for huge coordinates: reduced modulo the wrap's period first
/// (which changes nothing for repeat and mirror, whose periods divide it, and clamp saturates anyway).
int texel_floor(float c, int n, float& fraction) {
  const float f = std::floor(c);
  fraction = c - f;
  const float period = float(2 * n);
  if (std::fabs(f) < 1e7f) return int(f);
  float r = std::fmod(f, period);
  // Clamp-to-edge keeps the side the coordinate was on.
  return int(r) + (f < 0.f ? -2 * n : 2 * n);
}

}  // namespace

Rgba sample_level(const ImageRGBA& image, float u, float v, TextureWrap wrap_s, TextureWrap wrap_t,
                  TextureFilter filter) {
  const int w = image.width, h = image.height;
  // Coordinates whose texel position overflows (|u| near FLT_MAX) are as unusable as NaN: texel (0, 0).
  if (!std::isfinite(u * float(w)) || !std::isfinite(v * float(h))) u = v = 0.f;
  Rgba out;
  float fx, fy;
  if (filter == TextureFilter::nearest) {
    const int x = wrap_texel(texel_floor(u * float(w), w, fx), w, wrap_s);
    const int y = wrap_texel(texel_floor(v * float(h), h, fy), h, wrap_t);
    const float* p = image.at(x, y);
    for (int k = 0; k < 4; ++k) out[size_t(k)] = p[k];
    return out;
  }
  const int ix = texel_floor(u * float(w) - 0.5f, w, fx);
  const int iy = texel_floor(v * float(h) - 0.5f, h, fy);
  const int x0 = wrap_texel(ix, w, wrap_s), x1 = wrap_texel(ix + 1, w, wrap_s);
  const int y0 = wrap_texel(iy, h, wrap_t), y1 = wrap_texel(iy + 1, h, wrap_t);
  const float* a = image.at(x0, y0);
  const float* b = image.at(x1, y0);
  const float* c = image.at(x0, y1);
  const float* d = image.at(x1, y1);
  for (int k = 0; k < 4; ++k) {
    const float top = a[k] + (b[k] - a[k]) * fx;
    const float bottom = c[k] + (d[k] - c[k]) * fx;
    out[size_t(k)] = top + (bottom - top) * fy;
  }
  return out;
}

float mip_level_of(const UvDerivatives& d, int width, int height) {
  const float w = float(width), h = float(height);
  const float footprint = std::max({std::fabs(d.dudx) * w, std::fabs(d.dvdx) * h, std::fabs(d.dudy) * w,
                                    std::fabs(d.dvdy) * h});
  if (!(footprint > 0.f) || !std::isfinite(footprint)) return footprint > 0.f ? 1e9f : -1e9f;
  return std::log2(footprint);
}

Rgba sample_texture(const MipPyramid& texture, const TextureSampling& s, float u, float v, const UvDerivatives& d) {
  const ImageRGBA& base = texture.level(0);
  const float level = mip_level_of(d, base.width, base.height);
  if (!(level > 0.f)) return sample_level(base, u, v, s.wrap_s, s.wrap_t, s.mag);
  if (!s.mipmaps || texture.levels() == 1) return sample_level(base, u, v, s.wrap_s, s.wrap_t, s.min);
  const float top = float(texture.levels() - 1);
  const float clamped = std::min(level, top);
  if (s.between_levels == TextureFilter::nearest) {
    return sample_level(texture.level(int(std::lround(clamped))), u, v, s.wrap_s, s.wrap_t, s.min);
  }
  const int lo = int(std::floor(clamped));
  const float t = clamped - float(lo);
  const Rgba a = sample_level(texture.level(lo), u, v, s.wrap_s, s.wrap_t, s.min);
  if (t == 0.f) return a;
  const Rgba b = sample_level(texture.level(lo + 1), u, v, s.wrap_s, s.wrap_t, s.min);
  Rgba out;
  for (size_t k = 0; k < 4; ++k) out[k] = a[k] + (b[k] - a[k]) * t;
  return out;
}

}  // namespace dacrt
