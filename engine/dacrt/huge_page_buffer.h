#pragma once
// A large, zero-initialised byte buffer backed by transparent huge pages where the kernel offers them
// (madvise(MADV_HUGEPAGE); a no-op elsewhere). The ray records are swapped at two far-apart positions in ten
// arrays at once: with 4 KiB pages nearly every swap misses the TLB, and where Linux leaves THP to madvise
// (the Debian default), trace times varied by up to 40% from run to run.

#include <cstddef>

namespace dacrt {

class HugePageBuffer {
 public:
  HugePageBuffer() = default;
  HugePageBuffer(const HugePageBuffer&) = delete;
  HugePageBuffer& operator=(const HugePageBuffer&) = delete;
  ~HugePageBuffer();

  /// Makes the buffer at least `bytes` long; keeps the memory when it is already large enough (the contents
  /// are then unspecified). Throws std::bad_alloc.
  void reserve(size_t bytes);
  void* data() const { return data_; }
  size_t capacity() const { return capacity_; }

 private:
  void* data_ = nullptr;
  size_t capacity_ = 0;
};

}  // namespace dacrt
