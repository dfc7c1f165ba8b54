#pragma once
// The bearer token check of every gRPC call (server/core/bearer_token.h): the client sends the metadata
// "authorization: Bearer <token>", as gRPC's own call credentials and grpcurl -H do.

#include <string>

#include <grpcpp/server_context.h>

namespace dacrt::server {

/// Throws ApiError(unauthenticated) unless `token` is empty (no auth configured) or the call carries exactly one
/// "authorization" metadata entry that matches it.
void require_bearer_token(const grpc::ServerContext& context, const std::string& token);

}  // namespace dacrt::server
