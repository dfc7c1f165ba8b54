#pragma once
// One measured trace: a method on one stream (scene x image size x ray kind), with every counter it reported.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "mismatch_explainer.h"
#include "trace/trace_stats.h"

namespace dacrt::bench {

struct BenchResult {
  std::string scene;            ///< unique within the run (scene_naming.h)
  std::optional<std::string> scene_file;  ///< the glTF path as given; none for a procedural scene
  uint64_t triangles = 0;
  int size = 0;                ///< image width = height
  int spp = 0;
  std::string kind;            ///< primary, secondary, diffuse
  std::string method;
  int threads = 1;
  uint64_t rays = 0;
  uint64_t hits = 0;           ///< rays with a closest hit
  double build_ms = 0;         ///< the tracer's set_scene for this scene
  /// Warm: the median of the --repeat calls that follow the first (TraceStats::trace_ms of that run); the
  /// tracer's working buffers exist and are touched, as in a renderer's steady state.
  double trace_ms = 0;
  double setup_ms = 0;         ///< of the warm median run: all but the traversal (records, results back)
  double traverse_ms = 0;      ///< of the warm median run: the recursion, or Embree's traversal
  double warm_min_ms = 0;      ///< the fastest warm run, for reference
  /// Cold: the first call on a tracer that has just been given the scene (its buffers not yet allocated).
  double cold_ms = 0, cold_setup_ms = 0, cold_traverse_ms = 0;
  TraceStats stats;            ///< counters of the warm median run (the methods are deterministic)

  // Against the reference (hit_comparison.h has the rule and the tolerances). Every ray is in exactly one of
  // identical, t_ulp_differences, t_mismatches, ties and mismatches.
  std::string reference;       ///< the method whose hits these were compared with (empty for itself)
  uint64_t identical = 0;      ///< same triangle (or both miss), same t bit for bit
  uint64_t t_ulp_differences = 0;  ///< same triangle, t differs within tolerance
  uint64_t t_mismatches = 0;   ///< same triangle, t beyond tolerance
  uint64_t ties = 0;           ///< another triangle at the same distance, both confirmed by the oracle
  uint64_t mismatches = 0;     ///< a different answer: hit vs miss, t beyond tolerance, or a triangle not met

  /// --explain-mismatches: the double-precision oracle's classes over a sample of the disagreements
  /// (mismatch_explainer.h), indexed by DisagreementClass; `explained` is false when not asked.
  bool explained = false;
  uint64_t explained_disagreements = 0;
  uint64_t explained_sample = 0;
  std::array<uint64_t, kDisagreementClasses> explained_counts{};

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
