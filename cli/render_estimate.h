#pragma once
// How long a render will take, said before it starts when that is long (the user may prefer fewer samples):
// two probe renders of the same job at 1 spp and a fraction of its pixels are timed, and the straight line
// through them (a fixed cost: the scene build, per-wave and per-bounce overheads; plus a cost per sample) is
// extended to the job's samples. One probe scaled by samples overestimated a 19 s render as 32 s, because the
// fixed cost weighs most in a small render.

#include <cstdint>
#include <optional>
#include <string>

#include "render/render_settings.h"
#include "render/render_statistics.h"

namespace dacrt::cli {

/// Jobs up to this many samples (width x height x spp) get no probe: on any machine they take seconds.
inline constexpr uint64_t kSamplesWithoutEstimate = uint64_t(1) << 24;
/// About how many samples the smaller probe renders (256 x 256 x 1 for a square image); the larger one 4 times as
/// many.
inline constexpr uint64_t kProbeSamples = uint64_t(1) << 16;
/// An estimate above this is printed before the render.
inline constexpr double kEstimateWorthSayingSeconds = 10.0;

uint64_t job_samples(const RenderSettings& settings);

/// A probe for `job`: its scene, camera, method and bounces at 1 spp with width and height scaled down by one
/// factor (the aspect ratio and so the framing kept) to about `samples` pixels; std::nullopt for a job of at
/// most kSamplesWithoutEstimate samples.
std::optional<RenderSettings> estimate_probe_settings(const RenderSettings& job, uint64_t samples = kProbeSamples);

struct ProbeTime {
  uint64_t samples = 0;
  double seconds = 0;
};

/// The job's expected seconds: the line through the two probes (`small` has fewer samples than `large`) at
/// `job_samples`. When noise makes the line fall (the larger probe no slower), the larger probe's time per
/// sample alone.
double estimated_seconds(const ProbeTime& small, const ProbeTime& large, uint64_t job_samples);

/// "42 s", "3.5 min", "2.1 h".
std::string duration_text(double seconds);

}  // namespace dacrt::cli
