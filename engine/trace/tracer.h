#pragma once
// The one batch interface every method implements (after pbrt-v4's WavefrontAggregate): a tracer owns a copy of
// the scene's geometry in its own layout and traces whole ray streams, closest hit or any hit.

#include <atomic>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dacrt/dacrt_config.h"
#include "rays/ray_stream.h"
#include "scene/triangle_mesh.h"
#include "trace/trace_stats.h"

namespace dacrt {

/// Which SIMD kernels the DACRT methods use; `automatic` picks the widest the CPU supports.
enum class KernelIsa { automatic, scalar, avx2, avx512 };

struct TracerOptions {
  DacrtConfig dacrt;            ///< ignored by `embree`; `afra`/`ours` take their mechanism switches from it
  int threads = 1;              ///< 1 gives the seed paper's setting: one recursion over the whole stream
  int chunks_per_thread = 4;    ///< with threads > 1, the stream is cut into threads*chunks_per_thread pieces [D]
  KernelIsa isa = KernelIsa::automatic;
  /// DACRT only: time each phase of the recursion into TraceStats::profile (trace_profile.h).
  bool profile = false;
  /// DACRT only, with profile: at the top-most nodes where the sampled split cost chose another split than the
  /// SAH, also trace the SAH's split on a copy and record both costs (TraceProfile::split_choices). The copies
  /// add to the call's time; never set it for timings.
  bool profile_split_choices = false;
};

class Tracer {
 public:
  virtual ~Tracer() = default;
  virtual std::string_view name() const = 0;
  /// Takes the geometry (validated first: throws SceneError). Its cost is build_ms().
  virtual void set_scene(const TriangleMesh& mesh) = 0;
  /// Milliseconds the last set_scene took: Embree's BVH build; for DACRT the per-triangle bounds and vertex copy.
  virtual double build_ms() const = 0;
  /// Closest hit of every ray; ties at equal t go to the lower triangle index. Throws RayError on bad rays.
  virtual TraceStats trace_closest(const RayStream& rays, HitStream& hits) = 0;
  /// Whether anything blocks each ray's [tmin, tmax] (shadow rays).
  virtual TraceStats trace_any(const RayStream& rays, OcclusionStream& occluded) = 0;

  /// A flag the caller owns and may raise from any thread to stop this tracer's calls early (nullptr, the
  /// default: never). The calls poll it with relaxed loads between small pieces of work (DACRT: every node and
  /// every 65,536 rays of the per-call ray copy; Embree: every chunk of rays, and its BVH build through Embree's
  /// progress monitor; naive: every block of rays; set_scene's copy: every 65,536 triangles) and return within
  /// milliseconds once it reads true. A trace that returns while the flag is raised has unspecified results
  /// (hits or occlusion of the right size, but garbage); a set_scene that returns while it is raised keeps the
  /// previous scene. Nothing else is left behind: with the flag lowered again the next calls work as on a fresh
  /// tracer. The flag must outlive every call made while it is set.
  void set_cancel_flag(const std::atomic<bool>* flag) { cancel_flag_ = flag; }
  const std::atomic<bool>* cancel_flag() const { return cancel_flag_; }
  bool cancel_requested() const { return cancel_flag_ != nullptr && cancel_flag_->load(std::memory_order_relaxed); }

 private:
  const std::atomic<bool>* cancel_flag_ = nullptr;
};

/// Method names: "naive" (brute force, tests only), "afra", "ours", "embree". Throws std::invalid_argument on an
/// unknown name. For "afra" and "ours" the mechanism switches of options.dacrt are set from the name unless
/// `keep_mechanisms` is true (ablation runs set them by hand).
std::unique_ptr<Tracer> make_tracer(std::string_view method, const TracerOptions& options = {},
                                    bool keep_mechanisms = false);
std::vector<std::string> tracer_names();

}  // namespace dacrt
