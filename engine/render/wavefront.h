#pragma once
// The wavefront path tracer: a wave of paths (a contiguous range of path ids) goes through the bounce loop
// together. Per bounce: one closest-hit trace of every live path (plus continuation traces through alpha
// cut-outs), shading of every hit, one shadow-ray stream for next-event estimation traced with any-hit, and a
// stable compaction of the surviving paths into the next bounce's stream.
//
// Path ids are sample-major, id = sample * pixels + pixel, so a wave is a run of whole or partial sample
// passes over the image, and every random number is keyed by (seed, pixel, sample, bounce, dimension).

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "math/vec3.h"
#include "rays/ray_stream.h"
#include "render/camera.h"
#include "render/effects.h"
#include "render/environment.h"
#include "render/lights.h"
#include "render/parallel.h"
#include "render/progress_tracker.h"
#include "render/sampling.h"
#include "render/render_settings.h"
#include "render/render_statistics.h"
#include "render/surface.h"
#include "trace/tracer.h"

namespace dacrt {

/// std::allocator that default-initialises (leaves trivial types uninitialised) on resize: a path-state buffer
/// of 16M entries is then not zero-filled, and its pages are only touched where paths live.
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <typename U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// What stays fixed for the whole render.
struct RenderContext {
  const RenderSettings& settings;
  const EffectSet& effects;
  const SurfaceShader& shader;
  const LightSampler& lights;
  const Environment& environment;
  const PinholeCamera& camera;
  Tracer& tracer;
  ParallelRunner& parallel;
};

/// Per-path results of one wave, indexed by path id - the wave's first id.
struct WaveFilm {
  std::vector<Vec3f> radiance;
  std::vector<uint8_t> covered;  ///< the camera ray hit geometry (not cut away)
  std::vector<Vec3f> albedo;     ///< with AOVs: first-hit base colour
  std::vector<Vec3f> normal;     ///< with AOVs: first-hit shading normal, facing the camera
  std::vector<float> depth;      ///< with AOVs: first-hit distance from the eye
  void reset(size_t paths, bool aovs);
};

class WavefrontIntegrator {
 public:
  /// Paths that pass this many cut-away surfaces in one segment take the next hit as opaque (a bound on the
  /// work of one bounce; 32 stacked leaves is far beyond glTF foliage cards).
  static constexpr int kMaxAlphaLayers = 32;

  WavefrontIntegrator(const RenderContext& context, RenderStatistics& statistics, ProgressTracker& progress);

  /// Renders paths [first, first + count) into `film` (reset here). Adds to the statistics' per-bounce
  /// entries. Reports the start of each bounce's trace and shade phase, with its ray count, as wave `wave`;
  /// throws RenderCancelled from the progress callback, or as soon as the settings' cancel flag is seen.
  void render_wave(uint64_t first, size_t count, uint64_t wave, WaveFilm& film);

 private:
  struct PathState {
    uint32_t path;     ///< index in the wave
    float prev_pdf;    ///< density of the BSDF sample that started this segment; 0 for camera or delta samples
    float travelled;   ///< distance from the segment's vertex to this ray's origin (after alpha continuations)
    Vec3f throughput;
  };
  /// A shadow ray and what it carries if unblocked, written by the block that shaded its path.
  struct ShadowRecord {
    Vec3f origin, direction;
    float tmax;
    Vec3f light;
    uint32_t path;
  };
  struct Counters;

  void generate_camera_rays(uint64_t first, size_t count);
  /// The texture footprint of a camera ray's hit (bounce 0), from the pixel's ray differentials.
  void set_camera_footprint(SurfaceHit& h, uint32_t path) const;
  /// The tracer's calls, followed by RenderCancelled if the cancel flag was raised meanwhile: a call that
  /// stopped early returned garbage, which must not reach the film.
  TraceStats trace_closest(const RayStream& rays, HitStream& hits);
  TraceStats trace_any(const RayStream& rays, OcclusionStream& occluded);
  /// These return the milliseconds spent inside the tracer (the rest of their time is shading).
  double continue_through_cutouts(int bounce, BounceStatistics& stats);
  void shade(int bounce, WaveFilm& film, Counters& counters);
  void gather_shadow_rays();
  double trace_shadows(int bounce, BounceStatistics& stats);
  double resolve_cutout_shadows(int bounce, BounceStatistics& stats);
  void compact_live_paths();
  PathRandom random(uint32_t path, int bounce) const {
    return PathRandom(seed_key_, wave_first_ + path, static_cast<uint32_t>(bounce));
  }
  BounceStatistics& bounce_statistics(int bounce);

  const RenderContext& c_;
  RenderStatistics& statistics_;
  ProgressTracker& progress_;
  uint64_t pixels_;
  uint64_t seed_key_;
  uint64_t wave_first_ = 0;

  // The live paths: shading overwrites each path's ray and state with its continuation in place, then the
  // survivors are compacted in place (no second full-size stream: ~56 bytes per path saved).
  RayStream rays_;
  HitStream hits_;
  std::vector<PathState, DefaultInitAllocator<PathState>> states_;
  bool implicit_states_ = false;  ///< bounce 0 without alpha: states_ holds nothing yet (see generate_camera_rays)
  std::vector<uint8_t> alive_, flags_;
  std::vector<std::vector<ShadowRecord>> block_shadows_;  ///< per ParallelRunner block, in block order
  RayStream shadow_rays_, scratch_rays_;
  HitStream scratch_hits_;
  std::vector<Vec3f> shadow_light_;
  std::vector<uint32_t> shadow_path_, list_, next_list_;
  OcclusionStream occluded_;
};

}  // namespace dacrt
