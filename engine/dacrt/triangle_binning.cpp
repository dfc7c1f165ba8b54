#include "dacrt/triangle_binning.h"

#include <algorithm>

namespace dacrt {

bool bin_triangles(const TriangleRecord* tris, size_t n, const BBox3f& centroid_bounds, int bin_count,
                   Binning& binning, SplitCandidates& candidates) {
  const int axis = centroid_bounds.longest_axis();
  const float extent = centroid_bounds.hi[axis] - centroid_bounds.lo[axis];
  candidates.count = 0;
  if (!(extent > 0.f)) return false;
  binning.axis = axis;
  binning.bin_count = bin_count;
  binning.origin = centroid_bounds.lo[axis];
  // Slightly below K / extent so that the largest centroid lands in bin K-1, not K.
  binning.scale = static_cast<float>(bin_count) * (1.f - 1e-6f) / extent;

  BBox3f bin_box[kMaxBins], bin_centroids[kMaxBins];
  uint32_t bin_size[kMaxBins] = {};
  for (size_t i = 0; i < n; ++i) {
    const Vec3f centroid = tris[i].centroid();
    const int b = binning.bin_of(centroid);
    bin_box[b].extend(tris[i].bounds);
    bin_centroids[b].extend(centroid);
    ++bin_size[b];
  }
  // Sweep from the right, then from the left, accumulating the exact child bounds of every candidate.
  BBox3f right_box[kMaxBins], right_centroids[kMaxBins];
  uint32_t right_size[kMaxBins];
  BBox3f box, cbox;
  uint32_t size = 0;
  for (int b = bin_count - 1; b > 0; --b) {
    box.extend(bin_box[b]); cbox.extend(bin_centroids[b]); size += bin_size[b];
    right_box[b] = box; right_centroids[b] = cbox; right_size[b] = size;
  }
  box = cbox = BBox3f{};
  size = 0;
  for (int b = 0; b + 1 < bin_count; ++b) {
    box.extend(bin_box[b]); cbox.extend(bin_centroids[b]); size += bin_size[b];
    if (size == 0 || right_size[b + 1] == 0) continue;
    const int j = candidates.count++;
    candidates.last_left_bin[j] = b;
    candidates.left_box[j] = box; candidates.left_centroids[j] = cbox; candidates.left_count[j] = size;
    candidates.right_box[j] = right_box[b + 1]; candidates.right_centroids[j] = right_centroids[b + 1];
    candidates.right_count[j] = right_size[b + 1];
  }
  return candidates.count > 0;
}

size_t partition_triangles(const Binning& binning, int last_left_bin, TriangleRecord* tris, size_t n) {
  TriangleRecord* middle = std::partition(tris, tris + n, [&](const TriangleRecord& t) {
    return binning.bin_of(t.centroid()) <= last_left_bin;
  });
  return static_cast<size_t>(middle - tris);
}

SplitBounds median_split(int axis, TriangleRecord* tris, size_t n) {
  SplitBounds out;
  out.left_count = n / 2;
  // Ties are broken by index so that the result does not depend on the order nth_element leaves behind.
  std::nth_element(tris, tris + out.left_count, tris + n, [&](const TriangleRecord& a, const TriangleRecord& b) {
    const float ca = a.centroid()[axis], cb = b.centroid()[axis];
    return ca < cb || (ca == cb && a.id < b.id);
  });
  for (size_t i = 0; i < n; ++i) {
    BBox3f& box = i < out.left_count ? out.left_box : out.right_box;
    BBox3f& cbox = i < out.left_count ? out.left_centroids : out.right_centroids;
    box.extend(tris[i].bounds);
    cbox.extend(tris[i].centroid());
  }
  return out;
}

}  // namespace dacrt
