#include "trace/naive_tracer.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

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
  soup_ = TriangleSoup::from_mesh(mesh);
  tri_ids_.resize(soup_.size());
  std::iota(tri_ids_.begin(), tri_ids_.end(), 0u);
  build_ms_ = ms_since(start);
}

TraceStats NaiveTracer::trace_closest(const RayStream& rays, HitStream& hits) { return trace(rays, hits, false); }

TraceStats NaiveTracer::trace_any(const RayStream& rays, OcclusionStream& occluded) {
  TraceStats stats = trace(rays, occlusion_hits_, true);
  occluded.resize(rays.size());
  for (size_t i = 0; i < rays.size(); ++i) occluded[i] = occlusion_hits_.prim[i] != HitStream::kNoHit;
  return stats;
}

TraceStats NaiveTracer::trace(const RayStream& rays, HitStream& hits, bool any_hit) {
  const auto start = Clock::now();
  TraceStats stats;
  prepared_.prepare(rays, hits, options_.threads);
  const size_t n = rays.size();
  std::vector<uint32_t> ray_ids(n);
  std::iota(ray_ids.begin(), ray_ids.end(), 0u);
  const auto leaf = any_hit ? kernels_.leaf_any : kernels_.leaf_closest;
  const size_t blocks = (n + kRayBlock - 1) / kRayBlock;
  auto run_block = [&](size_t b) {
    const size_t begin = b * kRayBlock, count = std::min(n, begin + kRayBlock) - begin;
    leaf(prepared_.arrays(), soup_.vertices.data(), ray_ids.data() + begin, count, tri_ids_.data(), tri_ids_.size());
  };
  tbb::task_arena arena(options_.threads);
  arena.execute([&] { tbb::parallel_for(size_t(0), blocks, run_block); });
  stats.rays = n;
  stats.ray_triangle_tests = uint64_t(n) * soup_.size();
  stats.leaves = blocks;
  stats.trace_ms = stats.traverse_ms = ms_since(start);
  return stats;
}

}  // namespace dacrt
