#include "server/core/bearer_token.h"

#include <algorithm>
#include <cctype>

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
  // volatile keeps the compiler from turning the loop into an early-exit comparison.
  volatile unsigned result = difference;
  return result == 0;
}

bool bearer_token_matches(std::string_view authorization, std::string_view token) {
  constexpr std::string_view scheme = "bearer ";
  if (authorization.size() < scheme.size()) return false;
  for (size_t i = 0; i < scheme.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(authorization[i])) != scheme[i]) return false;
  }
  return constant_time_equal(authorization.substr(scheme.size()), token);
}

}  // namespace dacrt::server
