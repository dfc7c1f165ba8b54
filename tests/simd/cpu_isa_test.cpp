// simd/cpu_isa.h: the ISA names, what this CPU supports, and DACRT_MAX_ISA, which caps both DACRT's kernels and
// Embree's so that one machine can run the code paths of a machine with fewer instruction sets.

#include "simd/cpu_isa.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>

#include "dacrt/kernels/kernel_table.h"
#include "embree_ref/embree_tracer.h"
#include "trace/tracer.h"

namespace dacrt {
namespace {

/// Sets DACRT_MAX_ISA for one test and puts back what was there (ctest runs each test in a process of its own;
/// this keeps a --gtest_filter run of several tests honest too).
class ScopedMaxIsa {
 public:
  explicit ScopedMaxIsa(const char* value) {
    if (const char* old = std::getenv("DACRT_MAX_ISA")) old_ = old;
    setenv("DACRT_MAX_ISA", value, 1);
  }
  ~ScopedMaxIsa() {
    if (old_) {
      setenv("DACRT_MAX_ISA", old_->c_str(), 1);
    } else {
      unsetenv("DACRT_MAX_ISA");
    }
  }
  ScopedMaxIsa(const ScopedMaxIsa&) = delete;
  ScopedMaxIsa& operator=(const ScopedMaxIsa&) = delete;

 private:
  std::optional<std::string> old_;
};

TEST(CpuIsa, NamesRoundTripAndUnknownNamesAreRefused) {
  for (CpuIsa isa : kAllCpuIsas) EXPECT_EQ(parse_cpu_isa(cpu_isa_name(isa)), isa) << cpu_isa_name(isa);
  EXPECT_EQ(parse_cpu_isa("avx3"), std::nullopt);
  EXPECT_EQ(parse_cpu_isa("AVX2"), std::nullopt);  // Embree's lower-case names, exactly
  EXPECT_EQ(parse_cpu_isa(""), std::nullopt);
}

TEST(CpuIsa, SupportIsMonotoneAndSse2IsAlwaysThere) {
  EXPECT_TRUE(cpu_supports(CpuIsa::sse2));  // part of x86-64 itself
  for (size_t i = 1; i < std::size(kAllCpuIsas); ++i) {
    if (cpu_supports(kAllCpuIsas[i])) {
      EXPECT_TRUE(cpu_supports(kAllCpuIsas[i - 1])) << cpu_isa_name(kAllCpuIsas[i]);
    }
  }
}

TEST(CpuIsa, MaxIsaCapsTheAutomaticKernelsAndExplicitRequests) {
  {
    ScopedMaxIsa cap("sse4.2");
    EXPECT_EQ(max_isa_from_environment(), CpuIsa::sse42);
    EXPECT_EQ(&kernels_for(KernelIsa::automatic), &scalar_kernels());
    EXPECT_THROW(kernels_for(KernelIsa::avx2), std::invalid_argument);
    EXPECT_THROW(kernels_for(KernelIsa::avx512), std::invalid_argument);
    EXPECT_EQ(&kernels_for(KernelIsa::scalar), &scalar_kernels());
    EXPECT_FALSE(isa_allowed(CpuIsa::avx));
  }
  {
    ScopedMaxIsa cap("avx2");
    const KernelTable& automatic = kernels_for(KernelIsa::automatic);
    EXPECT_NE(&automatic, avx512_kernels());
    if (isa_allowed(CpuIsa::avx2) && avx2_kernels() != nullptr) {
      EXPECT_EQ(&automatic, avx2_kernels());
    }
    EXPECT_THROW(kernels_for(KernelIsa::avx512), std::invalid_argument);
  }
}

TEST(CpuIsa, MaxIsaWithABadValueIsAnErrorThatNamesTheVariable) {
  ScopedMaxIsa cap("avx3");
  try {
    kernels_for(KernelIsa::automatic);
    FAIL() << "DACRT_MAX_ISA=avx3 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("DACRT_MAX_ISA"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("avx3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_tracer("ours", TracerOptions{}), std::invalid_argument);
  EXPECT_THROW(make_tracer("embree", TracerOptions{}), std::invalid_argument);
}

TEST(CpuIsa, MaxIsaCapsEmbreesKernelsToo) {
  // Embree's verbose=1 prints the CPU's features, then the ones it enabled; under the cap the enabled set has no
  // AVX at all, though the device config asks for AVX2.
  ScopedMaxIsa cap("sse4.2");
  EmbreeOptions options;
  options.device_config = "verbose=1,isa=avx2";
  ::testing::internal::CaptureStdout();
  {
    EmbreeTracer tracer(TracerOptions{}, options);
  }
  const std::string printed = ::testing::internal::GetCapturedStdout();
  size_t enabled_line = std::string::npos;
  for (size_t at = printed.find("ISA"); at != std::string::npos; at = printed.find("ISA", at + 3)) enabled_line = at;
  ASSERT_NE(enabled_line, std::string::npos) << printed;
  const std::string features = printed.substr(enabled_line, printed.find('\n', enabled_line) - enabled_line);
  EXPECT_NE(features.find("SSE4.2"), std::string::npos) << features;
  EXPECT_EQ(features.find("AVX"), std::string::npos) << features;
}

}  // namespace
}  // namespace dacrt
