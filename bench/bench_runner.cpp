#include "bench_runner.h"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "bench_methods.h"
#include "bench_streams.h"
#include "double_oracle.h"
#include "hit_comparison.h"
#include "mismatch_explainer.h"
#include "mismatch_report.h"
#include "scene_naming.h"
#include "trace_measurement.h"
#include "scene/procedural_scenes.h"
#include "scene/scene_source.h"

namespace dacrt::bench {

BenchRun run_benchmark(const BenchOptions& options, std::ostream& log) {
  BenchRun run;
  const std::vector<std::string> scene_names = options.scenes.empty() ? procedural_scene_names() : options.scenes;
  const std::vector<SceneLabel> labels = label_scenes(scene_names);
  const HitTolerance tolerance;
  std::ofstream csv;
  if (!options.explain_csv_path.empty()) {
    csv.open(options.explain_csv_path);
    if (!csv) throw std::runtime_error("cannot open '" + options.explain_csv_path + "' for writing");
  }
  bool csv_header = true;
  const TracerOptions tracer_options = tracer_options_for(options);
  const std::string reference = reference_method(options.methods);
  const std::vector<std::string> order = reference_first(options.methods);
  const bool needs_primary_hits = std::any_of(options.kinds.begin(), options.kinds.end(),
                                              [](const std::string& k) { return k != "primary"; });

  for (size_t s = 0; s < scene_names.size(); ++s) {
    const LoadedScene scene = load_scene(scene_names[s]);
    const SceneLabel& label = labels[s];
    log << "scene " << label.name << (label.file ? " (" + *label.file + ")" : std::string()) << ": "
        << scene.mesh.triangle_count() << " triangles, camera "
        << (scene.camera_from_file ? "from the file" : "framing the bounds") << "\n";
    // Built on first need: 120 bytes per triangle, only where two methods return different triangles.
    std::optional<DoubleOracle> oracle;
    const auto get_oracle = [&]() -> const DoubleOracle& {
      if (!oracle) oracle.emplace(scene.mesh);
      return *oracle;
    };
    // Each stream gets a fresh tracer per method (so that its first call is a cold one); the build is timed once.
    std::map<std::string, double> build_ms;
    for (const std::string& m : order) {
      auto tracer = make_bench_tracer(m, tracer_options);
      tracer->set_scene(scene.mesh);
      build_ms[m] = tracer->build_ms();
      log << "  build " << std::left << std::setw(20) << m << std::right << std::fixed << std::setprecision(1)
          << build_ms[m] << " ms\n";
    }
    // Secondary streams start where the camera rays hit; Embree finds those fastest. Which tracer does it does
    // not matter for the measurement, only for which stream is measured.
    std::unique_ptr<Tracer> primary_tracer = make_tracer(needs_primary_hits ? "embree" : "naive", tracer_options);
    if (needs_primary_hits) primary_tracer->set_scene(scene.mesh);  // (naive: unused, only primary kinds)

    for (const int size : options.sizes) {
      BenchStreams streams(scene, size, options.spp, options.seed);
      for (const std::string& kind : options.kinds) {
        const RayStream& rays = streams.stream(kind, *primary_tracer);
        HitStream reference_hits, hits;
        prime_memory_for(rays);
        for (const std::string& method : order) {
          BenchResult r;
          {
            auto tracer = make_bench_tracer(method, tracer_options);
            tracer->set_scene(scene.mesh);
            r = measure(*tracer, rays, options.repeat, hits);
          }
          label_result(r, label.name, label.file, scene.mesh.triangle_count(), size, kind, method, options,
                       build_ms[method]);
          if (method == reference) {
            reference_hits = std::move(hits);
          } else {
            compare_with_reference(rays, reference_hits, hits, reference, get_oracle, tolerance, r);
          }
          log << "  " << label.name << " " << size << " " << std::left << std::setw(9) << kind << " "
              << std::setw(20) << method << std::right << std::fixed << std::setprecision(1) << std::setw(10)
              << r.trace_ms << " ms warm (setup " << std::setprecision(1) << r.setup_ms << "), cold " << r.cold_ms
              << " (setup " << r.cold_setup_ms << ") " << std::setprecision(2) << std::setw(8) << r.mrays_per_s()
              << " Mrays/s  "
              << r.rays << " rays, " << r.hits << " hits";
          if (!r.reference.empty()) {
            log << "; vs " << reference << ": " << r.mismatches << " mismatches, " << r.t_mismatches
                << " t mismatches, " << r.ties << " ties, " << r.t_ulp_differences << " t ulp differences";
          }
          log << "\n";
          const uint64_t not_identical = r.t_ulp_differences + r.t_mismatches + r.ties + r.mismatches;
          if (!r.reference.empty() && is_dacrt_method(method) && is_dacrt_method(reference) && not_identical > 0) {
            ++run.dacrt_disagreements;
            log << "!!!!!!!! WARNING: " << method << " and " << reference << " disagree on " << label.name << " "
                << size << " " << kind << ": " << r.mismatches + r.ties << " rays hit different triangles, "
                << r.t_mismatches + r.t_ulp_differences << " the same triangle at a different t (of " << r.rays
                << " rays). DACRT methods must agree exactly. !!!!!!!!\n";
          }
          if (!r.reference.empty() && options.explain_mismatches > 0) {
            const std::vector<uint32_t> origins = streams.origin_triangles(kind);
            const MismatchExplanation e = explain_mismatches(get_oracle(), rays, reference_hits, hits, &origins,
                                                             options.explain_mismatches, tolerance);
            if (e.disagreements > 0) print_explanation(e, reference, method, 2, "    ", log);
            r.explained = true;
            r.explained_disagreements = e.disagreements;
            r.explained_sample = e.sample.size();
            r.explained_counts = e.counts;
            if (csv.is_open()) {
              write_explanation_csv(e, rays, label.name + "/" + std::to_string(size) + "/" + kind + "/" + method,
                                    csv_header, csv);
              csv_header = false;
            }
          }
          log.flush();
          run.results.push_back(std::move(r));
        }
      }
    }
  }
  return run;
}

}  // namespace dacrt::bench
