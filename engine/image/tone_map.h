#pragma once
// The preview's display transform: linear radiance -> exposure -> view transform -> sRGB -> 8 bits. Header-only
// so that tests (and any on-screen preview) apply exactly the curve write_png_preview writes.

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dacrt {

/// How scene radiance becomes display values in [0, 1] before the sRGB encoding.
enum class ViewTransform {
  standard,  ///< clamped: radiance 1 is white (Blender's and Mitsuba's "Standard"), what a sky of 1 should show
  filmic,    ///< ACES filmic (Narkowicz's fit of the RRT + ODT): a toe and a shoulder that keep highlights
  reinhard,  ///< Reinhard's L / (1 + L): never clips, but radiance 1 shows as mid grey
};

/// Reinhard's global operator L / (1 + L) (Reinhard et al. 2002, "Photographic Tone Reproduction for Digital
/// Images", eq. 3), applied per channel: [0, inf] -> [0, 1].
inline float reinhard(float x) { return std::isinf(x) ? 1.f : x / (1.f + x); }

/// K. Narkowicz, "ACES Filmic Tone Mapping Curve" (2016): x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14),
/// clamped to [0, 1]; 1 -> 0.80, saturating to white near 10.
inline float aces_filmic(float x) {
  if (std::isinf(x)) return 1.f;
  const float y = x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f);
  return std::fmin(std::fmax(y, 0.f), 1.f);
}

/// The sRGB opto-electronic transfer function of IEC 61966-2-1 (linear 0.0031308 -> 0.04045), on [0, 1].
inline float srgb_oetf(float linear) {
  return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.f / 2.4f) - 0.055f;
}

inline float view_transform(float x, ViewTransform view) {
  switch (view) {
    case ViewTransform::standard: return std::fmin(x, 1.f);
    case ViewTransform::filmic: return aces_filmic(x);
    case ViewTransform::reinhard: return reinhard(x);
  }
  return std::fmin(x, 1.f);
}

/// One channel of the preview: `scale` is 2^exposure_stops. Negative values and NaN show as black (a NaN must
/// not turn into an arbitrary byte), +inf as white.
inline uint8_t preview_byte(float linear, float scale, ViewTransform view = ViewTransform::standard) {
  const float x = linear * scale;
  if (!(x > 0.f)) return 0;
  const float encoded = srgb_oetf(view_transform(x, view));
  return static_cast<uint8_t>(std::lround(std::fmin(encoded, 1.f) * 255.f));
}

inline const char* view_transform_name(ViewTransform view) {
  switch (view) {
    case ViewTransform::standard: return "standard";
    case ViewTransform::filmic: return "filmic";
    case ViewTransform::reinhard: return "reinhard";
  }
  return "standard";
}

/// "standard", "filmic" or "reinhard"; throws std::invalid_argument naming the allowed values otherwise.
inline ViewTransform parse_view_transform(std::string_view text) {
  for (ViewTransform v : {ViewTransform::standard, ViewTransform::filmic, ViewTransform::reinhard}) {
    if (text == view_transform_name(v)) return v;
  }
  throw std::invalid_argument("view: '" + std::string(text).substr(0, 64) +
                              "' is not a view transform (standard, filmic or reinhard)");
}

}  // namespace dacrt
