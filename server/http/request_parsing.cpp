#include "server/http/request_parsing.h"

#include <cctype>
#include <charconv>

#include "server/core/api_error.h"
#include "server/core/ids.h"
#include "server/http/http_errors.h"

namespace dacrt::server {

void check_query_parameters(const httplib::Request& request, const std::set<std::string>& known,
                            const std::set<std::string>& repeatable) {
  for (const auto& [name, value] : request.params) {
    if (!known.contains(name)) {
      std::string expected;
      for (const std::string& k : known) expected += (expected.empty() ? "" : ", ") + k;
      throw ApiError(ErrorCode::invalid_argument,
                     "unknown query parameter " + quote_request_text(name) +
                         (known.empty() ? " (this route takes none)" : " (this route takes " + expected + ")"),
                     name);
    }
    if (!repeatable.contains(name) && request.get_param_value_count(name) > 1) {
      throw ApiError(ErrorCode::invalid_argument, "query parameter '" + name + "' given more than once", name);
    }
  }
}

std::string media_type(const httplib::Request& request) {
  std::string type = request.get_header_value("Content-Type");
  type = type.substr(0, type.find(';'));
  while (!type.empty() && std::isspace(static_cast<unsigned char>(type.back()))) type.pop_back();
  while (!type.empty() && std::isspace(static_cast<unsigned char>(type.front()))) type.erase(type.begin());
  for (char& c : type) c = char(std::tolower(static_cast<unsigned char>(c)));
  return type;
}

void require_json_content(const httplib::Request& request) {
  const std::string type = media_type(request);
  if (type != "application/json") {
    throw ApiError(ErrorCode::unsupported_media,
                   "the body must be application/json, not " +
                       (type.empty() ? std::string("a body without Content-Type") : quote_request_text(type)));
  }
}

std::string read_body(const httplib::ContentReader& reader, uint64_t limit) {
  std::string body;
  bool over_limit = false;
  const bool complete = reader([&](const char* data, size_t length) {
    if (body.size() + length > limit) {
      over_limit = true;
      return false;
    }
    body.append(data, length);
    return true;
  });
  if (over_limit) {
    throw ApiError(ErrorCode::payload_too_large, "the body is over the limit of " + std::to_string(limit) + " bytes");
  }
  if (!complete) throw ApiError(ErrorCode::invalid_argument, "the request body could not be read to its end");
  return body;
}

std::string checked_job_id(const httplib::Request& request) {
  const std::string id = request.matches[1];
  if (!is_job_id(id)) {
    throw ApiError(ErrorCode::not_found,
                   "no job " + quote_request_text(id) + ": job ids are 32 lowercase hexadecimal digits");
  }
  return id;
}

int checked_frame_number(const httplib::Request& request) {
  const std::string text = request.matches[2];
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos) {
    throw ApiError(ErrorCode::not_found, "frame: " + quote_request_text(text) + " is not a frame number", "frame");
  }
  return std::stoi(text);
}

std::string checked_scene_id(const httplib::Request& request) {
  const std::string id = request.matches[1];
  if (!is_scene_id(id)) {
    throw ApiError(ErrorCode::not_found, "no scene " + quote_request_text(id) +
                                             ": scene ids are 64 lowercase hexadecimal digits or a built-in name");
  }
  return id;
}

std::vector<std::string> query_values(const httplib::Request& request, const std::string& name) {
  std::vector<std::string> values;
  const size_t question = request.target.find('?');
  if (question == std::string::npos) return values;
  const std::string query = request.target.substr(question + 1);
  size_t start = 0;
  while (start <= query.size()) {
    size_t end = query.find('&', start);
    if (end == std::string::npos) end = query.size();
    const std::string piece = query.substr(start, end - start);
    const size_t equals = piece.find('=');
    const std::string key = httplib::detail::decode_url(piece.substr(0, equals), true);
    if (key == name) {
      values.push_back(equals == std::string::npos ? std::string()
                                                   : httplib::detail::decode_url(piece.substr(equals + 1), true));
    }
    start = end + 1;
  }
  return values;
}

int64_t integer_parameter(const std::string& name, const std::string& text, int64_t lo, int64_t hi) {
  int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  if (text.empty() || ptr != end || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    throw ApiError(ErrorCode::invalid_argument, name + ": " + quote_request_text(text) + " is not an integer", name);
  }
  if (ec == std::errc::result_out_of_range || value < lo || value > hi) {
    throw ApiError(ErrorCode::invalid_argument, name + ": " + quote_request_text(text) + " is outside " + range, name);
  }
  return value;
}

}  // namespace dacrt::server
