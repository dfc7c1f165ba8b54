#include "bench_methods.h"

#include <algorithm>
#include <stdexcept>

#include "embree_ref/embree_tracer.h"

namespace dacrt::bench {

const std::vector<MethodVariant>& method_variants() {
  static const std::vector<MethodVariant> variants{
      {"ours-no-split-cost", "ours", "ours without the ray-sampled split cost (SAH instead)",
       [](DacrtConfig& c) { c.ray_sampled_split_cost = false; }},
      {"ours-no-order", "ours", "ours without the sampled traversal order (first ray's instead)",
       [](DacrtConfig& c) { c.sampled_traversal_order = false; }},
      {"ours-no-skip", "ours", "ours without filter skipping",
       [](DacrtConfig& c) { c.skip_filtering = false; }},
      {"afra-paper", "afra", "afra as published: two-pass filter, every child at the front",
       [](DacrtConfig& c) { c = c.as_published(); }},
      {"ours-paper", "ours", "ours as published: two-pass filter, every child at the front, Algorithm 2's order",
       [](DacrtConfig& c) { c = c.as_published(); }},
      {"ours-sample-all", "ours", "ours sampling at every node of at least 1,000 rays (the seed's rule alone)",
       [](DacrtConfig& c) { c.sampling_expected_saving = 0.f; }},
      {"ours-split-any-saving", "ours", "ours taking the cheapest sampled split however small its sampled saving",
       [](DacrtConfig& c) { c.sampled_split_confidence = 0.f; }},
      {"ours-skip-at-0.5", "ours", "ours skipping a child's filter from alpha 0.5 (Nabata eq. 6) instead of 0.6",
       [](DacrtConfig& c) { c.skip_alpha_threshold = 0.5f; }},
      {"ours-algorithm-2-order", "ours", "ours with Nabata Algorithm 2's traversal order (n_L > n_R)",
       [](DacrtConfig& c) { c.order_from_rays_meeting_both = false; }},
      {"afra-all-front", "afra", "afra gathering the second child's rays at the front too",
       [](DacrtConfig& c) { c.child_placement = ChildPlacement::front; }},
      {"afra-fewer-swaps", "afra", "afra gathering each child's rays at the end that needs fewer swaps",
       [](DacrtConfig& c) { c.child_placement = ChildPlacement::fewer_swaps; }},
      {"ours-fewer-swaps", "ours", "ours gathering each child's rays at the end that needs fewer swaps",
       [](DacrtConfig& c) { c.child_placement = ChildPlacement::fewer_swaps; }},
      {"ours-second-at-back", "ours", "ours gathering only the second child's rays at the back",
       [](DacrtConfig& c) { c.child_placement = ChildPlacement::second_at_back; }},
      {"afra-second-at-back", "afra", "afra gathering only the second child's rays at the back",
       [](DacrtConfig& c) { c.child_placement = ChildPlacement::second_at_back; }},
      {"ours-neither", "ours", "ours counting a sample that misses both candidates for neither child",
       [](DacrtConfig& c) { c.double_miss_counts_right = false; }},
  };
  return variants;
}

namespace {

const MethodVariant* find_variant(std::string_view method) {
  for (const MethodVariant& v : method_variants()) {
    if (v.name == method) return &v;
  }
  return nullptr;
}

}  // namespace

std::string variant_base(std::string_view method) {
  const MethodVariant* v = find_variant(method);
  return v ? v->base : std::string();
}

const std::vector<std::string>& ablation_method_names() {
  static const std::vector<std::string> names{"ours-no-split-cost", "ours-no-order", "ours-no-skip"};
  return names;
}

const std::vector<std::string>& recursion_ablation_method_names() {
  static const std::vector<std::string> names{"ours-algorithm-2-order", "ours-sample-all", "ours-split-any-saving",
                                              "ours-skip-at-0.5", "afra-second-at-back",
                                              "afra-all-front", "afra-paper", "ours-paper"};
  return names;
}

bool is_known_method(std::string_view method) {
  const std::vector<std::string> names = known_method_names();
  return std::find(names.begin(), names.end(), method) != names.end();
}

std::vector<std::string> known_method_names() {
  std::vector<std::string> names = tracer_names();
  for (const MethodVariant& v : method_variants()) names.push_back(v.name);
  names.push_back("embree-robust");
  names.push_back("embree-refit");
  return names;
}

bool is_dacrt_method(std::string_view method) {
  return method == "afra" || method == "ours" || find_variant(method) != nullptr;
}

std::unique_ptr<Tracer> make_bench_tracer(std::string_view method, const TracerOptions& options) {
  if (method == "embree-robust") {
    // Embree's robust mode (RTC_SCENE_FLAG_ROBUST): watertight-style triangle test and conservative traversal.
    EmbreeOptions robust;
    robust.robust = true;
    return make_embree_tracer(options, robust);
  }
  if (method == "embree-refit") {
    // Embree's dynamic scene: a later set_scene of the same topology refits (EmbreeOptions::refit).
    EmbreeOptions refit;
    refit.refit = true;
    return make_embree_tracer(options, refit);
  }
  const MethodVariant* variant = find_variant(method);
  if (!variant) return make_tracer(method, options);
  // The base method's mechanisms, then the variant's change, set by hand (keep_mechanisms = true).
  TracerOptions adjusted = options;
  const bool ours = variant->base == "ours";
  adjusted.dacrt.ray_sampled_split_cost = adjusted.dacrt.sampled_traversal_order = adjusted.dacrt.skip_filtering = ours;
  variant->adjust(adjusted.dacrt);
  return make_tracer(variant->base, adjusted, /*keep_mechanisms=*/true);
}

}  // namespace dacrt::bench
