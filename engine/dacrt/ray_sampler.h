#pragma once
// Drawing the N_s sampled rays of a node (Nabata et al. §4.1) into contiguous arrays. Sampling is deterministic
// (seeded by the node's position in the recursion), so a trace's statistics repeat exactly.

#include <cstddef>
#include <cstdint>

#include "dacrt/dacrt_config.h"
#include "dacrt/kernels/kernel_table.h"

namespace dacrt {

/// Copies min(sample_count, ray_count) of records [begin, begin + ray_count) into `out` by `method`;
/// `node_key` seeds the choice.
void sample_rays(const RayArrays& rays, size_t begin, size_t ray_count, int sample_count, RaySampling method,
                 uint64_t node_key, SampleRays& out);

}  // namespace dacrt
