#include "memory_probe.h"

#include <malloc.h>

#include <fstream>
#include <sstream>
#include <string>

namespace dacrt::bench {
namespace {

/// A "Name:   1234 kB" field of /proc/self/status, in MiB.
double status_field_mb(const std::string& field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.compare(0, field.size(), field) == 0 && line.size() > field.size() && line[field.size()] == ':') {
      std::istringstream value(line.substr(field.size() + 1));
      double kib = -1;
      value >> kib;
      return kib < 0 ? -1.0 : kib / 1024.0;
    }
  }
  return -1.0;
}

}  // namespace

void release_free_memory() { malloc_trim(0); }

double current_rss_mb() { return status_field_mb("VmRSS"); }

double peak_rss_mb() { return status_field_mb("VmHWM"); }

bool reset_peak_rss() {
  std::ofstream clear_refs("/proc/self/clear_refs");
  if (!clear_refs) return false;
  clear_refs << "5";
  clear_refs.flush();
  return static_cast<bool>(clear_refs);
}

}  // namespace dacrt::bench
