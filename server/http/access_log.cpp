#include "server/http/access_log.h"

#include <cstdio>

namespace dacrt::server {

std::string access_log_line(const httplib::Request& request, const httplib::Response& response, double milliseconds,
                            const std::string& connection_peer) {
  std::string target = request.target.empty() ? request.path : request.target;
  if (target.size() > 200) target = target.substr(0, 200) + "...";
  for (char& c : target) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f || c == '"') c = '?';
  }
  std::string method = request.method.empty() ? "-" : request.method.substr(0, 16);
  for (char& c : method) {
    if (static_cast<unsigned char>(c) <= 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  }
  std::string bytes = "-";
  if (!response.body.empty()) {
    bytes = std::to_string(response.body.size()) + "B";
  } else if (!response.is_chunked_content_provider_) {
    bytes = std::to_string(response.content_length_) + "B";
  }
  char time[32] = "-";
  if (milliseconds >= 0) std::snprintf(time, sizeof time, "%.1fms", milliseconds);
  // A request refused before httplib parsed it (a broken request line) has no peer address filled in.
  std::string peer = connection_peer.empty() ? "-" : connection_peer;
  if (!request.remote_addr.empty()) peer = request.remote_addr + ":" + std::to_string(request.remote_port);
  return "http " + peer + " \"" + method + " " + target +
         "\" " + std::to_string(response.status) + " " + bytes + " " + time;
}

}  // namespace dacrt::server
