#pragma once
// What a render job asks for. The CLI (dacrt-render) and the service both fill this and call render().

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "dacrt/dacrt_config.h"
#include "math/vec3.h"
#include "scene/camera_pose.h"

namespace dacrt {

struct RenderSettings {
  /// The number of samples per pixel this render takes (sample_count, or spp - sample_begin when it is 0).
  int samples_taken() const { return sample_count > 0 ? sample_count : spp - sample_begin; }

  int width = 512;
  int height = 512;
  int spp = 16;
  /// The samples this render takes of the job's spp: [sample_begin, sample_begin + sample_count), sample_count 0
  /// meaning "to spp". Random numbers are keyed by (seed, path id, bounce, dimension) with path id = sample x
  /// pixels + pixel, so renders of disjoint ranges trace disjoint sets of the one job's paths, and their images
  /// (means over their own samples) merge by sample-count-weighted averaging into the image of all spp
  /// (output/render_merge.h).
  int sample_begin = 0;
  int sample_count = 0;
  int bounces = 4;              ///< maximum path depth: 0 = direct view of emitters and the environment only
  std::string method = "ours";  ///< afra | ours | embree (naive for tiny test scenes)
  uint64_t seed = 1;
  int threads = 1;
  int camera = -1;              ///< index into RenderScene::cameras; -1: the first, or a default framing camera
  std::optional<CameraPose> camera_pose;  ///< a pose of the job's own; when set, `camera` must be -1
  Vec3f environment{0.f, 0.f, 0.f};  ///< constant environment radiance (linear RGB)
  std::string environment_map;  ///< optional equirectangular image (EXR/HDR/PNG), multiplied by `environment`
                                ///< when that is non-zero, else used as is
  /// "environment: auto": where nothing in the scene emits (no punctual light, no emissive surface) and the
  /// environment above is black, light the scene with a constant white sky (radiance 1) instead of rendering
  /// black, and say so (RenderStatistics::lit_by_auto_environment and a warning). Elsewhere it changes nothing.
  bool environment_auto = false;
  bool aovs = false;            ///< also produce albedo, normal and depth
  bool force_all_effects = false;  ///< build every stage even where the scene analysis says it is not needed
  DacrtConfig dacrt;            ///< parameters of afra / ours
  /// Paths traced together in one wave, a memory bound: about 140 bytes each while in flight, the tracer's working
  /// records included (2.3 GiB for the default 2^24). The image does not depend on it: random numbers are keyed
  /// per path and hits per ray.
  uint64_t max_paths_per_wave = uint64_t(1) << 24;
  /// The caller's cancel flag (nullptr: none), which it may raise from any thread: render() then throws
  /// RenderCancelled wherever it is, within a fraction of a second (cancellation.h). The flag must outlive the
  /// call.
  const std::atomic<bool>* cancel = nullptr;
};

/// Where a render is: the phase names "build" (the tracer's set_scene, fraction 0), then "trace" and "shade" per
/// bounce of each wave, and "done" (fraction 1), with bounce and an overall fraction in [0, 1] that increases
/// strictly from call to call and follows the time the work takes (time done over time done plus time left).
struct RenderProgress {
  double fraction = 0.0;
  int bounce = 0;
  std::string phase;
  /// Seconds left by the work still to do at the time per ray measured so far (progress_tracker.h); -1 until
  /// a first phase has been timed, 0 at "done".
  double eta_seconds = -1.0;
};

/// Called from the rendering thread at every phase change; return false to cancel (render() then throws
/// RenderCancelled at once). To cancel from another thread in the middle of a phase, raise
/// RenderSettings::cancel instead.
using ProgressCallback = std::function<bool(const RenderProgress&)>;

}  // namespace dacrt
