#pragma once
// How long a render will take, said before it starts when that is long (the user may prefer fewer samples):
// a probe render of the same job at 1 spp and a fraction of its pixels is timed, and its tracing and shading
// time scaled by samples; the tracer's build (done once per render) is counted once.

#include <cstdint>
#include <optional>
#include <string>

#include "render/render_settings.h"
#include "render/render_statistics.h"

namespace dacrt::cli {

/// Jobs up to this many samples (width x height x spp) get no probe: on any machine they take seconds.
inline constexpr uint64_t kSamplesWithoutEstimate = uint64_t(1) << 24;
/// About how many samples the probe renders (256 x 256 x 1 for a square image).
inline constexpr uint64_t kProbeSamples = uint64_t(1) << 16;
/// An estimate above this is printed before the render.
inline constexpr double kEstimateWorthSayingSeconds = 10.0;

uint64_t job_samples(const RenderSettings& settings);

/// The probe for `job`: its scene, camera, method and bounces at 1 spp with width and height scaled down by one
/// factor (the aspect ratio and so the framing kept) to about kProbeSamples pixels; std::nullopt for a job of at
/// most kSamplesWithoutEstimate samples.
std::optional<RenderSettings> estimate_probe_settings(const RenderSettings& job);

/// The job's expected seconds from the probe's statistics: the build once, the rest scaled by job / probe samples.
double estimated_seconds(const RenderStatistics& probe, uint64_t probe_samples, uint64_t job_samples);

/// "42 s", "3.5 min", "2.1 h".
std::string duration_text(double seconds);

}  // namespace dacrt::cli
