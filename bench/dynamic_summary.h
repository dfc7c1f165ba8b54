#pragma once
// What the dynamic benchmark's frames add up to: per (kind, size, method) the median over frames of each time,
// and the crossover of each DACRT method against each Embree method (crossover.h), warm and cold.

#include <string>
#include <vector>

#include "crossover.h"
#include "dynamic_bench.h"

namespace dacrt::bench {

struct DynamicMedian {
  std::string kind;
  int size = 0;
  std::string method;
  double rays = 0;               ///< median over frames (diffuse streams vary with what the camera rays hit)
  double rays_per_triangle = 0;
  double update_ms = 0;          ///< the pose, the same for every method
  double build_ms = 0, trace_ms = 0, cold_trace_ms = 0;
  double frame_ms = 0;           ///< median of build + warm trace per frame
  double cold_frame_ms = 0;      ///< median of build + cold trace per frame
  uint64_t mismatches = 0;       ///< summed over frames, against the reference
};

/// In the order the results first appear (kinds, then sizes, then methods as run).
std::vector<DynamicMedian> dynamic_medians(const DynamicRun& run);

struct DynamicCrossover {
  std::string kind;
  std::string dacrt;   ///< afra, ours or a variant
  std::string embree;  ///< embree or embree-refit (or embree-robust)
  bool warm = true;
  Crossover crossover;
  std::string statement;
};

/// Every DACRT method against every Embree method present, per kind, from the medians' frame times.
std::vector<DynamicCrossover> dynamic_crossovers(const std::vector<DynamicMedian>& medians);

}  // namespace dacrt::bench
