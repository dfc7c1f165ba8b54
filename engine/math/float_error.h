#pragma once
// Floating-point error bounds for conservative geometric tests (Higham's gamma_n, as in pbrt-v4 util/float.h).

#include <limits>

namespace dacrt {

/// Unit roundoff of float: half the distance from 1 to the next float, 2^-24.
inline constexpr float kMachineEpsilon = std::numeric_limits<float>::epsilon() * 0.5f;

/// gamma(n) = n eps / (1 - n eps): the relative error bound of n successive roundings.
constexpr float gamma(int n) { return (n * kMachineEpsilon) / (1.f - n * kMachineEpsilon); }

}  // namespace dacrt
