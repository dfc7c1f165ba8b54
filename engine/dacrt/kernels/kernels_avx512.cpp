// AVX-512 kernels (16 rays per vector). This file alone is compiled with -mavx512f (engine/dacrt/CMakeLists.txt);
// kernel_dispatch.cpp calls into it only when the CPU reports AVX-512F.
#include "simd/vector_avx512.h"
#include "dacrt/kernels/kernels_impl.h"

namespace dacrt {

const KernelTable* avx512_kernels() {
  static const KernelTable table = KernelsFor<simd::Avx512Isa>::table("avx512");
  return &table;
}

}  // namespace dacrt
