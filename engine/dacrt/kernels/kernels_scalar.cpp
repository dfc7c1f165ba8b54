// The portable kernels: compiled with the project's default flags, they run on any x86-64 (or other) CPU.
#include "dacrt/kernels/kernels_impl.h"

namespace dacrt {

const KernelTable& scalar_kernels() {
  static const KernelTable table = KernelsFor<simd::ScalarIsa>::table("scalar");
  return table;
}

}  // namespace dacrt
