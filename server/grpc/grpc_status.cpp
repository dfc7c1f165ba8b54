#include "server/grpc/grpc_status.h"

namespace dacrt::server {

grpc::StatusCode grpc_status_code(ErrorCode code) {
  switch (code) {
    case ErrorCode::invalid_argument: return grpc::StatusCode::INVALID_ARGUMENT;
    case ErrorCode::unauthenticated: return grpc::StatusCode::UNAUTHENTICATED;
    case ErrorCode::not_found: return grpc::StatusCode::NOT_FOUND;
    case ErrorCode::method_not_allowed: return grpc::StatusCode::UNIMPLEMENTED;
    case ErrorCode::conflict: return grpc::StatusCode::ALREADY_EXISTS;
    case ErrorCode::not_ready: return grpc::StatusCode::FAILED_PRECONDITION;
    case ErrorCode::failed_precondition: return grpc::StatusCode::FAILED_PRECONDITION;
    case ErrorCode::payload_too_large: return grpc::StatusCode::RESOURCE_EXHAUSTED;
    // gRPC has no code for a wrong content type; the request is malformed as far as a client can tell.
    case ErrorCode::unsupported_media: return grpc::StatusCode::INVALID_ARGUMENT;
    case ErrorCode::resource_exhausted: return grpc::StatusCode::RESOURCE_EXHAUSTED;
    case ErrorCode::unavailable: return grpc::StatusCode::UNAVAILABLE;
    case ErrorCode::internal: return grpc::StatusCode::INTERNAL;
  }
  return grpc::StatusCode::INTERNAL;
}

grpc::Status grpc_status(const ApiError& error) {
  std::string message = error.what();
  const std::string& field = error.field();
  // The core may already have written the field into its message (as the HTTP body shows it); don't repeat it.
  if (!field.empty() && message.rfind(field + ": ", 0) != 0) message = field + ": " + message;
  return grpc::Status(grpc_status_code(error.code()), message);
}

void add_error_metadata(grpc::ServerContext& context, const ApiError& error) {
  context.AddTrailingMetadata(kErrorCodeMetadata, error_code_name(error.code()));
  if (!error.field().empty()) context.AddTrailingMetadata(kErrorFieldMetadata, error.field());
  if (error.retry_after_seconds() > 0)
    context.AddTrailingMetadata(kRetryAfterMetadata, std::to_string(error.retry_after_seconds()));
}

}  // namespace dacrt::server
