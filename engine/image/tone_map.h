#pragma once
// The preview's display transform: linear radiance -> exposure -> Reinhard -> sRGB -> 8 bits. Header-only so
// that tests (and any on-screen preview) apply exactly the curve write_png_preview writes.

#include <cmath>
#include <cstdint>

namespace dacrt {

/// Reinhard's global operator L / (1 + L) (Reinhard et al. 2002, "Photographic Tone Reproduction for Digital
/// Images", eq. 3), applied per channel: [0, inf] -> [0, 1].
inline float reinhard(float x) { return std::isinf(x) ? 1.f : x / (1.f + x); }

/// The sRGB opto-electronic transfer function of IEC 61966-2-1 (linear 0.0031308 -> 0.04045), on [0, 1].
inline float srgb_oetf(float linear) {
  return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.f / 2.4f) - 0.055f;
}

/// One channel of the preview: `scale` is 2^exposure_stops. Negative values and NaN show as black (a NaN must
/// not turn into an arbitrary byte), +inf as white.
inline uint8_t preview_byte(float linear, float scale) {
  const float x = linear * scale;
  if (!(x > 0.f)) return 0;
  const float encoded = srgb_oetf(reinhard(x));
  return static_cast<uint8_t>(std::lround(std::fmin(encoded, 1.f) * 255.f));
}

}  // namespace dacrt
