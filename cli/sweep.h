#pragma once
// --sweep: what accuracy costs in time. Every method renders spp 1, 2, 4 ... N at bounces 0 ... B, and each
// image is compared with one reference rendered at many more samples (or read from a file).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cli/render_options.h"
#include "image/image_io.h"
#include "render/renderer.h"

namespace dacrt::cli {

struct SweepRow {
  std::string method;
  int spp = 0, bounces = 0;
  double total_ms = 0, trace_ms = 0, shade_ms = 0, build_ms = 0;
  uint64_t rays = 0;
  double rays_per_second = 0;
  ImageDifference error;  ///< against the reference
  uint64_t nonfinite_pixels = 0;
  bool matches_first_method = true;  ///< bit-identical to the first method's image at the same spp and bounces
};

/// Where the reference came from.
struct SweepReference {
  std::string file;      ///< --reference FILE, or empty when rendered
  std::string method;    ///< rendered: the first method
  int spp = 0, bounces = 0;
  double total_ms = 0;
};

struct SweepResult {
  std::string scene_name, scene_source;
  uint64_t triangles = 0;
  RenderSettings job;  ///< the settings every render shares (size, seed, threads, camera, environment)
  int repeat = 1;      ///< renders per row (the fastest is reported)
  SweepReference reference;
  std::vector<SweepRow> rows;  ///< bounces outermost, then spp, then the methods in the order given
};

/// The settings of the reference render: the job's, with the first method, reference_spp and bounces_max.
RenderSettings sweep_reference_settings(const RenderSettings& job, const SweepOptions& sweep);

/// Renders the series. `log` gets one line per render; `keep_going` is polled between and inside renders
/// (false cancels: RenderCancelled propagates). Throws ImageError when the reference's size differs.
SweepResult run_sweep(const RenderScene& scene, const RenderSettings& job, const SweepOptions& sweep,
                      const ImageRGBA& reference, const SweepReference& reference_info,
                      const std::function<void(const std::string&)>& log, const std::function<bool()>& keep_going);

}  // namespace dacrt::cli
