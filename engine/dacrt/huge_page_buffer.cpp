#include "dacrt/huge_page_buffer.h"

#include <sys/mman.h>

#include <new>

namespace dacrt {

HugePageBuffer::~HugePageBuffer() {
  if (data_) munmap(data_, capacity_);
}

void HugePageBuffer::reserve(size_t bytes) {
  if (bytes <= capacity_) return;
  constexpr size_t kHugePage = size_t(2) << 20;
  const size_t size = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* memory = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  madvise(memory, size, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
#endif
  if (data_) munmap(data_, capacity_);
  data_ = memory;
  capacity_ = size;
}

}  // namespace dacrt
