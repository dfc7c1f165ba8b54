#pragma once
// Ray and hit streams in structure-of-arrays form (after pbrt-v4 wavefront/workqueue.h): the tracers read each
// component as a contiguous float array, which is what SIMD filtering over rays wants.
//
// Memory: a RayStream costs 32 bytes per ray and a HitStream 8; the DACRT tracers add a 40-byte working record
// per ray (engine/dacrt/prepared_rays.h), 80 bytes per ray in flight in all.

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "math/vec3.h"

namespace dacrt {

struct RayStream {
  std::vector<float> ox, oy, oz;  ///< origins
  std::vector<float> dx, dy, dz;  ///< directions, need not be normalised, never the zero vector
  std::vector<float> tmin, tmax;  ///< the segment [tmin, tmax] along which hits count

  size_t size() const { return ox.size(); }
  void clear();
  void reserve(size_t n);
  void resize(size_t n);
  void push_back(const Vec3f& origin, const Vec3f& direction, float t_min = 0.f,
                 float t_max = std::numeric_limits<float>::infinity());
  void set(size_t i, const Vec3f& origin, const Vec3f& direction, float t_min, float t_max);
  Vec3f origin(size_t i) const { return {ox[i], oy[i], oz[i]}; }
  Vec3f direction(size_t i) const { return {dx[i], dy[i], dz[i]}; }
  size_t bytes() const { return size() * 8 * sizeof(float); }
};

/// Thrown when a ray stream cannot be traced; the message names the first bad ray.
class RayError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Refuses non-finite origins or directions, zero directions, NaN or inverted segments and tmin < 0.
void validate_rays(const RayStream& rays);

struct HitStream {
  static constexpr uint32_t kNoHit = std::numeric_limits<uint32_t>::max();
  std::vector<float> t;        ///< distance along the ray to the closest hit (the ray's tmax when none)
  std::vector<uint32_t> prim;  ///< triangle index of the closest hit, kNoHit when none

  size_t size() const { return t.size(); }
  bool hit(size_t i) const { return prim[i] != kNoHit; }
  void resize(size_t n) { t.resize(n); prim.resize(n); }
};

/// One byte per ray: 1 when anything blocks [tmin, tmax].
using OcclusionStream = std::vector<uint8_t>;

}  // namespace dacrt
