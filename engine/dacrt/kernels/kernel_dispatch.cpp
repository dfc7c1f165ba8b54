#include <optional>
#include <stdexcept>
#include <string>

#include "dacrt/kernels/kernel_table.h"
#include "simd/cpu_isa.h"

namespace dacrt {

#ifndef DACRT_HAVE_ISA_KERNELS
const KernelTable* avx2_kernels() { return nullptr; }
const KernelTable* avx512_kernels() { return nullptr; }
#endif

namespace {
// The kernels need only what they are compiled for (-mavx2, -mavx512f), not Embree's wider AVX-512 subset.
bool cpu_has_avx2() { return __builtin_cpu_supports("avx2"); }
bool cpu_has_avx512() { return __builtin_cpu_supports("avx512f"); }

/// DACRT_MAX_ISA (simd/cpu_isa.h) caps explicit requests too: under DACRT_MAX_ISA=avx2 an AVX-512 machine
/// refuses the AVX-512 kernels exactly as an AVX2 machine does, so forced runs see what that machine sees.
void check_cap(CpuIsa isa, const char* kernels) {
  const std::optional<CpuIsa> cap = max_isa_from_environment();
  if (cap && *cap < isa) {
    throw std::invalid_argument(std::string("DACRT_MAX_ISA=") + cpu_isa_name(*cap) + " forbids the " + kernels +
                                " kernels");
  }
}
bool capped(CpuIsa isa) {
  const std::optional<CpuIsa> cap = max_isa_from_environment();
  return cap && *cap < isa;
}
}  // namespace

// Each ISA table is touched only after the CPU check: even its initialisation is compiled with that ISA's flags.
const KernelTable& kernels_for(KernelIsa isa) {
#ifdef DACRT_HAVE_ISA_KERNELS
  constexpr bool built = true;
#else
  constexpr bool built = false;
#endif
  switch (isa) {
    case KernelIsa::scalar:
      return scalar_kernels();
    case KernelIsa::avx2:
      if (!built) throw std::invalid_argument("this build has no AVX2 kernels (DACRT_ENABLE_ISA_DISPATCH=OFF)");
      if (!cpu_has_avx2()) throw std::invalid_argument("this CPU does not support AVX2");
      check_cap(CpuIsa::avx2, "AVX2");
      return *avx2_kernels();
    case KernelIsa::avx512:
      if (!built) throw std::invalid_argument("this build has no AVX-512 kernels (DACRT_ENABLE_ISA_DISPATCH=OFF)");
      if (!cpu_has_avx512()) throw std::invalid_argument("this CPU does not support AVX-512F");
      check_cap(CpuIsa::avx512, "AVX-512");
      return *avx512_kernels();
    case KernelIsa::automatic:
      break;
  }
  if (built && cpu_has_avx512() && !capped(CpuIsa::avx512)) return *avx512_kernels();
  if (built && cpu_has_avx2() && !capped(CpuIsa::avx2)) return *avx2_kernels();
  return scalar_kernels();
}

}  // namespace dacrt
