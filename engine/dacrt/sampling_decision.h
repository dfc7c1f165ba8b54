#pragma once
// Which nodes decide by ray sampling (Nabata et al. §4.1): those with at least sampling_min_rays rays (the seed's
// 1,000), and, as our addition [D, issue 9], only where sampling can pay for itself. Sampling tests N_s rays
// against the K-1 candidate pairs: 2 N_s (K-1) ray/box tests, 3,000 with the defaults, as many as filtering
// 1,500 rays into both children. What it can save is a fraction of the work below the node, about 2 n box tests
// per level over log2(T / leaf_max_triangles) levels; a node samples when sampling_expected_saving of that is at
// least the sampling's cost. At the top of a large scene this admits every node the seed's rule does; near the
// leaves it needs several thousand rays (a node of 64 triangles, three levels above its leaves: 3,300).

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "dacrt/dacrt_config.h"

namespace dacrt {

inline bool sampling_pays(size_t ray_count, size_t tri_count, int candidate_count, const DacrtConfig& c) {
  if (!c.any_sampling_mechanism() || ray_count < size_t(c.sampling_min_rays)) return false;
  if (c.sampling_expected_saving <= 0.f) return true;  // the seed's rule alone
  const double levels = std::max(1.0, std::log2(double(tri_count) / double(c.leaf_max_triangles)));
  const double work_below = 2.0 * double(ray_count) * levels;
  const double sampling_tests = 2.0 * double(c.sample_count) * double(candidate_count);
  return double(c.sampling_expected_saving) * work_below >= sampling_tests;
}

}  // namespace dacrt
