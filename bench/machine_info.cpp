#include "machine_info.h"

#include <fstream>
#include <sstream>
#include <thread>

namespace dacrt::bench {

MachineInfo probe_machine() {
  MachineInfo info;
  info.cpu_model = "unknown";
  info.logical_cpus = std::thread::hardware_concurrency();
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  bool have_model = false, have_flags = false;
  while (std::getline(cpuinfo, line) && !(have_model && have_flags)) {
    const size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, line.find_last_not_of(" \t", colon - 1) + 1);
    const std::string value = colon + 2 <= line.size() ? line.substr(colon + 2) : "";
    if (key == "model name" && !have_model) {
      info.cpu_model = value;
      have_model = true;
    } else if (key == "flags" && !have_flags) {
      std::istringstream flags(value);
      for (std::string flag; flags >> flag;) {
        info.has_avx2 |= flag == "avx2";
        info.has_avx512f |= flag == "avx512f";
      }
      have_flags = true;
    }
  }
  return info;
}

}  // namespace dacrt::bench
