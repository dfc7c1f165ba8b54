// AVX2 kernels (8 rays per vector). This file alone is compiled with -mavx2 (engine/dacrt/CMakeLists.txt);
// kernel_dispatch.cpp calls into it only when the CPU reports AVX2.
#include "simd/vector_avx2.h"
#include "dacrt/kernels/kernels_impl.h"

namespace dacrt {

const KernelTable* avx2_kernels() {
  static const KernelTable table = KernelsFor<simd::Avx2Isa>::table("avx2");
  return &table;
}

}  // namespace dacrt
