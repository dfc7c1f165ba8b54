#include <stdexcept>

#include "dacrt/kernels/kernel_table.h"

namespace dacrt {

#ifndef DACRT_HAVE_ISA_KERNELS
const KernelTable* avx2_kernels() { return nullptr; }
const KernelTable* avx512_kernels() { return nullptr; }
#endif

namespace {
bool cpu_has_avx2() { return __builtin_cpu_supports("avx2"); }
bool cpu_has_avx512() { return __builtin_cpu_supports("avx512f"); }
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
      return *avx2_kernels();
    case KernelIsa::avx512:
      if (!built) throw std::invalid_argument("this build has no AVX-512 kernels (DACRT_ENABLE_ISA_DISPATCH=OFF)");
      if (!cpu_has_avx512()) throw std::invalid_argument("this CPU does not support AVX-512F");
      return *avx512_kernels();
    case KernelIsa::automatic:
      break;
  }
  if (built && cpu_has_avx512()) return *avx512_kernels();
  if (built && cpu_has_avx2()) return *avx2_kernels();
  return scalar_kernels();
}

}  // namespace dacrt
