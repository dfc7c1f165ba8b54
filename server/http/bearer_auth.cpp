#include "server/http/bearer_auth.h"

#include <cctype>

namespace dacrt::server {

bool constant_time_equal(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char difference = 0;
  for (size_t i = 0; i < a.size(); ++i) difference |= static_cast<unsigned char>(a[i] ^ b[i]);
  // volatile keeps the compiler from turning the loop into an early-exit comparison.
  volatile unsigned char result = difference;
  return result == 0;
}

bool bearer_token_matches(const std::string& authorization_header, const std::string& token) {
  static const std::string scheme = "bearer ";
  if (authorization_header.size() < scheme.size()) return false;
  for (size_t i = 0; i < scheme.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(authorization_header[i])) != scheme[i]) return false;
  }
  return constant_time_equal(authorization_header.substr(scheme.size()), token);
}

}  // namespace dacrt::server
