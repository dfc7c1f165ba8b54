#pragma once
// Merging the partial renders of one job (RenderSettings::sample_begin/sample_count, written by dacrt-render
// --sample-begin/--sample-count) into the image of all its samples: what a render spread over many machines
// (the Python client's Ray tasks) does at the end. Each part holds the mean over its own samples; the merge is
// the sample-count-weighted mean, in double, in sample order.
//
// Exactness: alpha (the share of samples whose camera ray hit) is exact: each part's hit count is recovered
// from its alpha and sample count, so the merged alpha is the single render's bit for bit. Colour and the AOVs
// agree with a single render of all samples to within 2^-23 relative per channel (each part's mean is rounded
// to float once, the merge and the single render both sum in double): bit-identical in most pixels, not in all.

#include <stdexcept>
#include <string>
#include <vector>

#include "image/image_io.h"
#include "render/renderer.h"

namespace dacrt::output {

/// Parts that cannot be merged: different jobs, overlapping or missing sample ranges, a file that is not a
/// dacrt-render image. The message names the files and the field or the ranges.
class MergeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Which samples of a job a part holds: [begin, begin + count) of spp.
struct SampleRange {
  std::string name;  ///< the part's file, for messages
  int begin = 0, count = 0;
};

/// Checks that the ranges tile [0, spp) exactly; returns their indices sorted by begin. Throws MergeError
/// naming two overlapping parts, or the first missing range.
std::vector<size_t> order_sample_ranges(const std::vector<SampleRange>& ranges, int spp);

struct MergedRender {
  RenderResult images;     ///< colour and, when the parts have them, the AOVs; statistics left empty
  ImageMetadata metadata;  ///< the first part's dacrt/* attributes, with sampleBegin 0, sampleCount spp and
                           ///< renderTimeSeconds the parts' sum
};

/// Reads the part EXRs and merges them. Throws MergeError (and ImageError for unreadable files).
MergedRender merge_render_parts(const std::vector<std::string>& paths);

}  // namespace dacrt::output
