#pragma once
// ListJobs' filters and cursor paging (Google AIP-158). Jobs are listed newest first, ordered by the key
// (created_at, id), which never changes and is unique; a page token holds the key of the page's last job, so the
// next page starts just after it. Jobs submitted between two page calls are newer than every key already handed
// out, so they never push an old job onto a second page or make one be skipped: each job that exists
// throughout is listed exactly once. The token is opaque to clients (hex of a versioned text) and survives a
// restart.

#include <compare>
#include <map>
#include <optional>
#include <string>

#include "dacrt/v1/render.pb.h"

namespace dacrt::server {

/// A page of a ListJobs call that names no size, and the largest a call may ask for.
inline constexpr int kDefaultJobPageSize = 50;
inline constexpr int kMaxJobPageSize = 1000;

/// Where a job is in the list: larger keys come first (newest first).
struct JobListKey {
  std::string created_at;  ///< RFC 3339 with microseconds, which sorts as text
  std::string id;
  auto operator<=>(const JobListKey&) const = default;
};
JobListKey list_key(const v1::Job& job);

/// A checked ListJobs request.
struct JobListing {
  v1::JobState state = v1::JOB_STATE_UNSPECIFIED;  ///< UNSPECIFIED: every state
  std::string name;                                ///< empty: any name
  std::map<std::string, std::string> labels;       ///< each must be on the job with this value
  size_t page_size = kDefaultJobPageSize;
  std::optional<JobListKey> after;                 ///< from the page token: list only jobs after (older than) it
};

/// Checks every field of `request` (ApiError(invalid_argument) naming it: state, pageSize, limit, pageToken, name,
/// labels) and returns it as a JobListing. `limit`, page_size's former name, is taken when page_size is 0.
JobListing checked_listing(const v1::ListJobsRequest& request);

/// Whether `job` passes the listing's filters (state, name, labels); the page position is the caller's.
bool matches(const JobListing& listing, const v1::Job& job);

/// The next_page_token of a page that ends with `last`.
std::string page_token_after(const v1::Job& last);

}  // namespace dacrt::server
