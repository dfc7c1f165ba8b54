#pragma once
// Method names dacrt-bench understands: the tracer factory's, the ablation variants of `ours` (each with one of
// Nabata et al.'s three mechanisms off), the variants of the shared recursion (each of issue 9's changes off, or
// both: the recursion as the papers describe it), and Embree in robust and refit modes.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "trace/tracer.h"

namespace dacrt::bench {

/// Variants of a DACRT method: its base ("afra" or "ours") with some DacrtConfig switches changed.
struct MethodVariant {
  std::string name;
  std::string base;
  std::string description;  ///< what is changed, for --help and the README
  void (*adjust)(DacrtConfig&);
};
const std::vector<MethodVariant>& method_variants();

/// The base method of a variant ("afra" or "ours"); empty for a method that is no variant.
std::string variant_base(std::string_view method);
/// "ours-no-split-cost", "ours-no-order", "ours-no-skip": what --ablation adds.
const std::vector<std::string>& ablation_method_names();
/// Issue 9's improvements switched off one at a time, and both methods as published: "ours-algorithm-2-order",
/// "ours-sample-all", "afra-second-at-back", "afra-all-front", "afra-paper", "ours-paper".
const std::vector<std::string>& recursion_ablation_method_names();
/// The tracer factory's names, the variants, "embree-robust" (Embree with EmbreeOptions::robust) and
/// "embree-refit" (EmbreeOptions::refit: later scenes of the same topology refit the first one's BVH).
bool is_known_method(std::string_view method);
std::vector<std::string> known_method_names();
/// The DACRT methods (afra, ours and their variants) must agree ray for ray; Embree may differ on ties.
bool is_dacrt_method(std::string_view method);
/// A tracer for `method`, variants included. Throws std::invalid_argument for an unknown name.
std::unique_ptr<Tracer> make_bench_tracer(std::string_view method, const TracerOptions& options);

}  // namespace dacrt::bench
