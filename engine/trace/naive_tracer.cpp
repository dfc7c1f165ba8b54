#include "trace/naive_tracer.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <numeric>
#include <stdexcept>

#include "dacrt/kernels/kernel_table.h"

namespace dacrt {
namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
constexpr size_t kRayBlock = 1024;
}  // namespace

NaiveTracer::NaiveTracer(const TracerOptions& options) : options_(options), kernels_(kernels_for(options.isa)) {
  if (options_.threads < 1) throw std::invalid_argument("threads must be at least 1");
}

void NaiveTracer::set_scene(const TriangleMesh& mesh) {
  const auto start = Clock::now();
  validate_mesh(mesh, "naive scene");
  if (cancel_requested()) return;
  TriangleSoup soup = TriangleSoup::from_mesh(mesh, cancel_flag());
  if (cancel_requested()) return;  // the soup may be incomplete: the previous scene stays
  soup_ = std::move(soup);
  build_ms_ = ms_since(start);
}

TraceStats NaiveTracer::trace_closest(const RayStream& rays, HitStream& hits) {
  TraceStats stats = trace(rays, false);
  prepared_.write_hits(hits, options_.threads, cancel_flag());
  return stats;
}

TraceStats NaiveTracer::trace_any(const RayStream& rays, OcclusionStream& occluded) {
  TraceStats stats = trace(rays, true);
  prepared_.write_occlusion(occluded, options_.threads, cancel_flag());
  return stats;
}

TraceStats NaiveTracer::trace(const RayStream& rays, bool any_hit) {
  const auto start = Clock::now();
  TraceStats stats;
  prepared_.prepare(rays, options_.threads, cancel_flag());
  const size_t n = rays.size();
  const auto leaf = any_hit ? kernels_.leaf_any : kernels_.leaf_closest;
  const size_t blocks = (n + kRayBlock - 1) / kRayBlock;
  // The counters say what was done, so a cancelled call reports only the blocks it ran.
  std::atomic<uint64_t> rays_tested{0}, blocks_run{0};
  auto run_block = [&](size_t b) {
    if (cancel_requested()) return;  // Tracer::set_cancel_flag: the remaining blocks are skipped
    const size_t begin = b * kRayBlock, count = std::min(n, begin + kRayBlock) - begin;
    leaf(prepared_.arrays(), soup_.vertices.data(), begin, count, soup_.hittable.data(), soup_.hittable.size());
    rays_tested.fetch_add(count, std::memory_order_relaxed);
    blocks_run.fetch_add(1, std::memory_order_relaxed);
  };
  tbb::task_arena arena(options_.threads);
  arena.execute([&] { tbb::parallel_for(size_t(0), blocks, run_block); });
  stats.rays = n;
  stats.ray_triangle_tests = rays_tested.load() * soup_.hittable.size();
  stats.leaves = blocks_run.load();
  stats.trace_ms = stats.traverse_ms = ms_since(start);
  return stats;
}

}  // namespace dacrt
