#pragma once
// The machine-readable report: {"machine": {...}, "results": [{...}, ...]}, one result per traced stream and
// method, with every counter of TraceStats.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_options.h"
#include "bench_result.h"

namespace dacrt::bench {

/// One result with all its counters (the fields the footer of --help lists).
nlohmann::json result_json(const BenchResult& r, const BenchOptions& options);
/// The CPU, its ISA flags, --isa and the kernels the DACRT methods ran.
nlohmann::json machine_json(const BenchOptions& options);
/// `doc`, indented; throws std::runtime_error when the file cannot be written.
void write_json_file(const nlohmann::json& doc, const std::string& path);

/// Throws std::runtime_error when the file cannot be written.
void write_json_report(const std::vector<BenchResult>& results, const BenchOptions& options, const std::string& path);

}  // namespace dacrt::bench
