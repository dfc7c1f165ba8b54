#include "server/core/job_listing.h"

#include "server/core/api_error.h"
#include "server/core/ids.h"
#include "server/core/job_validation.h"

namespace dacrt::server {
namespace {

/// The token's text before it is hex-encoded: a version, then the key. A later format gets another version.
constexpr const char* kTokenVersion = "jobs1";

[[noreturn]] void refuse(const std::string& field, const std::string& message) {
  throw ApiError(ErrorCode::invalid_argument, field + ": " + message, field);
}

std::string to_hex(const std::string& bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(bytes.size() * 2);
  for (const char c : bytes) {
    hex += kDigits[static_cast<unsigned char>(c) >> 4];
    hex += kDigits[static_cast<unsigned char>(c) & 15];
  }
  return hex;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

/// "2024-05-01T12:34:56.789012Z": the form format_rfc3339 writes (digits where digits go).
bool is_record_time(const std::string& text) {
  static constexpr char kForm[] = "dddd-dd-ddTdd:dd:dd.ddddddZ";
  if (text.size() != sizeof kForm - 1) return false;
  for (size_t i = 0; i < text.size(); ++i) {
    const bool ok = kForm[i] == 'd' ? (text[i] >= '0' && text[i] <= '9') : text[i] == kForm[i];
    if (!ok) return false;
  }
  return true;
}

JobListKey parse_page_token(const std::string& token) {
  const auto bad = [] {
    refuse("pageToken", "is not a page token of this server (pass the nextPageToken of the previous page as it is)");
  };
  if (token.size() % 2 != 0 || token.size() > 256) bad();
  std::string text;
  for (size_t i = 0; i < token.size(); i += 2) {
    const int high = hex_digit(token[i]);
    const int low = hex_digit(token[i + 1]);
    if (high < 0 || low < 0) bad();
    text += char(high * 16 + low);
  }
  const size_t first = text.find(' ');
  const size_t second = first == std::string::npos ? first : text.find(' ', first + 1);
  if (second == std::string::npos || text.substr(0, first) != kTokenVersion) bad();
  JobListKey key{text.substr(first + 1, second - first - 1), text.substr(second + 1)};
  if (!is_record_time(key.created_at) || !is_job_id(key.id)) bad();
  return key;
}

}  // namespace

JobListKey list_key(const v1::Job& job) { return {job.created_at(), job.id()}; }

JobListing checked_listing(const v1::ListJobsRequest& request) {
  JobListing listing;
  if (!v1::JobState_IsValid(request.state())) {
    refuse("state", std::to_string(int(request.state())) + " is not a job state");
  }
  listing.state = request.state();
  // limit, page_size's former name, counts only without page_size (an old client's limit beside a new
  // client's page_size: the new name wins).
  const bool by_limit = request.page_size() == 0 && request.limit() != 0;
  const int size = by_limit ? request.limit() : request.page_size();
  const char* size_field = by_limit ? "limit" : "pageSize";
  if (size < 0 || size > kMaxJobPageSize) {
    refuse(size_field, std::to_string(size) + " is outside 0.." + std::to_string(kMaxJobPageSize) +
                           " (0: " + std::to_string(kDefaultJobPageSize) + ")");
  }
  listing.page_size = size == 0 ? kDefaultJobPageSize : size_t(size);
  check_job_name(request.name(), "name");
  listing.name = request.name();
  check_labels(request.labels(), "labels");
  for (const auto& [key, value] : request.labels()) listing.labels.emplace(key, value);
  if (!request.page_token().empty()) listing.after = parse_page_token(request.page_token());
  return listing;
}

bool matches(const JobListing& listing, const v1::Job& job) {
  if (listing.state != v1::JOB_STATE_UNSPECIFIED && job.state() != listing.state) return false;
  if (!listing.name.empty() && job.spec().name() != listing.name) return false;
  for (const auto& [key, value] : listing.labels) {
    const auto found = job.spec().labels().find(key);
    if (found == job.spec().labels().end() || found->second != value) return false;
  }
  return true;
}

std::string page_token_after(const v1::Job& last) {
  return to_hex(std::string(kTokenVersion) + " " + last.created_at() + " " + last.id());
}

}  // namespace dacrt::server
