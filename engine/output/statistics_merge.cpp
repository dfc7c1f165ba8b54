#include "output/statistics_merge.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "output/render_merge.h"

namespace dacrt::output {
namespace {

using Json = nlohmann::ordered_json;

/// Fields whose merged value is the largest of the parts', not their sum.
bool is_maximum(const std::string& key) {
  return key == "max_depth" || key == "max_path_depth" || key == "peak_rss_bytes";
}

/// Adds the numbers of `add` into `into`, field by field and recursively; arrays other than per-bounce lists
/// and non-numbers keep the first part's value.
void add_numbers(Json& into, const Json& add) {
  for (auto it = add.begin(); it != add.end(); ++it) {
    const std::string& key = it.key();
    if (!into.contains(key)) {
      into[key] = it.value();
      continue;
    }
    Json& mine = into[key];
    const Json& theirs = it.value();
    if (mine.is_object() && theirs.is_object()) {
      add_numbers(mine, theirs);
    } else if (key == "bounce" || key == "rays_per_second") {
      continue;  // an index; a rate, recomputed from the sums
    } else if (mine.is_number_unsigned() && theirs.is_number_unsigned()) {
      const uint64_t a = mine.get<uint64_t>(), b = theirs.get<uint64_t>();
      mine = is_maximum(key) ? std::max(a, b) : a + b;
    } else if (mine.is_number() && theirs.is_number()) {
      const double a = mine.get<double>(), b = theirs.get<double>();
      mine = is_maximum(key) ? std::max(a, b) : a + b;
    }
  }
}

void recompute_rate(Json& counters) {
  if (!counters.contains("rays") || !counters.contains("trace_ms")) return;
  const double ms = counters["trace_ms"].get<double>();
  counters["rays_per_second"] = ms > 0.0 ? Json(counters["rays"].get<double>() / (ms * 1e-3)) : Json(nullptr);
}

const Json& field(const Json& report, const char* name, const std::string& file) {
  if (!report.contains(name)) throw MergeError(file + ": no '" + std::string(name) + "' field");
  return report[name];
}

/// The job without what differs between parts of one job by design.
Json job_identity(Json job) {
  for (const char* key : {"sample_begin", "sample_count", "threads", "max_paths_per_wave"}) job.erase(key);
  return job;
}

}  // namespace

std::string merge_statistics_reports(const std::vector<std::pair<std::string, std::string>>& parts) {
  if (parts.empty()) throw MergeError("no statistics to merge");
  std::vector<Json> reports;
  for (const auto& [file, text] : parts) {
    Json report = Json::parse(text, nullptr, false);
    if (report.is_discarded() || !report.is_object() || report.value("format", "") != "dacrt-render-statistics") {
      throw MergeError(file + ": not a dacrt-render statistics report (JSON with \"format\": "
                       "\"dacrt-render-statistics\")");
    }
    reports.push_back(std::move(report));
  }
  const Json first_job = job_identity(field(reports[0], "job", parts[0].first));
  std::vector<SampleRange> ranges;
  for (size_t i = 0; i < reports.size(); ++i) {
    const Json& job = field(reports[i], "job", parts[i].first);
    const Json identity = job_identity(job);
    if (identity != first_job) {
      for (auto it = first_job.begin(); it != first_job.end(); ++it) {
        const Json theirs = identity.contains(it.key()) ? identity[it.key()] : Json(nullptr);
        if (theirs != it.value()) {
          throw MergeError(parts[0].first + " and " + parts[i].first + " are parts of different jobs: job." +
                           it.key() + " is " + it.value().dump() + " in " + parts[0].first + ", " + theirs.dump() +
                           " in " + parts[i].first);
        }
      }
      throw MergeError(parts[0].first + " and " + parts[i].first + " are parts of different jobs");
    }
    if (!job.contains("sample_begin") || !job.contains("sample_count")) {
      throw MergeError(parts[i].first + ": the job has no sample_begin / sample_count (a report written before "
                       "sample ranges)");
    }
    ranges.push_back({parts[i].first, job["sample_begin"].get<int>(), job["sample_count"].get<int>()});
  }
  const int spp = first_job["spp"].get<int>();
  const std::vector<size_t> order = order_sample_ranges(ranges, spp);

  Json merged = reports[order[0]];
  merged.erase("reference");  // an error against a reference is the whole image's, not a sum of the parts'
  merged["job"]["sample_begin"] = 0;
  merged["job"]["sample_count"] = spp;
  Json bounces = Json::array();
  Json totals = Json::object();
  Json warnings = Json::array();
  Json list = Json::array();
  for (size_t i : order) {
    const Json& r = reports[i];
    for (const Json& b : r.value("bounces", Json::array())) {
      const size_t index = b.value("bounce", size_t(0));
      while (bounces.size() <= index) bounces.push_back(Json::object());
      add_numbers(bounces[index], b);
    }
    add_numbers(totals, r.value("totals", Json::object()));
    for (const Json& w : r.value("warnings", Json::array())) {
      if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
    }
    list.push_back(Json{{"file", parts[i].first},
                        {"sample_begin", ranges[i].begin},
                        {"sample_count", ranges[i].count},
                        {"total_ms", r.contains("totals") ? r["totals"].value("total_ms", 0.0) : 0.0}});
  }
  recompute_rate(totals);
  merged["bounces"] = bounces;
  merged["totals"] = totals;
  merged["warnings"] = warnings;
  merged["parts"] = list;
  return merged.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace dacrt::output
