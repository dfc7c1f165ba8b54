#pragma once
// The machine-readable report: {"machine": {...}, "results": [{...}, ...]}, one result per traced stream and
// method, with every counter of TraceStats.

#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_result.h"

namespace dacrt::bench {

/// Throws std::runtime_error when the file cannot be written.
void write_json_report(const std::vector<BenchResult>& results, const BenchOptions& options, const std::string& path);

}  // namespace dacrt::bench
