#include "bench_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "bench_methods.h"
#include "bench_streams.h"
#include "double_oracle.h"
#include "hit_comparison.h"
#include "memory_probe.h"
#include "mismatch_explainer.h"
#include "mismatch_report.h"
#include "scene_naming.h"
#include "scene/procedural_scenes.h"
#include "scene/scene_source.h"

namespace dacrt::bench {
namespace {

struct BuiltTracer {
  std::string method;
  std::unique_ptr<Tracer> tracer;
  double build_ms = 0;
  size_t largest_stream = 0;  ///< tracers keep their per-ray scratch between calls, see measure()
};

/// The hits of the first DACRT method are the reference: DACRT is exact (closest hit, ties to the lower
/// triangle), so every other DACRT variant must reproduce them ray for ray; Embree may differ on ties and edges.
std::string reference_method(const std::vector<std::string>& methods) {
  for (const std::string& m : methods) {
    if (is_dacrt_method(m)) return m;
  }
  return methods.front();
}

/// Traces `rays` `repeat` times and measures them. Memory: the hit stream is allocated and touched before
/// the baseline is read, and freed heap pages are returned first, so peak - baseline is what the tracer itself
/// allocates during the call (for DACRT: reciprocal directions and ray index arrays). bytes_per_ray adds the
/// 32-byte ray and 8-byte hit that must exist for the call anyway: the memory per ray in flight. Anything else
/// alive (the camera stream a secondary stream came from, the reference hits) is in the baseline, not counted.
/// The tracers keep their scratch arrays between calls and only grow them, so the delta is their whole working
/// memory only when the stream is larger than any they traced before (`grows_scratch`); otherwise both per-ray
/// figures are NaN (null in JSON) rather than a misleading near-zero.
BenchResult measure(Tracer& tracer, const RayStream& rays, int repeat, bool grows_scratch, HitStream& hits) {
  BenchResult r;
  hits = HitStream{};
  hits.resize(rays.size());
  release_free_memory();
  r.rss_before_mb = current_rss_mb();
  r.peak_reset = reset_peak_rss();
  double best_ms = std::numeric_limits<double>::infinity();
  for (int run = 0; run < repeat; ++run) {
    const auto start = std::chrono::steady_clock::now();
    r.stats = tracer.trace_closest(rays, hits);
    const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    // TraceStats::trace_ms is the tracer's own wall time of the call; fall back to ours should it leave it unset.
    best_ms = std::min(best_ms, r.stats.trace_ms > 0 ? r.stats.trace_ms : wall_ms);
  }
  r.peak_rss_mb = peak_rss_mb();
  r.trace_ms = best_ms;
  r.rays = rays.size();
  r.hits = static_cast<uint64_t>(std::count_if(hits.prim.begin(), hits.prim.end(),
                                               [](uint32_t p) { return p != HitStream::kNoHit; }));
  if (grows_scratch && r.peak_reset && r.rays > 0 && r.rss_before_mb >= 0 && r.peak_rss_mb >= 0) {
    r.tracer_bytes_per_ray = std::max(0.0, r.peak_rss_mb - r.rss_before_mb) * 1024.0 * 1024.0 / double(r.rays);
    r.bytes_per_ray = r.tracer_bytes_per_ray + double(rays.bytes()) / double(r.rays) + 8.0;
  } else {
    r.tracer_bytes_per_ray = r.bytes_per_ray = std::numeric_limits<double>::quiet_NaN();
  }
  return r;
}

/// Whether comparing these hits needs the double-precision oracle: some ray hits different triangles on both sides.
bool triangles_differ(const HitStream& reference, const HitStream& hits) {
  for (size_t i = 0; i < hits.size(); ++i) {
    if (hits.prim[i] != reference.prim[i] && hits.hit(i) && reference.hit(i)) return true;
  }
  return false;
}

void store_counts(const HitCounts& c, BenchResult& r) {
  r.identical = c.identical;
  r.t_ulp_differences = c.t_ulp_differences;
  r.t_mismatches = c.t_mismatches;
  r.ties = c.ties;
  r.mismatches = c.mismatches;
}

}  // namespace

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
  TracerOptions tracer_options;
  tracer_options.threads = options.threads;
  tracer_options.isa = options.isa;
  tracer_options.dacrt = options.dacrt;
  tracer_options.chunks_per_thread = options.chunks_per_thread;
  const std::string reference = reference_method(options.methods);
  // The reference runs first on every stream, so every other method is compared as soon as it finishes.
  std::vector<std::string> order{reference};
  for (const std::string& m : options.methods) {
    if (m != reference) order.push_back(m);
  }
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
    std::vector<BuiltTracer> tracers;
    for (const std::string& m : order) {
      BuiltTracer b{m, make_bench_tracer(m, tracer_options)};
      b.tracer->set_scene(scene.mesh);
      b.build_ms = b.tracer->build_ms();
      log << "  build " << std::left << std::setw(20) << m << std::right << std::fixed << std::setprecision(1)
          << b.build_ms << " ms\n";
      tracers.push_back(std::move(b));
    }
    // Secondary streams start where the camera rays hit; Embree finds those fastest. Which tracer does it does
    // not matter for the measurement, only for which stream is measured.
    Tracer* primary_tracer = nullptr;
    std::unique_ptr<Tracer> own_primary_tracer;
    for (const BuiltTracer& b : tracers) {
      if (b.method == "embree") primary_tracer = b.tracer.get();
    }
    if (!primary_tracer && needs_primary_hits) {
      own_primary_tracer = make_tracer("embree", tracer_options);
      own_primary_tracer->set_scene(scene.mesh);
      primary_tracer = own_primary_tracer.get();
    }
    if (!primary_tracer) primary_tracer = tracers.front().tracer.get();  // unused: only primary kinds

    for (const int size : options.sizes) {
      BenchStreams streams(scene, size, options.spp, options.seed);
      for (const std::string& kind : options.kinds) {
        const RayStream& rays = streams.stream(kind, *primary_tracer);
        HitStream reference_hits, hits;
        for (BuiltTracer& b : tracers) {
          BenchResult r = measure(*b.tracer, rays, options.repeat, rays.size() > b.largest_stream, hits);
          b.largest_stream = std::max(b.largest_stream, rays.size());
          r.scene = label.name;
          r.scene_file = label.file;
          r.triangles = scene.mesh.triangle_count();
          r.size = size;
          r.spp = options.spp;
          r.kind = kind;
          r.method = b.method;
          r.threads = options.threads;
          r.build_ms = b.build_ms;
          if (b.method == reference) {
            reference_hits = std::move(hits);
          } else {
            r.reference = reference;
            const DoubleOracle* judge = triangles_differ(reference_hits, hits) ? &get_oracle() : nullptr;
            store_counts(compare_hits(rays, reference_hits, hits, judge, tolerance), r);
          }
          log << "  " << label.name << " " << size << " " << std::left << std::setw(9) << kind << " "
              << std::setw(20) << b.method << std::right << std::fixed << std::setprecision(1) << std::setw(10)
              << r.trace_ms << " ms " << std::setprecision(2) << std::setw(8) << r.mrays_per_s() << " Mrays/s  "
              << r.rays << " rays, " << r.hits << " hits";
          if (!r.reference.empty()) {
            log << "; vs " << reference << ": " << r.mismatches << " mismatches, " << r.t_mismatches
                << " t mismatches, " << r.ties << " ties, " << r.t_ulp_differences << " t ulp differences";
          }
          log << "\n";
          const uint64_t not_identical = r.t_ulp_differences + r.t_mismatches + r.ties + r.mismatches;
          if (!r.reference.empty() && is_dacrt_method(b.method) && is_dacrt_method(reference) && not_identical > 0) {
            ++run.dacrt_disagreements;
            log << "!!!!!!!! WARNING: " << b.method << " and " << reference << " disagree on " << label.name << " "
                << size << " " << kind << ": " << r.mismatches + r.ties << " rays hit different triangles, "
                << r.t_mismatches + r.t_ulp_differences << " the same triangle at a different t (of " << r.rays
                << " rays). DACRT methods must agree exactly. !!!!!!!!\n";
          }
          if (!r.reference.empty() && options.explain_mismatches > 0) {
            const std::vector<uint32_t> origins = streams.origin_triangles(kind);
            const MismatchExplanation e = explain_mismatches(get_oracle(), rays, reference_hits, hits, &origins,
                                                             options.explain_mismatches, tolerance);
            if (e.disagreements > 0) print_explanation(e, reference, b.method, 2, "    ", log);
            r.explained = true;
            r.explained_disagreements = e.disagreements;
            r.explained_sample = e.sample.size();
            r.explained_counts = e.counts;
            if (csv.is_open()) {
              write_explanation_csv(e, rays, label.name + "/" + std::to_string(size) + "/" + kind + "/" + b.method,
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
