#include "server/grpc/grpc_auth.h"

#include "server/core/api_error.h"
#include "server/core/bearer_token.h"

namespace dacrt::server {

void require_bearer_token(const grpc::ServerContext& context, const std::string& token) {
  if (token.empty()) return;
  const auto& metadata = context.client_metadata();
  const auto [first, last] = metadata.equal_range("authorization");
  if (first == last)
    throw ApiError(ErrorCode::unauthenticated, "missing \"authorization: Bearer <token>\" metadata");
  if (std::next(first) != last)
    throw ApiError(ErrorCode::unauthenticated, "more than one \"authorization\" metadata entry");
  const std::string_view value(first->second.data(), first->second.size());
  if (!bearer_token_matches(value, token)) throw ApiError(ErrorCode::unauthenticated, "wrong bearer token");
}

}  // namespace dacrt::server
