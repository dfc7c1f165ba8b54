#pragma once
// The bearer token check of every gRPC call (SERVICE.md "Auth"): the client sends the metadata
// "authorization: Bearer <token>", as gRPC's own call credentials and grpcurl -H do.

#include <string>
#include <string_view>

#include <grpcpp/server_context.h>

namespace dacrt::server {

/// Whether `a` equals `b`, in a time that depends only on the lengths, never on where the strings first differ,
/// so that a client cannot find the token byte by byte by timing its answers.
bool constant_time_equal(std::string_view a, std::string_view b);

/// Whether the value of an "authorization" header or metadata entry is "Bearer <token>" (the scheme in any case,
/// RFC 7235), compared in constant time.
bool bearer_token_matches(std::string_view authorization, std::string_view token);

/// Throws ApiError(unauthenticated) unless `token` is empty (no auth configured) or the call carries exactly one
/// "authorization" metadata entry that matches it.
void require_bearer_token(const grpc::ServerContext& context, const std::string& token);

}  // namespace dacrt::server
