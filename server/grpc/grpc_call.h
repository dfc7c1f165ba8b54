#pragma once
// The one boundary of every gRPC call (Embree's RTC_CATCH_* idea): check the token, run the translation, catch
// what the core throws and map it once, and count the answer in the service metrics.

#include <exception>
#include <new>
#include <string>

#include <grpcpp/server_context.h>
#include <grpcpp/support/status.h>

#include "server/core/api_error.h"
#include "server/core/backend.h"
#include "server/grpc/grpc_auth.h"
#include "server/grpc/grpc_status.h"

namespace dacrt::server {

/// Runs `body` (a callable returning grpc::Status) after the token check and returns its status, or the mapped
/// status of the ApiError it throws (INTERNAL with the message for any other exception). Every answer is
/// counted with Backend::count_request("grpc", code).
template <class Body>
grpc::Status answer_call(Backend& backend, const std::string& token, grpc::ServerContext& context, Body&& body) {
  grpc::Status status;
  try {
    require_bearer_token(context, token);
    status = body();
  } catch (const ApiError& error) {
    add_error_metadata(context, error);
    status = grpc_status(error);
  } catch (const std::bad_alloc&) {
    status = grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED, "the server ran out of memory for this request");
  } catch (const std::exception& error) {
    status = grpc::Status(grpc::StatusCode::INTERNAL, error.what());
  }
  backend.count_request("grpc", static_cast<int>(status.error_code()));
  return status;
}

}  // namespace dacrt::server
