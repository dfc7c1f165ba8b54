#include "dacrt/dacrt_tracer.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <x86intrin.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <numeric>
#include <stdexcept>

#include "dacrt/conservative_box.h"
#include "dacrt/dacrt_recursion.h"

namespace dacrt {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

}  // namespace

DacrtTracer::DacrtTracer(std::string name, const TracerOptions& options)
    : name_(std::move(name)), options_(options), kernels_(kernels_for(options.isa)) {
  validate_config(options_.dacrt);
  if (options_.threads < 1) throw std::invalid_argument("threads must be at least 1");
  if (options_.chunks_per_thread < 1) throw std::invalid_argument("chunks_per_thread must be at least 1");
}

void DacrtTracer::set_scene(const TriangleMesh& mesh) {
  const auto start = Clock::now();
  validate_mesh(mesh, name_ + " scene");
  if (cancel_requested()) return;
  TriangleSoup soup = TriangleSoup::from_mesh(mesh, cancel_flag());
  if (cancel_requested()) return;  // the soup may be incomplete: the previous scene stays
  soup_ = std::move(soup);
  build_ms_ = ms_since(start);
}

TraceStats DacrtTracer::trace_closest(const RayStream& rays, HitStream& hits) {
  const auto start = Clock::now();
  TraceStats stats = trace(rays, false);
  const auto write_start = Clock::now();
  prepared_.write_hits(hits, options_.threads, cancel_flag());
  stats.setup_ms += ms_since(write_start);
  stats.trace_ms = ms_since(start);
  return stats;
}

TraceStats DacrtTracer::trace_any(const RayStream& rays, OcclusionStream& occluded) {
  const auto start = Clock::now();
  TraceStats stats = trace(rays, true);
  const auto write_start = Clock::now();
  prepared_.write_occlusion(occluded, options_.threads, cancel_flag());
  stats.setup_ms += ms_since(write_start);
  stats.trace_ms = ms_since(start);
  return stats;
}

TraceStats DacrtTracer::trace(const RayStream& rays, bool any_hit) {
  const auto start = Clock::now();
  TraceStats stats;
  stats.rays = rays.size();
  prepared_.prepare(rays, options_.threads, cancel_flag());
  const size_t n = rays.size();
  if (n == 0 || soup_.hittable.empty() || cancel_requested()) {
    stats.setup_ms = ms_since(start);
    return stats;
  }
  const float scene_scale = std::max(max_abs_component(soup_.scene_bounds.lo), max_abs_component(soup_.scene_bounds.hi));
  const float absolute_padding = kAbsoluteBoxPaddingScale * (scene_scale + prepared_.max_abs_origin());
  stats.setup_ms = ms_since(start);

  // One thread: one recursion over the whole stream (the seed paper's setting). More: the stream is cut into
  // contiguous chunks (coherent pieces of a camera stream), each an independent recursion with its own triangle
  // index array; the chunks share no ray record, so they share no write. Chunk bounds are multiples of 64 so
  // that each chunk owns whole words of the bit mask.
  const int threads = options_.threads;
  // Each chunk partitions the whole triangle set again, level by level, whatever its ray count: a chunk must
  // bring enough rays to pay for that, or a small stream (a renderer's late bounce: 978 rays cut into 15 chunks
  // of 64, each binning 70K triangles) costs more on two threads than on one. So a chunk gets at least
  // kChunkRaysPerTriangle rays per triangle [D, issue 9]; smaller streams are traced as one chunk.
  constexpr size_t kChunkRaysPerTriangle = 2;
  const size_t min_chunk_rays = std::max<size_t>(64, kChunkRaysPerTriangle * soup_.hittable.size());
  size_t chunks = threads == 1 ? 1
                               : std::max<size_t>(1, std::min(n / min_chunk_rays,
                                                              size_t(threads) * size_t(options_.chunks_per_thread)));
  if (chunks > size_t(threads)) chunks -= chunks % size_t(threads);  // whole rounds: no thread idles at the end
  inside_bits_.resize(n / 64 + chunks + 1);
  const auto traverse_start = Clock::now();
  const uint64_t traverse_start_tsc = __rdtsc();
  std::mutex stats_mutex;
  tbb::enumerable_thread_specific<std::vector<TriangleRecord>> tris_per_thread;
  auto run_chunk = [&](size_t chunk) {
    const size_t begin = chunk == 0 ? 0 : (n * chunk / chunks) / 64 * 64;
    const size_t end = chunk + 1 == chunks ? n : (n * (chunk + 1) / chunks) / 64 * 64;
    std::vector<TriangleRecord>& tris = tris_per_thread.local();
    tris = soup_.hittable;
    auto ctx = std::make_unique<TraversalContext>(TraversalContext{kernels_, options_.dacrt, soup_,
                                                                   prepared_.arrays(), inside_bits_.data() + begin / 64,
                                                                   absolute_padding, any_hit, cancel_flag(), {}, {}});
    if (options_.profile) {
      ctx->stats.profile = std::make_shared<TraceProfile>();
      ctx->profile = ctx->stats.profile.get();
      ctx->measure_split_choices = options_.profile_split_choices;
    }
    trace_chunk(*ctx, begin, end - begin, tris.data());
    std::lock_guard lock(stats_mutex);
    stats.merge_counters(ctx->stats);
  };
  if (chunks == 1) {
    run_chunk(0);
  } else {
    tbb::task_arena arena(threads);
    arena.execute([&] {
      tbb::parallel_for(size_t(0), chunks, [&](size_t chunk) { run_chunk(chunk); });
    });
  }
  stats.rays = n;
  stats.traverse_ms = ms_since(traverse_start);
  if (stats.profile && stats.traverse_ms > 0) {
    stats.profile->cycles_per_ms = double(__rdtsc() - traverse_start_tsc) / stats.traverse_ms;
  }
  return stats;
}

}  // namespace dacrt
