#include "embree_ref/embree_tracer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "embree_ref/embree_device.h"
#include "embree_ref/embree_refit.h"
#include "simd/cpu_isa.h"

namespace dacrt {

using embree_detail::EmbreeDevice;
using embree_detail::GeometryHandle;
using embree_detail::RefitTarget;
using embree_detail::SceneHandle;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string device_config(const TracerOptions& options, const EmbreeOptions& embree) {
  if (options.threads < 1) {
    throw std::invalid_argument("embree: threads must be at least 1, got " + std::to_string(options.threads));
  }
  if (embree.chunk_rays < 1) {
    throw std::invalid_argument("embree: chunk_rays must be at least 1, got " + std::to_string(embree.chunk_rays));
  }
  // No "threads=N": Embree turns it into a process-wide tbb::global_control that would also cap DACRT's
  // arenas. The build runs inside a task_arena of `threads` instead (set_scene), which bounds it just as well.
  std::string config = embree.device_config;
  // DACRT_MAX_ISA caps Embree's kernels as it caps ours. Embree parses the string in order and max_isa only
  // masks features away, so it narrows an isa= given before it and can never enable what the CPU lacks.
  if (const std::optional<CpuIsa> cap = max_isa_from_environment()) {
    config += (config.empty() ? "" : ",") + std::string("max_isa=") + cpu_isa_name(*cap);
  }
  return config;
}

// Our segment [tmin, tmax] maps onto Embree's [tnear, tfar]; mask all ones because the geometry keeps Embree's
// default mask, time 0 because nothing moves.
void load_ray(const RayStream& rays, size_t i, RTCRay& ray) {
  ray.org_x = rays.ox[i];
  ray.org_y = rays.oy[i];
  ray.org_z = rays.oz[i];
  ray.tnear = rays.tmin[i];
  ray.dir_x = rays.dx[i];
  ray.dir_y = rays.dy[i];
  ray.dir_z = rays.dz[i];
  ray.time = 0.f;
  ray.tfar = rays.tmax[i];
  ray.mask = ~0u;
  ray.id = static_cast<unsigned>(i);
  ray.flags = 0;
}

/// RTCProgressMonitorFunction for a BVH build: false stops it (rtcCommitScene then reports RTC_ERROR_CANCELLED).
/// Embree may call it from several build threads at once; a relaxed load is all it does.
bool keep_building(void* cancel_flag, double /*fraction*/) {
  return !static_cast<const std::atomic<bool>*>(cancel_flag)->load(std::memory_order_relaxed);
}

template <typename T>
T* require(T* handle, EmbreeDevice& device, const char* during) {
  device.throw_if_error(during);
  if (!handle) throw std::runtime_error(std::string("embree: ") + during + " returned null");
  return handle;
}

}  // namespace

struct EmbreeTracer::Impl {
  Impl(const TracerOptions& options, const EmbreeOptions& embree_options)
      : threads(options.threads), embree(embree_options), device(device_config(options, embree_options)) {
    if (threads > 1) arena.emplace(threads);
  }

  /// Calls trace_chunk(buffer, begin, end) for consecutive pieces of [0, n) of at most chunk_rays rays, in
  /// parallel when threads > 1. Each task allocates one buffer of Records for all the chunks it runs. Once
  /// `cancel` (may be null) reads true, the chunks not yet started are skipped.
  template <typename Record, typename TraceChunk>
  void for_each_chunk(size_t n, const std::atomic<bool>* cancel, const TraceChunk& trace_chunk) {
    const size_t chunk = static_cast<size_t>(embree.chunk_rays);
    const size_t chunk_count = (n + chunk - 1) / chunk;
    if (chunk_count == 0) return;
    auto run = [&](size_t first, size_t last) {
      std::vector<Record> buffer(chunk);
      for (size_t c = first; c < last; ++c) {
        if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) return;
        trace_chunk(buffer.data(), c * chunk, std::min(n, (c + 1) * chunk));
      }
    };
    if (!arena || chunk_count <= 1) {
      run(0, chunk_count);
      return;
    }
    arena->execute([&] {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, chunk_count),
                        [&](const tbb::blocked_range<size_t>& range) { run(range.begin(), range.end()); });
    });
  }

  /// Builds (or refits) the scene's BVH with at most `threads` threads.
  void commit(RTCScene to_commit) const {
    tbb::task_arena(threads).execute([&] { rtcCommitScene(to_commit); });
  }

  RTCScene committed_scene(const char* call) const {
    if (!scene.get()) throw std::logic_error(std::string("embree: ") + call + " called before set_scene");
    return scene.get();
  }

  int threads;
  EmbreeOptions embree;
  EmbreeDevice device;  // declared before scene, so the scene is released first
  SceneHandle scene;
  std::optional<RefitTarget> refit;  // with EmbreeOptions::refit: the geometry of `scene`, to move its vertices
  std::optional<tbb::task_arena> arena;  // only with threads > 1; one thread runs the chunks on the caller
};

EmbreeTracer::EmbreeTracer(const TracerOptions& options, const EmbreeOptions& embree)
    : impl_(std::make_unique<Impl>(options, embree)) {}

EmbreeTracer::~EmbreeTracer() = default;

std::string_view EmbreeTracer::name() const { return impl_->embree.refit ? "embree-refit" : "embree"; }

void EmbreeTracer::set_scene(const TriangleMesh& mesh) {
  const auto start = Clock::now();
  validate_mesh(mesh, "embree scene");
  if (cancel_requested()) return;  // the previous scene stays (Tracer::set_cancel_flag)
  if (impl_->refit && impl_->refit->fits(mesh)) {
    refit_scene(mesh);
    build_ms_ = ms_since(start);
    return;
  }
  const bool refit = impl_->embree.refit;
  EmbreeDevice& device = impl_->device;
  SceneHandle scene(rtcNewScene(device.get()));  // owned before any check can throw
  require(scene.get(), device, "rtcNewScene");
  rtcSetSceneFlags(scene.get(), RTCSceneFlags((impl_->embree.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE) |
                                              (refit ? embree_detail::kRefitSceneFlags : RTC_SCENE_FLAG_NONE)));
  rtcSetSceneBuildQuality(scene.get(), refit ? embree_detail::kRefitSceneQuality : RTC_BUILD_QUALITY_MEDIUM);
  std::optional<RefitTarget> refit_target;

  // An empty mesh is a valid scene that nothing hits: commit it without geometry rather than hand Embree empty
  // buffers.
  if (mesh.triangle_count() > 0) {
    GeometryHandle geometry(rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE));
    require(geometry.get(), device, "rtcNewGeometry");
    rtcSetGeometryBuildQuality(geometry.get(), refit ? embree_detail::kRefitGeometryQuality : RTC_BUILD_QUALITY_MEDIUM);
    // rtcSetNewGeometryBuffer over-allocates vertex buffers so Embree's 16-byte loads of the last float3 stay in
    // bounds (Embree 3 API docs, rtcSetNewGeometryBuffer); a shared buffer would need that padding by hand.
    static_assert(sizeof(Vec3f) == 3 * sizeof(float) && std::is_trivially_copyable_v<Vec3f>);
    void* vertices = require(rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                     sizeof(Vec3f), mesh.positions.size()),
                             device, "rtcSetNewGeometryBuffer(vertex)");
    std::memcpy(vertices, mesh.positions.data(), mesh.positions.size() * sizeof(Vec3f));
    void* indices = require(rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                    3 * sizeof(uint32_t), mesh.triangle_count()),
                            device, "rtcSetNewGeometryBuffer(index)");
    std::memcpy(indices, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t));
    rtcCommitGeometry(geometry.get());
    if (refit) refit_target.emplace(geometry.get(), static_cast<Vec3f*>(vertices), mesh);
    rtcAttachGeometry(scene.get(), geometry.get());  // the scene takes its own reference; ours goes with `geometry`
    device.throw_if_error("attaching the triangle geometry");
  }
  // With a cancel flag, the build asks it at every progress step (Embree's builders report as they go).
  const std::atomic<bool>* cancel = cancel_flag();
  if (cancel != nullptr) {
    rtcSetSceneProgressMonitorFunction(scene.get(), keep_building, const_cast<std::atomic<bool>*>(cancel));
  }
  impl_->commit(scene.get());
  if (cancel_requested()) {
    // Stopped (RTC_ERROR_CANCELLED, not an error of ours) or finished just as the flag rose: either way the
    // previous scene stays in place (Tracer::set_cancel_flag).
    device.clear_error();
    return;
  }
  device.throw_if_error("rtcCommitScene");

  impl_->scene = std::move(scene);
  impl_->refit = std::move(refit_target);
  build_ms_ = ms_since(start);
}

void EmbreeTracer::refit_scene(const TriangleMesh& mesh) {
  // Once the vertices move, the old BVH no longer bounds them: whatever stops the refit, no scene is left.
  impl_->refit->move_vertices(mesh);
  impl_->commit(impl_->scene.get());
  if (cancel_requested()) {
    impl_->device.clear_error();
    impl_->refit.reset();
    impl_->scene.reset();
    return;
  }
  try {
    impl_->device.throw_if_error("rtcCommitScene (refit)");
  } catch (...) {
    impl_->refit.reset();
    impl_->scene.reset();
    throw;
  }
}

TraceStats EmbreeTracer::trace_closest(const RayStream& rays, HitStream& hits) {
  const auto start = Clock::now();
  validate_rays(rays);
  RTCScene scene = impl_->committed_scene("trace_closest");
  const size_t n = rays.size();
  hits.resize(n);

  impl_->for_each_chunk<RTCRayHit>(n, cancel_flag(), [&](RTCRayHit* buffer, size_t begin, size_t end) {
    const size_t count = end - begin;
    for (size_t k = 0; k < count; ++k) {
      load_ray(rays, begin + k, buffer[k].ray);
      buffer[k].hit.geomID = RTC_INVALID_GEOMETRY_ID;
      buffer[k].hit.primID = RTC_INVALID_GEOMETRY_ID;
      buffer[k].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcIntersect1M(scene, &context, buffer, static_cast<unsigned>(count), sizeof(RTCRayHit));
    for (size_t k = 0; k < count; ++k) {
      const bool hit = buffer[k].hit.geomID != RTC_INVALID_GEOMETRY_ID;
      hits.t[begin + k] = hit ? buffer[k].ray.tfar : rays.tmax[begin + k];
      hits.prim[begin + k] = hit ? buffer[k].hit.primID : HitStream::kNoHit;
    }
  });
  impl_->device.throw_if_error("rtcIntersect1M");

  TraceStats stats;
  stats.rays = n;
  stats.trace_ms = stats.traverse_ms = ms_since(start);
  return stats;
}

TraceStats EmbreeTracer::trace_any(const RayStream& rays, OcclusionStream& occluded) {
  const auto start = Clock::now();
  validate_rays(rays);
  RTCScene scene = impl_->committed_scene("trace_any");
  const size_t n = rays.size();
  occluded.resize(n);

  impl_->for_each_chunk<RTCRay>(n, cancel_flag(), [&](RTCRay* buffer, size_t begin, size_t end) {
    const size_t count = end - begin;
    for (size_t k = 0; k < count; ++k) load_ray(rays, begin + k, buffer[k]);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcOccluded1M(scene, &context, buffer, static_cast<unsigned>(count), sizeof(RTCRay));
    // Embree marks an occluded ray by setting tfar to -inf (rtcOccluded1 docs); nothing else changes.
    for (size_t k = 0; k < count; ++k) occluded[begin + k] = buffer[k].tfar == -std::numeric_limits<float>::infinity();
  });
  impl_->device.throw_if_error("rtcOccluded1M");

  TraceStats stats;
  stats.rays = n;
  stats.trace_ms = stats.traverse_ms = ms_since(start);
  return stats;
}

std::unique_ptr<Tracer> make_embree_tracer(const TracerOptions& options, const EmbreeOptions& embree) {
  return std::make_unique<EmbreeTracer>(options, embree);
}

}  // namespace dacrt
