#pragma once
// The process's peak resident memory, for the statistics.

#include <cstdint>

namespace dacrt {

/// VmHWM from /proc/self/status in bytes (the high-water mark of resident memory); 0 where it cannot be read.
uint64_t peak_rss_bytes();

}  // namespace dacrt
