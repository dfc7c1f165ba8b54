#include "bench_methods.h"

#include <algorithm>
#include <stdexcept>

#include "embree_ref/embree_tracer.h"

namespace dacrt::bench {

const std::vector<std::string>& ablation_method_names() {
  static const std::vector<std::string> names{"ours-no-split-cost", "ours-no-order", "ours-no-skip"};
  return names;
}

bool is_known_method(std::string_view method) {
  if (method == "embree-robust") return true;
  const auto& ablations = ablation_method_names();
  if (std::find(ablations.begin(), ablations.end(), method) != ablations.end()) return true;
  const std::vector<std::string> names = tracer_names();
  return std::find(names.begin(), names.end(), method) != names.end();
}

bool is_dacrt_method(std::string_view method) {
  return method == "afra" || method == "ours" || method.starts_with("ours-no-");
}

std::unique_ptr<Tracer> make_bench_tracer(std::string_view method, const TracerOptions& options) {
  if (method == "embree-robust") {
    // Embree's robust mode (RTC_SCENE_FLAG_ROBUST): watertight-style triangle test and conservative traversal.
    EmbreeOptions robust;
    robust.robust = true;
    return make_embree_tracer(options, robust);
  }
  if (!method.starts_with("ours-no-")) return make_tracer(method, options);
  // Ablation: all of Nabata et al.'s mechanisms but one, set by hand (keep_mechanisms = true).
  TracerOptions ablated = options;
  ablated.dacrt.ray_sampled_split_cost = ablated.dacrt.sampled_traversal_order = ablated.dacrt.skip_filtering = true;
  if (method == "ours-no-split-cost") {
    ablated.dacrt.ray_sampled_split_cost = false;
  } else if (method == "ours-no-order") {
    ablated.dacrt.sampled_traversal_order = false;
  } else if (method == "ours-no-skip") {
    ablated.dacrt.skip_filtering = false;
  } else {
    throw std::invalid_argument("unknown ablation method '" + std::string(method) +
                                "' (use ours-no-split-cost, ours-no-order or ours-no-skip)");
  }
  return make_tracer("ours", ablated, /*keep_mechanisms=*/true);
}

}  // namespace dacrt::bench
