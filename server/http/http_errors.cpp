#include "server/http/http_errors.h"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace dacrt::server {

int http_status(ErrorCode code) {
  switch (code) {
    case ErrorCode::invalid_argument: return 400;
    case ErrorCode::unauthenticated: return 401;
    case ErrorCode::not_found: return 404;
    case ErrorCode::method_not_allowed: return 405;
    case ErrorCode::conflict: return 409;
    case ErrorCode::not_ready: return 409;
    case ErrorCode::failed_precondition: return 409;
    case ErrorCode::payload_too_large: return 413;
    case ErrorCode::unsupported_media: return 415;
    case ErrorCode::resource_exhausted: return 429;
    case ErrorCode::unavailable: return 503;
    case ErrorCode::internal: return 500;
  }
  return 500;
}

std::string error_body(ErrorCode code, const std::string& message, const std::string& field) {
  const nlohmann::json body = {{"error", {{"code", error_code_name(code)}, {"message", message}, {"field", field}}}};
  return body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void set_error_response(httplib::Response& response, const ApiError& error) {
  response.status = http_status(error.code());
  response.set_content(error_body(error.code(), error.what(), error.field()), "application/json");
  if (error.code() == ErrorCode::resource_exhausted) {
    response.set_header("Retry-After", std::to_string(std::max(1, error.retry_after_seconds())));
  }
  if (error.code() == ErrorCode::unauthenticated) response.set_header("WWW-Authenticate", "Bearer realm=\"dacrt\"");
}

ErrorCode error_code_for_status(int status) {
  switch (status) {
    case 401: return ErrorCode::unauthenticated;
    case 404: return ErrorCode::not_found;
    case 405: return ErrorCode::method_not_allowed;
    case 409: return ErrorCode::conflict;
    case 413: return ErrorCode::payload_too_large;
    case 415: return ErrorCode::unsupported_media;
    case 429: return ErrorCode::resource_exhausted;
    case 503: return ErrorCode::unavailable;
    default: return status >= 500 ? ErrorCode::internal : ErrorCode::invalid_argument;
  }
}

std::string message_for_status(int status) {
  switch (status) {
    case 400: return "malformed HTTP request";
    case 404: return "no such route";
    case 413: return "request body over the size limit";
    case 414: return "request target too long";
    case 416: return "requested range not satisfiable";
    case 500: return "internal error";
    default: return "HTTP status " + std::to_string(status);
  }
}

std::string quote_request_text(const std::string& text, size_t max_length) {
  std::string quoted = "'";
  for (size_t i = 0; i < text.size() && i < max_length; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    quoted += c < 0x20 || c == 0x7f ? '?' : char(c);  // control bytes would garble logs and terminals
  }
  if (text.size() > max_length) quoted += "...";
  return quoted + "'";
}

}  // namespace dacrt::server
