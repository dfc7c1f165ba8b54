#pragma once
// Axis-aligned bounding box. Empty boxes have lo = +inf, hi = -inf so that extend() needs no special case.

#include <limits>

#include "math/vec3.h"

namespace dacrt {

struct BBox3f {
  Vec3f lo{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
           std::numeric_limits<float>::infinity()};
  Vec3f hi{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
           -std::numeric_limits<float>::infinity()};

  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  void extend(const Vec3f& p) { lo = min(lo, p); hi = max(hi, p); }
  void extend(const BBox3f& b) { lo = min(lo, b.lo); hi = max(hi, b.hi); }
  Vec3f extent() const { return hi - lo; }
  Vec3f center() const { return (lo + hi) * 0.5f; }
  int longest_axis() const {
    const Vec3f e = extent();
    return (e.x >= e.y && e.x >= e.z) ? 0 : (e.y >= e.z ? 1 : 2);
  }
  /// Surface area, 0 for an empty box. Áfra's SAH uses child/parent area ratios as hit probabilities.
  float surface_area() const {
    if (empty()) return 0.f;
    const Vec3f e = extent();
    return 2.f * (e.x * e.y + e.y * e.z + e.z * e.x);
  }
  bool contains(const Vec3f& p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
};

}  // namespace dacrt
