#include "trace_measurement.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <limits>

#include "bench_methods.h"
#include "dacrt/huge_page_buffer.h"
#include "memory_probe.h"

namespace dacrt::bench {

std::string reference_method(const std::vector<std::string>& methods) {
  for (const std::string& m : methods) {
    if (is_dacrt_method(m)) return m;
  }
  return methods.front();
}

std::vector<std::string> reference_first(const std::vector<std::string>& methods) {
  const std::string reference = reference_method(methods);
  std::vector<std::string> order{reference};
  for (const std::string& m : methods) {
    if (m != reference) order.push_back(m);
  }
  return order;
}

TracerOptions tracer_options_for(const BenchOptions& options) {
  TracerOptions t;
  t.threads = options.threads;
  t.isa = options.isa;
  t.dacrt = options.dacrt;
  t.chunks_per_thread = options.chunks_per_thread;
  t.profile = options.profile;
  t.profile_split_choices = options.profile_split_choices;
  return t;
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

void label_result(BenchResult& r, const std::string& scene, const std::optional<std::string>& scene_file,
                  uint64_t triangles, int size, const std::string& kind, const std::string& method,
                  const BenchOptions& options, double build_ms) {
  r.scene = scene;
  r.scene_file = scene_file;
  r.triangles = triangles;
  r.size = size;
  r.spp = options.spp;
  r.kind = kind;
  r.method = method;
  r.threads = options.threads;
  r.build_ms = build_ms;
}

void compare_with_reference(const RayStream& rays, const HitStream& reference_hits, const HitStream& hits,
                            const std::string& reference, const std::function<const DoubleOracle&()>& oracle,
                            const HitTolerance& tolerance, BenchResult& r) {
  r.reference = reference;
  const DoubleOracle* judge = triangles_differ(reference_hits, hits) ? &oracle() : nullptr;
  store_counts(compare_hits(rays, reference_hits, hits, judge, tolerance), r);
}

void prime_memory_for(const RayStream& rays) {
  HugePageBuffer prime;
  prime.reserve(48 * (rays.size() + 64));
  std::memset(prime.data(), 1, prime.capacity());
}

}  // namespace dacrt::bench
