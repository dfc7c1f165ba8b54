#include "cli/render_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dacrt::cli {

uint64_t job_samples(const RenderSettings& s) {
  return uint64_t(s.width) * uint64_t(s.height) * uint64_t(s.samples_taken());
}

std::optional<RenderSettings> estimate_probe_settings(const RenderSettings& job, uint64_t samples) {
  if (job_samples(job) <= kSamplesWithoutEstimate) return std::nullopt;
  const double pixels = double(job.width) * double(job.height);
  const double scale = std::min(1.0, std::sqrt(double(samples) / pixels));
  RenderSettings probe = job;
  probe.width = std::max(1, int(std::lround(job.width * scale)));
  probe.height = std::max(1, int(std::lround(job.height * scale)));
  probe.spp = 1;
  probe.sample_begin = probe.sample_count = 0;
  probe.aovs = false;
  return probe;
}

double estimated_seconds(const ProbeTime& small, const ProbeTime& large, uint64_t job_samples) {
  const double job = double(job_samples);
  if (large.samples > small.samples && large.seconds > small.seconds) {
    const double per_sample = (large.seconds - small.seconds) / double(large.samples - small.samples);
    return small.seconds + per_sample * (job - double(small.samples));
  }
  return large.seconds * job / double(std::max<uint64_t>(1, large.samples));
}

std::string duration_text(double seconds) {
  char text[32];
  if (seconds < 90) {
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  } else if (seconds < 90 * 60) {
    std::snprintf(text, sizeof text, "%.1f min", seconds / 60);
  } else if (seconds < 48 * 3600) {
    std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
  } else {
    std::snprintf(text, sizeof text, "%.1f days", seconds / 86400);
  }
  return text;
}

}  // namespace dacrt::cli
