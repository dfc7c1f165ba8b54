#pragma once
// The default ceilings on one render job, far below the renderer's own maxima (validate_settings: 16384^2 pixels
// x 65536 spp, 64 bounces), where a job would run for days. dacrt-server starts with these as its ServiceLimits
// (its command line can change them) and dacrt-render refuses a job above them unless --allow-large or
// --max-samples says otherwise: one set of numbers, so the two programs cannot drift apart.

#include <cstdint>

namespace dacrt {

struct JobLimits {
  int max_image_side = 8192;                       ///< width and height, each
  uint64_t max_pixel_samples = uint64_t(1) << 28;  ///< width * height * spp (4096^2 x 16)
  int max_spp = 65536;
  int max_bounces = 32;
};

inline constexpr JobLimits kDefaultJobLimits{};

}  // namespace dacrt
