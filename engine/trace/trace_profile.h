#pragma once
// Where a DACRT trace spends its time (dacrt-bench --profile, TracerOptions::profile): cycles and work counts per
// phase of the recursion and per band of depths, plus what ray sampling decided. Off by default; when on, each
// timed region costs two rdtsc reads (~50 cycles), against at least one 64-ray filter or a leaf.

#include <array>
#include <cstdint>
#include <string_view>

namespace dacrt {

enum class TracePhase : int {
  sampling,        ///< drawing N_s rays and testing them against the candidate boxes (ours only)
  binning,         ///< triangle binning, candidate costs, triangle partition (and object-median fallbacks)
  classification,  ///< two-pass filter: the ray/box tests into the bit mask
  partition,       ///< two-pass filter: the swaps by the mask
  fused_filter,    ///< one-pass filter: box tests and swaps interleaved, 64 records at a time
  leaves,          ///< brute-force ray/triangle tests
  count
};
inline constexpr int kTracePhases = int(TracePhase::count);
inline std::string_view trace_phase_name(TracePhase phase) {
  switch (phase) {
    case TracePhase::sampling: return "sampling";
    case TracePhase::binning: return "binning";
    case TracePhase::classification: return "classification";
    case TracePhase::partition: return "partition";
    case TracePhase::fused_filter: return "one_pass_filter";
    case TracePhase::leaves: return "leaves";
    case TracePhase::count: break;
  }
  return "?";
}

/// Depth bands of 4 levels each; the last one holds every deeper node.
inline constexpr int kDepthBands = 9;
inline int depth_band(uint32_t depth) { return depth / 4 < kDepthBands - 1 ? int(depth / 4) : kDepthBands - 1; }

struct PhaseCounter {
  uint64_t cycles = 0;
  uint64_t calls = 0;
  uint64_t items = 0;   ///< rays tested (filters), swaps (partition), ray/triangle tests (leaves), triangles
                        ///< binned (binning), sampled ray/box tests (sampling)
  uint64_t swaps = 0;   ///< record exchanges (partition and fused_filter)
  void add(const PhaseCounter& o) { cycles += o.cycles; calls += o.calls; items += o.items; swaps += o.swaps; }
};

/// Alpha (the fraction of the sampled rays that meet a child box, Nabata eq. 2) in ten bins of 0.1.
inline constexpr int kAlphaBins = 10;

/// The work of one way of splitting: cycles, and the counters that explain them.
struct SplitWork {
  uint64_t cycles = 0, box_tests = 0, swaps = 0, triangle_tests = 0;
  void add(uint64_t c, uint64_t box, uint64_t sw, uint64_t tri) {
    cycles += c; box_tests += box; swaps += sw; triangle_tests += tri;
  }
  void add(const SplitWork& o) { add(o.cycles, o.box_tests, o.swaps, o.triangle_tests); }
};

/// TracerOptions::profile_split_choices: at the top-most sampled nodes whose sampled split differs from the SAH's,
/// the measured work of the children as chosen against that of the SAH's children (traced on a copy).
struct SplitChoiceCosts {
  uint64_t nodes = 0, rays = 0;
  SplitWork chosen, sah;
  void add(const SplitChoiceCosts& o) { nodes += o.nodes; rays += o.rays; chosen.add(o.chosen); sah.add(o.sah); }
};

struct TraceProfile {
  std::array<std::array<PhaseCounter, kDepthBands>, kTracePhases> phases{};
  double cycles_per_ms = 0;    ///< the time stamp counter's rate, measured against the clock over the call
  // Ray sampling (ours): the alphas of the children it chose, and how often its choices differ from Áfra's.
  std::array<uint64_t, kAlphaBins> alpha_histogram{};
  uint64_t sampled_splits = 0;          ///< sampled nodes whose split came from the sampled cost
  uint64_t splits_unlike_sah = 0;       ///< ... of which chose another candidate than the SAH would
  /// Over those: the sampled cost (eq. 2, in triangles a ray meets) of the SAH's candidate minus that of the
  /// chosen one, weighted by the node's ray count: the ray/triangle tests the choice predicts it saves.
  double predicted_tests_saved = 0;
  uint64_t sampled_orders = 0;          ///< sampled nodes whose order came from the samples
  uint64_t orders_unlike_first_ray = 0; ///< ... of which visit the other child first than Áfra's first ray would
  uint64_t skip_decisions = 0;          ///< children of sampled nodes that could skip their filter
  uint64_t skips = 0;                   ///< ... of which did
  SplitChoiceCosts split_choices;

  void add(const TraceProfile& o) {
    for (int p = 0; p < kTracePhases; ++p)
      for (int b = 0; b < kDepthBands; ++b) phases[p][b].add(o.phases[p][b]);
    for (int b = 0; b < kAlphaBins; ++b) alpha_histogram[b] += o.alpha_histogram[b];
    sampled_splits += o.sampled_splits;
    splits_unlike_sah += o.splits_unlike_sah;
    predicted_tests_saved += o.predicted_tests_saved;
    sampled_orders += o.sampled_orders;
    orders_unlike_first_ray += o.orders_unlike_first_ray;
    skip_decisions += o.skip_decisions;
    skips += o.skips;
    split_choices.add(o.split_choices);
  }
  void count_alpha(float alpha) {
    const int bin = int(alpha * kAlphaBins);
    ++alpha_histogram[bin < 0 ? 0 : (bin >= kAlphaBins ? kAlphaBins - 1 : bin)];
  }
  PhaseCounter total(TracePhase phase) const {
    PhaseCounter sum;
    for (const PhaseCounter& c : phases[int(phase)]) sum.add(c);
    return sum;
  }
  double ms(uint64_t cycles) const { return cycles_per_ms > 0 ? double(cycles) / cycles_per_ms : 0.0; }
};

}  // namespace dacrt
