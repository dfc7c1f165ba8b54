#pragma once
// What the JSON report records about the machine, so results from different hosts are not mixed up.

#include <string>

namespace dacrt::bench {

struct MachineInfo {
  std::string cpu_model;    ///< "model name" of /proc/cpuinfo, "unknown" elsewhere
  unsigned logical_cpus = 0;
  bool has_avx2 = false;    ///< from the CPU's flags, to read the `isa` choice against
  bool has_avx512f = false;
};

MachineInfo probe_machine();

}  // namespace dacrt::bench
