#pragma once
// What one recursion (one chunk of the ray stream) carries down: read-only scene data and kernels, its own
// triangle index array, mask words and sample buffer, and its own statistics (merged after the chunk, no atomics).
// The caller's cancel flag is the one thing it reads that another thread may write.

#include <atomic>
#include <cstdint>

#include "dacrt/dacrt_config.h"
#include "dacrt/kernels/kernel_table.h"
#include "dacrt/triangle_soup.h"
#include "trace/trace_stats.h"

namespace dacrt {

struct TraversalContext {
  const KernelTable& kernels;
  const DacrtConfig& config;
  const TriangleSoup& soup;
  RayArrays rays;
  uint64_t* inside_bits;     ///< one bit per ray of the chunk: the ray filter's mask (ray_filter.h)
  float absolute_padding;    ///< conservative_box.h: scale of the watertight test's tolerance
  bool any_hit;
  const std::atomic<bool>* cancel;  ///< Tracer::set_cancel_flag's flag, or nullptr; polled by every node
  TraceStats stats;
  SampleRays samples;
  TraceProfile* profile = nullptr;  ///< stats.profile when TracerOptions::profile, else null (phase_timer.h)
  /// TracerOptions::profile_split_choices: trace the SAH's alternative as well at the top-most sampled nodes whose
  /// sampled split differs (dacrt_recursion.cpp); false inside such a node, so that only the top-most are.
  bool measure_split_choices = false;
};

}  // namespace dacrt
