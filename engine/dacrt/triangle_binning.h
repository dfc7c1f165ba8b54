#pragma once
// Binning of a node's triangles by bounds centroid along the longest axis of the centroid bounds (Wald 2007's
// binned SAH, as Áfra 2012 and Nabata et al. 2013 both use), and the K-1 candidate splits it yields.

#include <cstddef>
#include <cstdint>

#include "dacrt/triangle_record.h"

namespace dacrt {

inline constexpr int kMaxBins = 64;

/// Maps a centroid coordinate to one of `bin_count` bins along `axis`.
struct Binning {
  int axis = 0;
  int bin_count = 0;
  float origin = 0.f, scale = 0.f;
  int bin_of(const Vec3f& centroid) const {
    const int b = static_cast<int>((centroid[axis] - origin) * scale);
    return b < 0 ? 0 : (b >= bin_count ? bin_count - 1 : b);
  }
};

/// Candidate j puts bins [0, j] left and [j+1, K) right; only candidates with both sides non-empty are kept.
struct SplitCandidates {
  int count = 0;
  int last_left_bin[kMaxBins];
  BBox3f left_box[kMaxBins], right_box[kMaxBins];
  BBox3f left_centroids[kMaxBins], right_centroids[kMaxBins];
  uint32_t left_count[kMaxBins], right_count[kMaxBins];
};

/// Bins tris[0, n) and sweeps the bins into candidates. Returns false when no candidate exists (the centroids
/// do not spread over two bins: all equal, or closer than float resolution).
bool bin_triangles(const TriangleRecord* tris, size_t n, const BBox3f& centroid_bounds, int bin_count,
                   Binning& binning, SplitCandidates& candidates);

/// Moves the triangles of bins [0, last_left_bin] to the front of tris[0, n); returns their count.
size_t partition_triangles(const Binning& binning, int last_left_bin, TriangleRecord* tris, size_t n);

/// The child boxes of a split that `median_split` or a caller computed by hand.
struct SplitBounds {
  BBox3f left_box, right_box, left_centroids, right_centroids;
  size_t left_count = 0;
};

/// Object median along `axis`: the lower half of the centroids goes left. Always splits n >= 2 triangles into
/// two non-empty halves, which bounds the depth where binning cannot (DacrtConfig::median_split_depth).
SplitBounds median_split(int axis, TriangleRecord* tris, size_t n);

}  // namespace dacrt
