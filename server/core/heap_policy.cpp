#include "server/core/heap_policy.h"

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace dacrt::server {

bool use_fixed_mmap_threshold() {
#if defined(__GLIBC__)
  if (std::getenv("MALLOC_MMAP_THRESHOLD_")) return false;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables && std::strstr(tunables, "mmap_threshold")) return false;
  return mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes) == 1;
#else
  return false;
#endif
}

}  // namespace dacrt::server
