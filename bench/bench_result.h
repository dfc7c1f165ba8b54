#pragma once
// One measured trace: a method on one stream (scene x image size x ray kind), with every counter it reported.

#include <cstdint>
#include <string>

#include "trace/trace_stats.h"

namespace dacrt::bench {

struct BenchResult {
  std::string scene;
  uint64_t triangles = 0;
  int size = 0;                ///< image width = height
  int spp = 0;
  std::string kind;            ///< primary, secondary, diffuse
  std::string method;
  int threads = 1;
  uint64_t rays = 0;
  uint64_t hits = 0;           ///< rays with a closest hit
  double build_ms = 0;         ///< the tracer's set_scene for this scene
  double trace_ms = 0;         ///< TraceStats::trace_ms, the fastest of --repeat runs
  TraceStats stats;            ///< counters of the last run (the methods are deterministic)

  std::string reference;       ///< the method whose hits these were compared with (empty for itself)
  uint64_t mismatches = 0;     ///< rays whose closest triangle differs from the reference's
  uint64_t t_mismatches = 0;   ///< rays with the same triangle but a different t (bitwise)

  // Memory, from /proc/self/status around the trace calls (see bench_runner.cpp for what each measures).
  double rss_before_mb = 0;
  double peak_rss_mb = 0;
  bool peak_reset = false;         ///< false: clear_refs was refused and peak_rss_mb is the run's peak so far
  /// (peak - rss_before) / rays: the tracer's own working memory per ray. NaN when the tracer already holds
  /// scratch for a stream this large from an earlier call, or when the peak could not be reset.
  double tracer_bytes_per_ray = 0;
  double bytes_per_ray = 0;        ///< tracer_bytes_per_ray + the stream and its hits (40 bytes): all in flight

  double mrays_per_s() const { return trace_ms > 0 ? double(rays) / (trace_ms * 1e3) : 0.0; }
};

}  // namespace dacrt::bench
