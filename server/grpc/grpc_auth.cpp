#include "server/grpc/grpc_auth.h"

#include <algorithm>
#include <cctype>

#include "server/core/api_error.h"

namespace dacrt::server {

bool constant_time_equal(std::string_view a, std::string_view b) {
  // Walk the longer length whatever the contents, folding every difference into one accumulator: no early exit.
  const size_t length = std::max(a.size(), b.size());
  unsigned difference = a.size() == b.size() ? 0u : 1u;
  for (size_t i = 0; i < length; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    difference |= static_cast<unsigned>(x ^ y);
  }
  return difference == 0;
}

bool bearer_token_matches(std::string_view authorization, std::string_view token) {
  constexpr std::string_view scheme = "bearer ";
  if (authorization.size() < scheme.size()) return false;
  for (size_t i = 0; i < scheme.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(authorization[i])) != scheme[i]) return false;
  return constant_time_equal(authorization.substr(scheme.size()), token);
}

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
