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
  // Bounds grow by comparisons (minss/maxss) rather than std::fmin/fmax, which GCC calls as library functions
  // without -ffast-math: they were 7.5 % of a bunny diffuse trace, all in the binning's extend (perf, issue 9).
  // A NaN coordinate leaves the box as it is, as fmin/fmax would (lo and hi themselves are never NaN).
  void extend(const Vec3f& p) {
    lo = {p.x < lo.x ? p.x : lo.x, p.y < lo.y ? p.y : lo.y, p.z < lo.z ? p.z : lo.z};
    hi = {p.x > hi.x ? p.x : hi.x, p.y > hi.y ? p.y : hi.y, p.z > hi.z ? p.z : hi.z};
  }
  void extend(const BBox3f& b) {
    lo = {b.lo.x < lo.x ? b.lo.x : lo.x, b.lo.y < lo.y ? b.lo.y : lo.y, b.lo.z < lo.z ? b.lo.z : lo.z};
    hi = {b.hi.x > hi.x ? b.hi.x : hi.x, b.hi.y > hi.y ? b.hi.y : hi.y, b.hi.z > hi.z ? b.hi.z : hi.z};
  }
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
