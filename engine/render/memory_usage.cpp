#include "render/memory_usage.h"

#include <fstream>
#include <sstream>
#include <string>

namespace dacrt {

uint64_t peak_rss_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream fields(line.substr(6));
      uint64_t kib = 0;
      fields >> kib;  // the kernel reports "VmHWM:   123456 kB"
      return kib * 1024;
    }
  }
  return 0;
}

}  // namespace dacrt
