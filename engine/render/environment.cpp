#include "render/environment.h"

#include <cmath>

#include "render/sampling.h"
#include "render/texture_sampler.h"

namespace dacrt {

Environment::Environment(const Vec3f& constant, const ImageRGBA* map) : map_(map) {
  const bool constant_black = is_black(constant);
  scale_ = map && constant_black ? Vec3f{1.f, 1.f, 1.f} : constant;
  bool map_black = true;
  if (map) {
    for (size_t i = 0; i < map->pixel_count() && map_black; ++i) {
      map_black = is_black({map->pixels[4 * i], map->pixels[4 * i + 1], map->pixels[4 * i + 2]});
    }
  }
  black_ = is_black(scale_) || (map && map_black);
}

Vec3f Environment::map_radiance(const Vec3f& d) const {
  if (black_) return {};
  const float len = length(d);
  if (!(len > 0.f)) return {};
  const Vec3f w = d * (1.f / len);
  const float u = 0.5f + std::atan2(w.x, -w.z) * (0.5f * kInvPi);
  const float v = std::acos(std::fmax(-1.f, std::fmin(1.f, w.y))) * kInvPi;
  const Rgba c = sample_bilinear(*map_, u, v, /*clamp_v=*/true);
  // Texels are finite (checked on load) but an HDR probe may hold negative values from a bad conversion.
  return hadamard(scale_, {std::fmax(0.f, c[0]), std::fmax(0.f, c[1]), std::fmax(0.f, c[2])});
}

}  // namespace dacrt
