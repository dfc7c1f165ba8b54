#pragma once
// dacrt-bench --profile: where each DACRT method's traversal spends its time, per phase and per band of depths
// (engine/trace/trace_profile.h), and what ray sampling decided.

#include <ostream>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_result.h"

namespace dacrt::bench {

/// One block per profiled result: phase x depth band in milliseconds, work counts and unit costs.
void print_profiles(const std::vector<BenchResult>& results, std::ostream& out);

/// The profile as JSON: {"phases": {name: {"ms", "calls", "items", "swaps", "ns_per_item", "by_depth_ms": [...]}},
/// "depth_bands": [...], "alpha_histogram", and the sampling decision counters}.
nlohmann::json profile_json(const TraceProfile& profile);

}  // namespace dacrt::bench
