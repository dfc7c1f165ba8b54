#pragma once
// What a path sees when it leaves the scene: a constant radiance, optionally an equirectangular (latitude-
// longitude) map. Escaping paths pick it up with full weight: the environment is not sampled by next-event
// estimation, so there is no MIS to balance.

#include "image/image.h"
#include "math/vec3.h"

namespace dacrt {

class Environment {
 public:
  /// `map` may be null. With a map, radiance is map(direction) times `constant`, or the map alone when
  /// `constant` is black (RenderSettings::environment_map).
  Environment(const Vec3f& constant, const ImageRGBA* map);

  /// Whether every direction is black (no environment stage needed).
  bool black() const { return black_; }

  /// Radiance arriving from direction d (need not be unit length). The map's convention: +y is up, the image's
  /// centre column looks along -z and u grows towards +x (u = 0.5 + atan2(d.x, -d.z) / 2 pi, v = acos(d.y) / pi),
  /// the common latitude-longitude layout of HDR probes.
  Vec3f radiance(const Vec3f& d) const { return map_ ? map_radiance(d) : (black_ ? Vec3f{} : scale_); }

 private:
  Vec3f map_radiance(const Vec3f& d) const;

  Vec3f scale_;
  const ImageRGBA* map_;
  bool black_;
};

}  // namespace dacrt
