#pragma once
// The --sweep-out files: the sweep's table as CSV (for spreadsheets and plots) or JSON (with the job and reference).

#include <string>

#include "cli/sweep.h"

namespace dacrt::cli {

/// The table as CSV (a header line, then one line per row; PSNR "inf" for an exact match).
std::string sweep_csv(const SweepResult& result);
/// The table as JSON: {"format":"dacrt-render-sweep", "scene", "job", "reference", "rows":[...]}.
std::string sweep_json(const SweepResult& result);

}  // namespace dacrt::cli
