#include "bench_runner.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "bench_methods.h"
#include "dacrt/huge_page_buffer.h"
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

/// The hits of the first DACRT method are the reference: DACRT is exact (closest hit, ties to the lower
/// triangle), so every other DACRT variant must reproduce them ray for ray; Embree may differ on ties and edges.
std::string reference_method(const std::vector<std::string>& methods) {
  for (const std::string& m : methods) {
    if (is_dacrt_method(m)) return m;
  }
  return methods.front();
}

/// Traces `rays` once cold and `repeat` times warm on a tracer built for this stream alone, and measures it.
/// Cold: the first call, which allocates and first touches the tracer's working buffers. Warm: the median of the
/// calls after it, which reuse them (how the renderer and the service call a tracer: once per bounce or job).
/// Memory: the hit stream is allocated and touched before the baseline is read, and freed heap pages are
/// returned first, so peak - baseline is what the tracer itself allocates for the stream (for DACRT: the ray
/// records, the mask, the triangle index array). bytes_per_ray adds the 32-byte ray and 8-byte hit that must
/// exist for the call anyway: the memory per ray in flight. Anything else alive (the camera stream a secondary
/// stream came from, the reference hits) is in the baseline, not counted.
BenchResult measure(Tracer& tracer, const RayStream& rays, int repeat, HitStream& hits) {
  BenchResult r;
  hits = HitStream{};
  hits.resize(rays.size());
  release_free_memory();
  r.rss_before_mb = current_rss_mb();
  r.peak_reset = reset_peak_rss();
  const auto timed_call = [&] {
    const auto start = std::chrono::steady_clock::now();
    TraceStats stats = tracer.trace_closest(rays, hits);
    // TraceStats::trace_ms is the tracer's own wall time of the call; fall back to ours should it leave it unset.
    if (stats.trace_ms <= 0) {
      stats.trace_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    return stats;
  };
  const TraceStats cold = timed_call();
  r.peak_rss_mb = peak_rss_mb();
  r.cold_ms = cold.trace_ms;
  r.cold_traverse_ms = cold.traverse_ms;
  r.cold_setup_ms = cold.trace_ms - cold.traverse_ms;
  std::vector<TraceStats> warm;
  for (int run = 0; run < repeat; ++run) warm.push_back(timed_call());
  std::sort(warm.begin(), warm.end(), [](const TraceStats& a, const TraceStats& b) { return a.trace_ms < b.trace_ms; });
  r.stats = warm[(warm.size() - 1) / 2];  // the lower median: a run that happened
  r.trace_ms = r.stats.trace_ms;
  r.traverse_ms = r.stats.traverse_ms;
  r.setup_ms = r.stats.trace_ms - r.stats.traverse_ms;
  r.warm_min_ms = warm.front().trace_ms;
  r.rays = rays.size();
  r.hits = static_cast<uint64_t>(std::count_if(hits.prim.begin(), hits.prim.end(),
                                               [](uint32_t p) { return p != HitStream::kNoHit; }));
  if (r.peak_reset && r.rays > 0 && r.rss_before_mb >= 0 && r.peak_rss_mb >= 0) {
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
  tracer_options.profile = options.profile;
  tracer_options.profile_split_choices = options.profile_split_choices;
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
        // Every method's cold call must find the memory system in the same state: the first large allocation of
        // a stream's size cost the first method up to 3x the setup of the next (Sibenik 2048^2: 810 ms against
        // 264 ms), as the kernel assembled fresh huge pages. So a buffer of the records' size is touched and
        // freed first, untimed.
        {
          HugePageBuffer prime;
          prime.reserve(48 * (rays.size() + 64));
          std::memset(prime.data(), 1, prime.capacity());
        }
        for (const std::string& method : order) {
          BenchResult r;
          {
            auto tracer = make_bench_tracer(method, tracer_options);
            tracer->set_scene(scene.mesh);
            r = measure(*tracer, rays, options.repeat, hits);
          }
          r.scene = label.name;
          r.scene_file = label.file;
          r.triangles = scene.mesh.triangle_count();
          r.size = size;
          r.spp = options.spp;
          r.kind = kind;
          r.method = method;
          r.threads = options.threads;
          r.build_ms = build_ms[method];
          if (method == reference) {
            reference_hits = std::move(hits);
          } else {
            r.reference = reference;
            const DoubleOracle* judge = triangles_differ(reference_hits, hits) ? &get_oracle() : nullptr;
            store_counts(compare_hits(rays, reference_hits, hits, judge, tolerance), r);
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
