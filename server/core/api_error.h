#pragma once
// The one error type of the service core: what went wrong, in words, which request field it concerns, and a code
// that each transport maps once (HTTP status in server/http, grpc::StatusCode in server/grpc). Thrown by the core,
// caught at the transport boundary (after Embree's RTC_CATCH_* idea: one translation point, no exit()).

#include <stdexcept>
#include <string>

namespace dacrt::server {

enum class ErrorCode {
  invalid_argument,    ///< 400: a malformed body, a field out of range, a scene that does not load
  unauthenticated,     ///< 401: missing or wrong bearer token
  not_found,           ///< 404: unknown scene or job id, unknown route
  method_not_allowed,  ///< 405
  conflict,            ///< 409: an idempotency key reused for a different job, deleting a scene in use, ...
  not_ready,           ///< 409: an output of a job that has not succeeded (yet)
  failed_precondition, ///< 409: the job is not in a state the action needs (deleting a running job, ...)
  payload_too_large,   ///< 413: upload or body over the limit
  unsupported_media,   ///< 415: a body of a content type the route does not take
  resource_exhausted,  ///< 429: the queue is full (retry_after_seconds says when to try again)
  unavailable,         ///< 503: shutting down
  internal,            ///< 500: a bug or an I/O failure on the server's side
};

/// The snake_case name used in error bodies: "invalid_argument", "not_found", ...
const char* error_code_name(ErrorCode code);

class ApiError : public std::runtime_error {
 public:
  ApiError(ErrorCode code, const std::string& message, std::string field = {}, int retry_after_seconds = 0)
      : std::runtime_error(message), code_(code), field_(std::move(field)), retry_after_seconds_(retry_after_seconds) {}

  ErrorCode code() const { return code_; }
  /// The request field in its JSON name and path ("width", "camera.pose.eye.x", "sceneId"); empty when the error
  /// is not about one field.
  const std::string& field() const { return field_; }
  /// For resource_exhausted: seconds after which a retry is likely to be accepted (HTTP Retry-After).
  int retry_after_seconds() const { return retry_after_seconds_; }

 private:
  ErrorCode code_;
  std::string field_;
  int retry_after_seconds_;
};

}  // namespace dacrt::server
