#pragma once
// Bilinear lookups with repeat wrapping, for the environment map (latitude-longitude, clamped at the poles).
// Material textures go through texture_lookup.h, which applies their glTF samplers and mip levels.

#include <array>
#include <cmath>

#include "image/image.h"

namespace dacrt {

using Rgba = std::array<float, 4>;

/// The texel centres sit at (i + 0.5) / width; a UV between them blends the four neighbours, wrapping at every
/// border (or, with clamp_v, clamping at the top and bottom rows: the poles of a latitude-longitude map).
/// Non-finite UVs read texel (0, 0) rather than producing NaN.
inline Rgba sample_bilinear(const ImageRGBA& image, float u, float v, bool clamp_v = false) {
  if (!std::isfinite(u) || !std::isfinite(v)) u = v = 0.f;
  const float x = u * float(image.width) - 0.5f;
  const float y = v * float(image.height) - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const float tx = x - fx, ty = y - fy;
  // fmod first, so that huge UVs (1e9) stay in int range before the cast.
  auto wrap = [](float c, int n) {
    const float r = std::fmod(c, float(n));
    int i = static_cast<int>(r < 0.f ? r + float(n) : r);
    return i >= n ? i - n : i;
  };
  const int x0 = wrap(fx, image.width);
  const int x1 = x0 + 1 == image.width ? 0 : x0 + 1;
  int y0, y1;
  if (clamp_v) {
    y0 = fy < 0.f ? 0 : (fy >= float(image.height - 1) ? image.height - 1 : static_cast<int>(fy));
    y1 = fy < 0.f ? 0 : (y0 + 1 < image.height ? y0 + 1 : y0);
  } else {
    y0 = wrap(fy, image.height);
    y1 = y0 + 1 == image.height ? 0 : y0 + 1;
  }
  const float* a = image.at(x0, y0);
  const float* b = image.at(x1, y0);
  const float* c = image.at(x0, y1);
  const float* d = image.at(x1, y1);
  Rgba out;
  for (int k = 0; k < 4; ++k) {
    const float top = a[k] + (b[k] - a[k]) * tx;
    const float bottom = c[k] + (d[k] - c[k]) * tx;
    out[k] = top + (bottom - top) * ty;
  }
  return out;
}

}  // namespace dacrt
