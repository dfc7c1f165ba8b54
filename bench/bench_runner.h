#pragma once
// Runs every requested method over every scene, image size and ray kind, and checks the methods' hits.

#include <ostream>
#include <vector>

#include "bench_options.h"
#include "bench_result.h"

namespace dacrt::bench {

struct BenchRun {
  std::vector<BenchResult> results;
  /// Results of DACRT methods that disagreed with the reference DACRT method (expected: none).
  size_t dacrt_disagreements = 0;
};

/// Traces everything `options` asks for; progress and warnings go to `log`. Throws SceneError, RayError or
/// std::invalid_argument from the engine.
BenchRun run_benchmark(const BenchOptions& options, std::ostream& log);

}  // namespace dacrt::bench
