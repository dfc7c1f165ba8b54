#pragma once
// ApiError -> grpc::Status, the gRPC half of the service's one error translation (the README's error table): the
// code mapped once here, the field in the message ("<field>: <message>") and in the trailing metadata
// "dacrt-error-field", so clients can tell which request field was wrong without parsing text.

#include <string>

#include <grpcpp/server_context.h>
#include <grpcpp/support/status.h>

#include "server/core/api_error.h"

namespace dacrt::server {

/// Trailing metadata keys of a failed call.
inline constexpr const char* kErrorFieldMetadata = "dacrt-error-field";              ///< the JSON field path
inline constexpr const char* kErrorCodeMetadata = "dacrt-error-code";                ///< error_code_name()
inline constexpr const char* kRetryAfterMetadata = "dacrt-retry-after-seconds";      ///< queue full: when to retry

/// invalid_argument and unsupported_media: INVALID_ARGUMENT; unauthenticated: UNAUTHENTICATED; not_found:
/// NOT_FOUND; method_not_allowed: UNIMPLEMENTED; conflict: ALREADY_EXISTS; not_ready: FAILED_PRECONDITION;
/// payload_too_large and resource_exhausted: RESOURCE_EXHAUSTED; unavailable: UNAVAILABLE; internal: INTERNAL.
grpc::StatusCode grpc_status_code(ErrorCode code);

/// The status of a call that failed with `error`: its mapped code and the message, prefixed with "<field>: "
/// when the error names a field (unless the message already starts so).
grpc::Status grpc_status(const ApiError& error);

/// Adds the trailing metadata of `error` to the call: the error code's name always, the field when there is one,
/// the retry delay when there is one.
void add_error_metadata(grpc::ServerContext& context, const ApiError& error);

}  // namespace dacrt::server
