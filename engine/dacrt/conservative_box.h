#pragma once
// Why DACRT's box tests must err on the side of "hit" (DACRT-NOTES §6.1): a ray culled at a node never meets
// any triangle below it, and in object partitioning each triangle lives in one leaf only, so a wrongly culled
// ray loses its hit for good. Errors the other way only cost time. Two margins make the filter conservative:
//  - the slab interval is widened (kSlabWidening), covering the roundings of (b - o) * (1/d) (3 ulp, pbrt-v4's
//    gamma(3)) and of the triangle test's t;
//  - the boxes are padded in space, covering the watertight test's own tolerance: it is "conservative but not
//    exact" (Woop et al. 2013), so it can report a hit a few ulp of |p - o| outside the triangle, hence outside
//    the exact box, at an angle the t-widening alone does not cover.

#include <cmath>

#include "dacrt/kernels/kernel_table.h"
#include "math/bbox.h"

namespace dacrt {

/// Relative widening of both ends of the slab interval (pbrt-v4 uses 2 gamma(3) ~ 3.6e-7 on the far end).
inline constexpr float kSlabWidening = 1.f / (1 << 20);
/// Box padding relative to the box's own extent, on each side.
inline constexpr float kRelativeBoxPadding = 1.f / (1 << 18);
/// Box padding relative to the largest coordinate magnitude among the scene and the ray origins: it bounds
/// |p - o|, the scale of the watertight test's rounding.
inline constexpr float kAbsoluteBoxPaddingScale = 1.f / (1 << 19);

inline FilterBox padded_box(const BBox3f& box, float absolute_padding) {
  FilterBox out;
  for (int axis = 0; axis < 3; ++axis) {
    const float pad = (box.hi[axis] - box.lo[axis]) * kRelativeBoxPadding + absolute_padding;
    out.lo[axis] = box.lo[axis] - pad;
    out.hi[axis] = box.hi[axis] + pad;
  }
  return out;
}

}  // namespace dacrt
