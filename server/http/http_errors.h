#pragma once
// ApiError -> HTTP: the status of each ErrorCode (the README's table) and the one error body every 4xx and 5xx
// carries: {"error":{"code":"invalid_argument","message":"width: 0 is outside 1..8192","field":"width"}}.

#include <string>

#include <httplib.h>

#include "server/core/api_error.h"

namespace dacrt::server {

int http_status(ErrorCode code);

/// The error body's JSON text. Text from the request (ids, field names) may be anything, so invalid UTF-8 is
/// replaced rather than refused.
std::string error_body(ErrorCode code, const std::string& message, const std::string& field = {});

/// Sets status, body and the headers that go with some codes: Retry-After (429), WWW-Authenticate (401).
void set_error_response(httplib::Response& response, const ApiError& error);

/// For the answers httplib makes itself (a malformed request line, a body over the payload limit, an exception
/// that escaped): the ErrorCode and words for a bare status.
ErrorCode error_code_for_status(int status);
std::string message_for_status(int status);

/// At most `max_length` bytes of `text` from the request, for quoting it in an error message.
std::string quote_request_text(const std::string& text, size_t max_length = 80);

}  // namespace dacrt::server
