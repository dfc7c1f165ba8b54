#pragma once
// How a node is split: the one place where `afra` and `ours` differ. Each of Nabata et al.'s three mechanisms
// is one call below, taken when its DacrtConfig switch is on and the node holds enough rays to sample;
// otherwise the node takes Áfra's step (SAH split, first-ray order, always filter), as the seed prescribes
// below 1,000 rays.

#include <cstddef>
#include <cstdint>

#include "dacrt/traversal_context.h"
#include "dacrt/triangle_binning.h"

namespace dacrt {

struct ChildNode {
  BBox3f box;               ///< exact bounds of the child's triangles
  BBox3f centroid_bounds;
  size_t triangle_count = 0;
  bool filter_rays = true;  ///< false: the child receives its parent's rays unfiltered (mechanism 3)
};

/// What Áfra's SAH would have chosen at a sampled node where the sampled split cost chose otherwise, with the
/// order and filtering ours' mechanisms would give it: kept only for TracerOptions::profile_split_choices.
struct SahAlternative {
  bool valid = false;
  Binning binning;
  int last_left_bin = 0;
  ChildNode left, right;
  bool left_first = true;
};

struct NodeSplit {
  ChildNode left, right;    ///< left holds tris[0, left.triangle_count) after the call
  bool left_first = true;
  SahAlternative sah;
};

/// Chooses the split of the node's triangles tris[0, tri_count), partitions them in place and decides the
/// order and the filtering of the two children.
NodeSplit split_node(TraversalContext& ctx, size_t ray_begin, size_t ray_count, TriangleRecord* tris,
                     size_t tri_count, const BBox3f& box, const BBox3f& centroid_bounds, uint32_t depth);

}  // namespace dacrt
