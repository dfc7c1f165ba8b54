#include "dynamic_report_table.h"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "dynamic_summary.h"

namespace dacrt::bench {

void print_dynamic_table(const DynamicRun& run, std::ostream& out) {
  const std::vector<DynamicMedian> medians = dynamic_medians(run);
  std::vector<std::string> methods;
  for (const DynamicMedian& m : medians) {
    if (std::find(methods.begin(), methods.end(), m.method) == methods.end()) methods.push_back(m.method);
  }
  out << run.scene << ", animation " << run.animation << ": " << run.triangles << " triangles, " << run.frames.size()
      << " frames; median per frame, ms: build + trace warm (cold)\n";
  out << std::left << std::setw(8) << "kind" << std::right << std::setw(6) << "size" << std::setw(10) << "rays"
      << std::setw(9) << "rays/tri" << std::setw(9) << "update";
  for (const std::string& m : methods) out << std::setw(22) << m;
  out << "\n" << std::fixed;
  for (size_t i = 0; i < medians.size(); i += methods.size()) {
    const DynamicMedian& first = medians[i];
    out << std::left << std::setw(8) << first.kind << std::right << std::setw(6) << first.size << std::setw(10)
        << std::setprecision(0) << first.rays << std::setw(9) << std::setprecision(2) << first.rays_per_triangle
        << std::setw(9) << std::setprecision(1) << first.update_ms;
    for (size_t k = 0; k < methods.size() && i + k < medians.size(); ++k) {
      const DynamicMedian& m = medians[i + k];
      std::ostringstream cell;
      cell << std::fixed << std::setprecision(1) << m.frame_ms << " (" << m.cold_frame_ms << ")"
           << (m.mismatches > 0 ? "!" : "");
      out << std::setw(22) << cell.str();
    }
    out << "\n";
  }
  out << std::defaultfloat << "crossovers (rays per frame / triangles below which DACRT's build + trace is faster):\n";
  for (const DynamicCrossover& c : dynamic_crossovers(medians)) {
    out << "  " << c.kind << " " << (c.warm ? "warm" : "cold") << ", " << c.dacrt << " vs " << c.embree << ": "
        << c.statement << "\n";
  }
  if (run.embree_mismatches > 0) out << "! results with mismatches against the reference (see the log)\n";
}

}  // namespace dacrt::bench
