#pragma once
// Merging the statistics reports (render_statistics_json.h) of a job's partial renders into the report of the
// whole job: counters and times add up, per bounce and in the totals; maxima (depths, peak memory) take the
// largest; rays_per_second is recomputed from the sums. The job must be the same in every part and the sample
// ranges must tile [0, spp), as for the images (render_merge.h).

#include <string>
#include <utility>
#include <vector>

namespace dacrt::output {

/// `parts`: (file name for messages, JSON text). Returns the merged report as pretty-printed JSON, with the
/// job's sample range [0, spp) and a "parts" list of each part's range and total_ms. Throws MergeError
/// (render_merge.h) naming the file and the field for reports of different jobs, overlapping or missing
/// ranges, or text that is not a dacrt-render statistics report.
std::string merge_statistics_reports(const std::vector<std::pair<std::string, std::string>>& parts);

}  // namespace dacrt::output
