#pragma once
// Method names dacrt-bench understands: the tracer factory's, plus the ablation variants of `ours`, each with
// one of the three mechanisms of Nabata et al. switched off.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "trace/tracer.h"

namespace dacrt::bench {

/// "ours-no-split-cost", "ours-no-order", "ours-no-skip".
const std::vector<std::string>& ablation_method_names();

/// The tracer factory's names, the ablations, and "embree-robust" (Embree with EmbreeOptions::robust).
bool is_known_method(std::string_view method);

/// The DACRT methods (afra, ours and its ablations) must agree ray for ray; Embree may differ on ties.
bool is_dacrt_method(std::string_view method);

/// A tracer for `method`, ablations included. Throws std::invalid_argument for an unknown name.
std::unique_ptr<Tracer> make_bench_tracer(std::string_view method, const TracerOptions& options);

}  // namespace dacrt::bench
