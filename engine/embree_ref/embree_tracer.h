#pragma once
// The Embree 3 reference tracer: the same Tracer interface as the DACRT methods, backed by Embree's BVH and its
// stream API (rtcIntersect1M / rtcOccluded1M). Like Mitsuba's swappable scene_embree.inl backend, it is the one
// place that sees embree3/rtcore.h; this header keeps Embree's handles behind a pimpl so nothing else needs them.
//
// Semantics differ from the DACRT tracers in two measure-zero ways, which is why cross-checks count mismatches:
// Embree's default kernels accept hits with tnear < t <= tfar (a hit exactly at tmin is dropped; with
// EmbreeOptions::robust the start is inclusive too, as ours), and at equal t Embree may return either triangle,
// not necessarily the lower index.

#include <memory>
#include <string>
#include <string_view>

#include "trace/tracer.h"

namespace dacrt {

struct EmbreeOptions {
  /// RTC_SCENE_FLAG_ROBUST: Embree's robust traversal and triangle test, slower; it also counts hits at t == tmin.
  /// Off by default because the reference numbers should be what an Embree user gets out of the box.
  bool robust = false;
  /// Rays handed to one rtcIntersect1M / rtcOccluded1M call, converted from our SoA into one reused buffer; also
  /// the unit of parallel work. [D] Measured single-threaded on bunny.glb (69,630 triangles) with 1M random rays:
  /// closest hit is flat from 256 to 4096 rays (within 3%), 64 costs 6% and 16 costs 15%; any hit still gains
  /// 3% from 256 to 512. 512 keeps 8 tasks in a 64x64 tile.
  int chunk_rays = 512;
  /// The device configuration string (e.g. "isa=avx2" to pin Embree's kernels in a benchmark or a test; never
  /// name an ISA the CPU lacks: Embree would run its kernels anyway and fault). Empty by default. When
  /// DACRT_MAX_ISA is set (simd/cpu_isa.h), ",max_isa=<it>" is appended.
  std::string device_config;
  /// Embree's dynamic scene (RTC_SCENE_FLAG_DYNAMIC, scene quality LOW, geometry RTC_BUILD_QUALITY_REFIT;
  /// embree_refit.h): a set_scene whose mesh has the same vertex count and indices as the last one only moves
  /// the vertices and refits the BVH, the cheapest per-frame update Embree offers for a deforming mesh. Off by
  /// default: a refitted BVH keeps the first frame's topology and traces slower as the mesh moves from it.
  bool refit = false;
};

class EmbreeTracer final : public Tracer {
 public:
  /// Creates the Embree device, limited to options.threads threads. Throws std::invalid_argument for
  /// options.threads < 1 or embree.chunk_rays < 1, std::runtime_error when Embree refuses the device.
  ///
  /// The thread limit is a task_arena around the BVH build and the traversal, not Embree's "threads=N", which
  /// would become a process-wide tbb::global_control and silently cap every other TBB loop (DACRT's included).
  explicit EmbreeTracer(const TracerOptions& options, const EmbreeOptions& embree = {});
  ~EmbreeTracer() override;
  EmbreeTracer(const EmbreeTracer&) = delete;
  EmbreeTracer& operator=(const EmbreeTracer&) = delete;

  std::string_view name() const override;
  /// Validates the mesh (SceneError), copies it into Embree buffers and commits a BVH (RTC_BUILD_QUALITY_MEDIUM).
  /// Replaces any previous scene; if anything throws, or the cancel flag (Tracer::set_cancel_flag) stops the
  /// build through Embree's progress monitor, the previous scene stays in place.
  /// With EmbreeOptions::refit, a mesh of the last one's topology refits instead; a refit that is cancelled or
  /// fails leaves no scene (its vertices have already moved), so the next set_scene builds anew.
  void set_scene(const TriangleMesh& mesh) override;
  /// Wall time of the last set_scene, validation, copy and commit included.
  double build_ms() const override { return build_ms_; }
  /// Throws RayError for bad rays, std::logic_error before the first set_scene, std::runtime_error on an Embree
  /// error. Resizes `hits` to the stream. Only rays, trace_ms and traverse_ms are filled in: Embree keeps no
  /// counters we could report.
  TraceStats trace_closest(const RayStream& rays, HitStream& hits) override;
  /// As trace_closest; resizes `occluded` to the stream.
  TraceStats trace_any(const RayStream& rays, OcclusionStream& occluded) override;

 private:
  /// EmbreeOptions::refit with a mesh that fits the built scene: move its vertices, commit (refit).
  void refit_scene(const TriangleMesh& mesh);

  struct Impl;  // owns the RTCDevice and RTCScene (embree_tracer.cpp)
  std::unique_ptr<Impl> impl_;
  double build_ms_ = 0;
};

/// The factory entry for "embree" (trace/tracer_factory.cpp).
std::unique_ptr<Tracer> make_embree_tracer(const TracerOptions& options, const EmbreeOptions& embree = {});

}  // namespace dacrt
