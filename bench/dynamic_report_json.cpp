#include "dynamic_report_json.h"

#include "dynamic_summary.h"
#include "report_json.h"

namespace dacrt::bench {
namespace {

nlohmann::json frame_json(const FrameMeasurement& f, const BenchOptions& options) {
  nlohmann::json results = nlohmann::json::array();
  for (const BenchResult& r : f.results) {
    nlohmann::json j = result_json(r, options);
    j["update_ms"] = f.update_ms;
    j["total_ms"] = f.update_ms + frame_ms(r, true);
    j["cold_total_ms"] = f.update_ms + frame_ms(r, false);
    results.push_back(j);
  }
  return {{"frame", f.frame}, {"time_s", f.time_s}, {"update_ms", f.update_ms}, {"results", results}};
}

nlohmann::json median_json(const DynamicMedian& m) {
  return {{"kind", m.kind},
          {"size", m.size},
          {"method", m.method},
          {"rays", m.rays},
          {"rays_per_triangle", m.rays_per_triangle},
          {"update_ms", m.update_ms},
          {"build_ms", m.build_ms},
          {"trace_ms", m.trace_ms},
          {"cold_trace_ms", m.cold_trace_ms},
          {"frame_ms", m.frame_ms},
          {"cold_frame_ms", m.cold_frame_ms},
          {"mismatches", m.mismatches}};
}

nlohmann::json crossover_json(const DynamicCrossover& c) {
  nlohmann::json crossings = nlohmann::json::array();
  for (const Crossing& x : c.crossover.crossings) {
    crossings.push_back({{"rays_per_triangle", x.rays_per_triangle}, {"dacrt_faster_below", x.dacrt_faster_below}});
  }
  return {{"kind", c.kind},
          {"dacrt", c.dacrt},
          {"embree", c.embree},
          {"timing", c.warm ? "warm" : "cold"},
          {"crossings", crossings},
          {"dacrt_faster_everywhere", c.crossover.crossings.empty() && c.crossover.dacrt_faster_everywhere},
          {"dacrt_faster_nowhere", c.crossover.crossings.empty() && c.crossover.dacrt_faster_nowhere},
          {"statement", c.statement}};
}

}  // namespace

nlohmann::json dynamic_report(const DynamicRun& run, const BenchOptions& options) {
  nlohmann::json doc;
  doc["machine"] = machine_json(options);
  doc["scene"] = run.scene;
  doc["scene_file"] = run.scene_file;
  doc["animation"] = run.animation;
  doc["fps"] = run.fps;
  doc["triangles"] = run.triangles;
  doc["threads"] = options.threads;
  doc["repeat"] = options.repeat;
  doc["spp"] = options.spp;
  doc["seed"] = options.seed;
  doc["methods"] = options.methods;
  doc["kinds"] = options.kinds;
  doc["sizes"] = options.sizes;
  doc["frames"] = nlohmann::json::array();
  for (const FrameMeasurement& f : run.frames) doc["frames"].push_back(frame_json(f, options));
  const std::vector<DynamicMedian> medians = dynamic_medians(run);
  doc["medians"] = nlohmann::json::array();
  for (const DynamicMedian& m : medians) doc["medians"].push_back(median_json(m));
  doc["crossovers"] = nlohmann::json::array();
  for (const DynamicCrossover& c : dynamic_crossovers(medians)) doc["crossovers"].push_back(crossover_json(c));
  doc["dacrt_disagreements"] = run.dacrt_disagreements;
  doc["embree_mismatches"] = run.embree_mismatches;
  return doc;
}

void write_dynamic_report(const DynamicRun& run, const BenchOptions& options, const std::string& path) {
  write_json_file(dynamic_report(run, options), path);
}

}  // namespace dacrt::bench
