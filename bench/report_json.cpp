#include "report_json.h"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "dacrt/kernels/kernel_table.h"
#include "machine_info.h"
#include "mismatch_explainer.h"
#include "report_profile.h"

namespace dacrt::bench {

nlohmann::json result_json(const BenchResult& r, const BenchOptions& options) {
  const TraceStats& s = r.stats;
  nlohmann::json j{
      {"scene", r.scene},
      // The glTF file as given on the command line; null for a procedural scene.
      {"scene_file", r.scene_file ? nlohmann::json(*r.scene_file) : nlohmann::json(nullptr)},
      {"triangles", r.triangles},
      {"size", r.size},
      {"spp", r.spp},
      {"kind", r.kind},
      {"method", r.method},
      {"threads", r.threads},
      {"rays", r.rays},
      {"build_ms", r.build_ms},
      // Warm: the median of the --repeat calls after the first; cold: the first call on a fresh tracer.
      {"trace_ms", r.trace_ms},
      {"warm_setup_ms", r.setup_ms},
      {"warm_traverse_ms", r.traverse_ms},
      {"warm_min_ms", r.warm_min_ms},
      {"cold_ms", r.cold_ms},
      {"cold_setup_ms", r.cold_setup_ms},
      {"cold_traverse_ms", r.cold_traverse_ms},
      {"ray_box_tests", s.ray_box_tests},
      {"ray_triangle_tests", s.ray_triangle_tests},
      {"ray_swaps", s.ray_swaps},
      {"nodes", s.nodes},
      {"skipped_filterings", s.skipped_filterings},
      {"leaves", s.leaves},
      {"sample_box_tests", s.sample_box_tests},
      {"sampled_nodes", s.sampled_nodes},
      {"sampled_rays", s.sampled_rays},
      {"median_fallbacks", s.median_fallbacks},
      {"max_depth", s.max_depth},
      {"setup_ms", s.setup_ms},
      {"traverse_ms", s.traverse_ms},
      {"hits", r.hits},
      // Against `reference` (hit_comparison.h): each ray is in exactly one of the five; all 0 for the reference.
      {"reference", r.reference},
      {"identical", r.identical},
      {"t_ulp_differences", r.t_ulp_differences},
      {"t_mismatches", r.t_mismatches},
      {"ties", r.ties},
      {"mismatches", r.mismatches},
      {"mrays_per_s", r.mrays_per_s()},
      // NaN (peak not resettable) is written as null by nlohmann-json.
      {"peak_rss_mb", r.peak_rss_mb},
      {"rss_before_mb", r.rss_before_mb},
      {"peak_rss_reset", r.peak_reset},
      {"tracer_bytes_per_ray", r.tracer_bytes_per_ray},
      {"bytes_per_ray", r.bytes_per_ray},
      {"seed", options.seed},
      {"repeat", options.repeat},
  };
  if (s.profile) j["profile"] = profile_json(*s.profile);
  if (r.explained) {
    nlohmann::json e{{"disagreements", r.explained_disagreements}, {"sample", r.explained_sample}};
    for (size_t c = 0; c < kDisagreementClasses; ++c) {
      e[disagreement_class_name(DisagreementClass(c))] = r.explained_counts[c];
    }
    j["explained"] = e;
  }
  return j;
}

nlohmann::json machine_json(const BenchOptions& options) {
  const MachineInfo machine = probe_machine();
  return {
      {"cpu_model", machine.cpu_model},
      {"logical_cpus", machine.logical_cpus},
      {"isa", isa_name(options.isa)},
      // The kernels the DACRT methods ran: --isa, or for auto the widest the CPU has and DACRT_MAX_ISA allows.
      {"isa_used", kernels_for(options.isa).name},
      {"cpu_has_avx2", machine.has_avx2},
      {"cpu_has_avx512f", machine.has_avx512f},
  };
}

void write_json_file(const nlohmann::json& doc, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot open '" + path + "' for writing");
  out << doc.dump(2) << "\n";
  if (!out) throw std::runtime_error("failed writing '" + path + "'");
}

void write_json_report(const std::vector<BenchResult>& results, const BenchOptions& options, const std::string& path) {
  nlohmann::json doc;
  doc["machine"] = machine_json(options);
  doc["results"] = nlohmann::json::array();
  for (const BenchResult& r : results) doc["results"].push_back(result_json(r, options));
  write_json_file(doc, path);
}

}  // namespace dacrt::bench
