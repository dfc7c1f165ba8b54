#pragma once
// The x86-64 instruction sets that DACRT's kernels and Embree's can be told to use, which of them this CPU runs,
// and the process-wide cap DACRT_MAX_ISA. Machines differ (some have AVX-512, many only AVX2): the cap lets one
// machine run the code paths of a smaller one, as oneDNN's ONEDNN_MAX_CPU_ISA or MKL_ENABLE_INSTRUCTIONS do,
// so that a test run or a benchmark on an AVX-512 Xeon also covers what an AVX2 EPYC executes.

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dacrt {

/// Ordered from narrowest to widest; the names are Embree's `isa=` values (Embree 3 device configuration).
enum class CpuIsa { sse2, sse42, avx, avx2, avx512 };

inline constexpr CpuIsa kAllCpuIsas[] = {CpuIsa::sse2, CpuIsa::sse42, CpuIsa::avx, CpuIsa::avx2, CpuIsa::avx512};

inline const char* cpu_isa_name(CpuIsa isa) {
  switch (isa) {
    case CpuIsa::sse2: return "sse2";
    case CpuIsa::sse42: return "sse4.2";
    case CpuIsa::avx: return "avx";
    case CpuIsa::avx2: return "avx2";
    case CpuIsa::avx512: return "avx512";
  }
  return "?";
}

inline std::optional<CpuIsa> parse_cpu_isa(std::string_view text) {
  for (CpuIsa isa : kAllCpuIsas) {
    if (text == cpu_isa_name(isa)) return isa;
  }
  return std::nullopt;
}

/// Whether this CPU executes `isa`. AVX2 includes FMA and AVX-512 means the Skylake-server subset (F, CD, DQ, BW,
/// VL) because those are what Embree's avx2 and avx512 kernels are compiled for.
inline bool cpu_supports(CpuIsa isa) {
  switch (isa) {
    case CpuIsa::sse2: return __builtin_cpu_supports("sse2");
    case CpuIsa::sse42: return __builtin_cpu_supports("sse4.2");
    case CpuIsa::avx: return __builtin_cpu_supports("avx");
    case CpuIsa::avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case CpuIsa::avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512cd") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") &&
             __builtin_cpu_supports("avx512vl");
  }
  return false;
}

/// The value of DACRT_MAX_ISA, or nullopt when it is unset or empty. Throws std::invalid_argument naming the
/// variable and the allowed values when it holds anything else, so a typo never silently tests the wrong path.
inline std::optional<CpuIsa> max_isa_from_environment() {
  const char* value = std::getenv("DACRT_MAX_ISA");
  if (value == nullptr || *value == '\0') return std::nullopt;
  if (const std::optional<CpuIsa> isa = parse_cpu_isa(value)) return isa;
  throw std::invalid_argument(std::string("DACRT_MAX_ISA: '") + value +
                              "' is not one of sse2, sse4.2, avx, avx2, avx512");
}

/// Whether code for `isa` may run here: the CPU supports it and DACRT_MAX_ISA (if set) does not forbid it.
inline bool isa_allowed(CpuIsa isa) {
  const std::optional<CpuIsa> cap = max_isa_from_environment();
  return cpu_supports(isa) && (!cap || isa <= *cap);
}

}  // namespace dacrt
