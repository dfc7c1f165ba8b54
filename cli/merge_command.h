#pragma once
// dacrt-merge: the partial renders of one job (dacrt-render --sample-begin/--sample-count) merged into the
// image and statistics of the whole job (output/render_merge.h, output/statistics_merge.h). Everything but
// main() is here, so the tests can run it without a process.

#include <string>
#include <vector>

namespace dacrt::cli {

struct MergeOptions {
  std::vector<std::string> parts;       ///< the part EXRs
  std::string out_path;                 ///< the merged EXR
  std::vector<std::string> stats_paths; ///< the parts' statistics JSON (--stats, repeatable)
  std::string stats_out_path;           ///< the merged statistics
  std::string preview_path;             ///< a PNG of the merged image
  bool help = false, version = false;
};

/// Throws std::invalid_argument naming the option.
MergeOptions parse_merge_options(const std::vector<std::string>& args);
std::string merge_usage();

/// Merges and writes; returns the names written. Throws output::MergeError for parts that do not make one job,
/// ImageError for unreadable files, std::runtime_error for files that cannot be written or read.
std::string run_merge(const MergeOptions& options);

}  // namespace dacrt::cli
