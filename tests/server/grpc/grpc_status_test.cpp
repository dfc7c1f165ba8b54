// ApiError -> grpc::Status: every code of the core maps as the README says, and the field reaches the message
// once.
#include "server/grpc/grpc_status.h"

#include <gtest/gtest.h>

namespace dacrt::server {
namespace {

TEST(GrpcStatus, EveryErrorCodeMapsAsTheServiceDesignSays) {
  const std::pair<ErrorCode, grpc::StatusCode> expected[] = {
      {ErrorCode::invalid_argument, grpc::StatusCode::INVALID_ARGUMENT},
      {ErrorCode::unauthenticated, grpc::StatusCode::UNAUTHENTICATED},
      {ErrorCode::not_found, grpc::StatusCode::NOT_FOUND},
      {ErrorCode::method_not_allowed, grpc::StatusCode::UNIMPLEMENTED},
      {ErrorCode::conflict, grpc::StatusCode::ALREADY_EXISTS},
      {ErrorCode::not_ready, grpc::StatusCode::FAILED_PRECONDITION},
      {ErrorCode::failed_precondition, grpc::StatusCode::FAILED_PRECONDITION},
      {ErrorCode::payload_too_large, grpc::StatusCode::RESOURCE_EXHAUSTED},
      {ErrorCode::unsupported_media, grpc::StatusCode::INVALID_ARGUMENT},
      {ErrorCode::resource_exhausted, grpc::StatusCode::RESOURCE_EXHAUSTED},
      {ErrorCode::unavailable, grpc::StatusCode::UNAVAILABLE},
      {ErrorCode::internal, grpc::StatusCode::INTERNAL},
  };
  for (const auto& [code, status] : expected)
    EXPECT_EQ(grpc_status_code(code), status) << error_code_name(code);
}

TEST(GrpcStatus, FieldPrefixesTheMessage) {
  const grpc::Status status = grpc_status(ApiError(ErrorCode::invalid_argument, "0 is outside 1..8192", "width"));
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(status.error_message(), "width: 0 is outside 1..8192");
}

TEST(GrpcStatus, FieldAlreadyInTheMessageIsNotRepeated) {
  const grpc::Status status =
      grpc_status(ApiError(ErrorCode::invalid_argument, "camera.index: 3 is outside 0..0", "camera.index"));
  EXPECT_EQ(status.error_message(), "camera.index: 3 is outside 0..0");
}

TEST(GrpcStatus, MessageWithoutFieldStaysAsItIs) {
  const grpc::Status status = grpc_status(ApiError(ErrorCode::not_found, "no job 0123"));
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(status.error_message(), "no job 0123");
}

}  // namespace
}  // namespace dacrt::server
