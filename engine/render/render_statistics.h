#pragma once
// The statistics of one render, written as JSON by render_statistics_json.cpp (schema in the README).

#include <cstdint>
#include <string>
#include <vector>

#include "trace/trace_stats.h"

namespace dacrt {

/// One stage of the path tracer and whether the scene analysis built it (effects.h).
struct EffectDecision {
  std::string name;    ///< e.g. "direct_lighting", "transmission", "alpha_test", "textures", "normal_mapping"
  bool enabled = false;
  std::string reason;  ///< why, in words: "2 punctual lights, 12 emissive triangles", "no material is transmissive"
};

/// Per bounce (0 = camera rays), the rays traced by kind and what tracing them cost.
struct BounceStatistics {
  int bounce = 0;
  uint64_t primary_rays = 0;    ///< camera rays (bounce 0 only)
  uint64_t secondary_rays = 0;  ///< continuation rays: reflection, refraction, diffuse and glossy bounces
  uint64_t shadow_rays = 0;     ///< any-hit rays of next-event estimation
  uint64_t refraction_rays = 0;    ///< of secondary_rays: continuations that refracted into or out of a
                                   ///< transmissive material (0 whenever the scene is opaque)
  uint64_t continuation_rays = 0;  ///< of secondary_rays: rays continued through alpha cut-outs in this bounce
  double trace_ms = 0;          ///< closest-hit plus shadow tracing
  double shade_ms = 0;          ///< everything else: ray generation, shading, sampling
  TraceStats closest;           ///< counters of the closest-hit call (ray/box, ray/triangle, nodes, skips), summed
                                ///< with the bounce's alpha-continuation calls and over waves (times too)
  TraceStats shadow;            ///< counters of the any-hit call, plus the closest-hit re-traces of shadow rays
                                ///< blocked by MASK/BLEND surfaces
};

struct RenderStatistics {
  std::vector<EffectDecision> effects;
  std::vector<BounceStatistics> bounces;
  double total_ms = 0;
  double trace_ms = 0;          ///< sum over bounces
  double shade_ms = 0;          ///< sum over bounces, plus camera-ray generation
  double build_ms = 0;          ///< the tracer's set_scene
  uint64_t rays = 0;            ///< all rays traced, every kind
  double rays_per_second = 0;   ///< rays / trace time
  uint64_t peak_rss_bytes = 0;
  uint64_t nonfinite_pixels = 0;  ///< NaN or Inf pixels in the image (must be 0)
  uint64_t nonfinite_contributions = 0;  ///< path contributions dropped by the renderer's guard for being NaN or
                                         ///< Inf before they reached a pixel (expected 0)
  int max_depth = 0;              ///< bounces the effect analysis allowed (<= settings.bounces)
  /// RenderSettings::environment_auto found nothing that emits and lit the scene with a white sky.
  bool lit_by_auto_environment = false;
  /// What the user should know about the image: that it is black because nothing emits light, or that the auto
  /// environment lit it. Callers print them (the CLI on stderr, the service in the Job).
  std::vector<std::string> warnings;
  uint64_t waves = 0;             ///< how many waves of paths the render was split into (memory bound)
};

}  // namespace dacrt
