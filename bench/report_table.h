#pragma once
// The human-readable report: one row per scene x image size x ray kind, laid out like the seed paper's tables
// ("afra / ours (speed-up)"), then a one-line summary.

#include <ostream>
#include <string>
#include <vector>

#include "bench_result.h"

namespace dacrt::bench {

/// `methods` gives the column order (the --methods order, ablations last).
void print_table(const std::vector<BenchResult>& results, const std::vector<std::string>& methods, std::ostream& out);

/// The median of ours/afra over all rows with both, and of each ablation's time relative to ours.
void print_summary(const std::vector<BenchResult>& results, const std::vector<std::string>& methods,
                   std::ostream& out);

}  // namespace dacrt::bench
