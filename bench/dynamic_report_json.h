#pragma once
// The dynamic benchmark's JSON: the machine, the scene and animation, every frame's update and per (size, kind,
// method) result (build, trace, total = update + build + trace, warm and cold, with the static report's counters),
// the medians over frames and the crossovers. scripts/dynamic_crossover.py reads it.

#include <string>

#include <nlohmann/json.hpp>

#include "bench_options.h"
#include "dynamic_bench.h"

namespace dacrt::bench {

nlohmann::json dynamic_report(const DynamicRun& run, const BenchOptions& options);

/// Throws std::runtime_error when the file cannot be written.
void write_dynamic_report(const DynamicRun& run, const BenchOptions& options, const std::string& path);

}  // namespace dacrt::bench
