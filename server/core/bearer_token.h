#pragma once
// The optional bearer token of the service, checked the same way by both transports: the HTTP header
// "Authorization: Bearer <token>" and the gRPC metadata "authorization: Bearer <token>" (as gRPC's call
// credentials and grpcurl -H send it).

#include <string_view>

namespace dacrt::server {

/// Whether `a` equals `b`, in a time that depends only on the lengths, never on where the strings first differ,
/// so that a client cannot find the token byte by byte by timing its answers.
bool constant_time_equal(std::string_view a, std::string_view b);

/// Whether `authorization` (a header or metadata value, empty when absent) is "Bearer <token>": the scheme in any
/// case (RFC 7235), then exactly the token, compared in constant time.
bool bearer_token_matches(std::string_view authorization, std::string_view token);

}  // namespace dacrt::server
