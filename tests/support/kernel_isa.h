#pragma once
// A gtest fixture that runs a test once per DACRT kernel ISA (scalar, AVX2, AVX-512) and skips, with the reason,
// the ISAs this CPU, this build or DACRT_MAX_ISA rules out: the kernels' tests cover every ISA on any machine
// that has it. Instantiate with kEveryKernelIsa and kernel_isa_name.

#include <gtest/gtest.h>

#include <ostream>
#include <stdexcept>
#include <string>

#include "dacrt/kernels/kernel_table.h"

namespace dacrt {

// Names the ISA in gtest's failure messages (ADL finds it here, beside KernelIsa).
inline void PrintTo(KernelIsa isa, std::ostream* os) {
  *os << (isa == KernelIsa::scalar   ? "scalar"
          : isa == KernelIsa::avx2   ? "avx2"
          : isa == KernelIsa::avx512 ? "avx512"
                                     : "automatic");
}

inline std::string kernel_isa_name(const ::testing::TestParamInfo<KernelIsa>& info) {
  switch (info.param) {
    case KernelIsa::scalar: return "scalar";
    case KernelIsa::avx2: return "avx2";
    case KernelIsa::avx512: return "avx512";
    case KernelIsa::automatic: break;
  }
  return "automatic";
}

inline const auto kEveryKernelIsa = ::testing::Values(KernelIsa::scalar, KernelIsa::avx2, KernelIsa::avx512);

class KernelIsaTest : public ::testing::TestWithParam<KernelIsa> {
 protected:
  void SetUp() override {
    try {
      kernels_ = &kernels_for(GetParam());
    } catch (const std::invalid_argument& e) {
      GTEST_SKIP() << e.what();
    }
  }
  const KernelTable& kernels() const { return *kernels_; }

 private:
  const KernelTable* kernels_ = nullptr;
};

}  // namespace dacrt
