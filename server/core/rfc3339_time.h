#pragma once
// Timestamps in job and scene records: RFC 3339 in UTC with microseconds ("2024-05-01T12:34:56.789012Z"), a form
// proto3 JSON uses for google.protobuf.Timestamp, so every client library parses it. Microseconds, because the
// order of jobs after a restart is the order of their created_at.

#include <chrono>
#include <string>

namespace dacrt::server {

std::string format_rfc3339(std::chrono::system_clock::time_point time);
std::string rfc3339_now();

}  // namespace dacrt::server
