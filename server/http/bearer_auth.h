#pragma once
// The optional bearer token of the HTTP API: "Authorization: Bearer <token>", compared in constant time so that
// the answer's timing tells nothing about how much of a guess was right.

#include <string>

namespace dacrt::server {

/// Whether `authorization_header` (the whole header value, empty when absent) is "Bearer <token>". The scheme is
/// matched without regard to case (RFC 7235); the token exactly.
bool bearer_token_matches(const std::string& authorization_header, const std::string& token);

/// Constant-time equality for equal lengths; different lengths compare unequal (a token's length is no secret
/// worth guarding, its bytes are).
bool constant_time_equal(const std::string& a, const std::string& b);

}  // namespace dacrt::server
