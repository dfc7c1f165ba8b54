#include "bench_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>

#include "bench_methods.h"
#include "bench_streams.h"
#include "memory_probe.h"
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

void compare_hits(const HitStream& reference, const HitStream& hits, BenchResult& r) {
  for (size_t i = 0; i < hits.size(); ++i) {
    if (hits.prim[i] != reference.prim[i]) {
      ++r.mismatches;
    } else if (hits.hit(i) && hits.t[i] != reference.t[i]) {
      ++r.t_mismatches;
    }
  }
}

}  // namespace

BenchRun run_benchmark(const BenchOptions& options, std::ostream& log) {
  BenchRun run;
  const std::vector<std::string> scene_names = options.scenes.empty() ? procedural_scene_names() : options.scenes;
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

  for (const std::string& scene_name : scene_names) {
    const LoadedScene scene = load_scene(scene_name);
    log << "scene " << scene.name << ": " << scene.mesh.triangle_count() << " triangles, camera "
        << (scene.camera_from_file ? "from the file" : "framing the bounds") << "\n";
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
          r.scene = scene.name;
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
            compare_hits(reference_hits, hits, r);
          }
          log << "  " << scene.name << " " << size << " " << std::left << std::setw(9) << kind << " "
              << std::setw(20) << b.method << std::right << std::fixed << std::setprecision(1) << std::setw(10)
              << r.trace_ms << " ms " << std::setprecision(2) << std::setw(8) << r.mrays_per_s() << " Mrays/s  "
              << r.rays << " rays, " << r.hits << " hits";
          if (!r.reference.empty()) log << ", " << r.mismatches << " mismatches vs " << reference;
          log << "\n";
          if (!r.reference.empty() && is_dacrt_method(b.method) && is_dacrt_method(reference) &&
              (r.mismatches > 0 || r.t_mismatches > 0)) {
            ++run.dacrt_disagreements;
            log << "!!!!!!!! WARNING: " << b.method << " and " << reference << " disagree on " << scene.name << " "
                << size << " " << kind << ": " << r.mismatches << " rays hit different triangles, "
                << r.t_mismatches << " the same triangle at a different t (of " << r.rays
                << " rays). DACRT methods must agree exactly. !!!!!!!!\n";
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
