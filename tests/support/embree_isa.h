#pragma once
// Runs a test once per ISA that Embree can use (sse2, sse4.2, avx, avx2, avx512) through its `isa=` device option,
// skipping those this CPU lacks or DACRT_MAX_ISA forbids: an AVX-512 machine then also checks the AVX2 and SSE
// kernels that other users' machines run, and an AVX2 machine says plainly which ones it could not check.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "embree_ref/embree_tracer.h"
#include "simd/cpu_isa.h"

namespace dacrt::testing {

class EmbreeIsaTest : public ::testing::TestWithParam<CpuIsa> {
 protected:
  void SetUp() override {
    if (!isa_allowed(GetParam())) {
      GTEST_SKIP() << "Embree's " << cpu_isa_name(GetParam())
                   << " kernels cannot run here (the CPU lacks the ISA, or DACRT_MAX_ISA is below it)";
    }
  }
  /// `base` with Embree pinned to this test's ISA.
  EmbreeOptions embree_options(EmbreeOptions base = {}) const {
    base.device_config = std::string("isa=") + cpu_isa_name(GetParam());
    return base;
  }
};

inline std::string embree_isa_name(const ::testing::TestParamInfo<CpuIsa>& info) {
  std::string name = cpu_isa_name(info.param);
  for (char& c : name) {
    if (c == '.') c = '_';  // gtest names allow only letters, digits and _
  }
  return name;
}

/// Units in the last place between two finite floats (0 for +0 and -0).
inline int64_t ulp_distance(float a, float b) {
  auto ordered = [](float f) {
    int32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    return bits < 0 ? int64_t(INT32_MIN) - bits : int64_t(bits);
  };
  const int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

/// What Embree promises for a hit distance: the closest hit within its own tolerance, not a bit-exact t. Its
/// SSE, AVX2 and AVX-512 kernels compute 1/den differently (rcp with a Newton step on AVX2), which moves t by an
/// ulp or a few, so distances are compared to a relative 1e-6 (about 8 ulps). For gtest's EXPECT_PRED_FORMAT2.
inline ::testing::AssertionResult EmbreeDistanceEq(const char* actual_expr, const char* expected_expr, float actual,
                                                   float expected) {
  if (std::fabs(actual - expected) <= 1e-6f * std::fabs(expected)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << actual_expr << " = " << actual << " is " << ulp_distance(actual, expected)
                                       << " ulps from " << expected_expr << " = " << expected
                                       << " (more than a relative 1e-6)";
}

}  // namespace dacrt::testing
