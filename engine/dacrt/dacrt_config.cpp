#include "dacrt/dacrt_config.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "dacrt/kernels/kernel_table.h"
#include "dacrt/triangle_binning.h"

namespace dacrt {

void validate_config(const DacrtConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("DACRT config: " + what); };
  if (c.bin_count < 2 || c.bin_count > kMaxBins) fail("bin_count must be in [2, " + std::to_string(kMaxBins) + "]");
  if (c.leaf_max_rays < 1) fail("leaf_max_rays must be at least 1");
  if (c.leaf_max_triangles < 2) fail("leaf_max_triangles must be at least 2 (a node of one triangle cannot split)");
  if (!(c.traversal_cost >= 0.f) || !std::isfinite(c.traversal_cost)) fail("traversal_cost must be finite and >= 0");
  if (!(c.intersection_cost > 0.f) || !std::isfinite(c.intersection_cost)) fail("intersection_cost must be finite and > 0");
  if (c.sample_count < 1 || c.sample_count > kMaxSamples - 16)
    fail("sample_count must be in [1, " + std::to_string(kMaxSamples - 16) + "]");
  if (c.sampling_min_rays < c.sample_count) fail("sampling_min_rays must be at least sample_count");
  if (!(c.sampling_expected_saving >= 0.f && c.sampling_expected_saving <= 1.f))
    fail("sampling_expected_saving must be in [0, 1]");
  if (!(c.sampled_split_confidence >= 0.f && c.sampled_split_confidence <= 10.f))
    fail("sampled_split_confidence must be in [0, 10]");
  if (!(c.skip_alpha_threshold >= 0.f && c.skip_alpha_threshold <= 1.f)) fail("skip_alpha_threshold must be in [0, 1]");
  if (!(c.box_test_cost > 0.f) || !(c.triangle_test_cost > 0.f)) fail("box_test_cost and triangle_test_cost must be > 0");
  if (c.median_split_depth < 0 || c.median_split_depth > 200) fail("median_split_depth must be in [0, 200]");
}

}  // namespace dacrt
