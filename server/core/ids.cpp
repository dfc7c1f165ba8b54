#include "server/core/ids.h"

#include <random>

namespace dacrt::server {

std::string random_hex(size_t digits) {
  // One generator per thread: no lock, and each is seeded from the system's entropy (ids must not repeat across
  // restarts, so a fixed seed would be wrong).
  thread_local std::mt19937_64 generator([] {
    std::random_device device;
    std::seed_seq seed{device(), device(), device(), device(), device(), device(), device(), device()};
    return std::mt19937_64(seed);
  }());
  static constexpr char kHex[] = "0123456789abcdef";
  std::string text;
  text.reserve(digits);
  uint64_t bits = 0;
  for (size_t i = 0; i < digits; ++i) {
    if (i % 16 == 0) bits = generator();
    text.push_back(kHex[bits & 15]);
    bits >>= 4;
  }
  return text;
}

std::string new_job_id() { return random_hex(32); }

bool is_lower_hex(std::string_view text, size_t length) {
  if (text.size() != length) return false;
  for (const char c : text) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

bool is_job_id(std::string_view text) { return is_lower_hex(text, 32); }

bool is_builtin_scene_id(std::string_view text) { return text == kBuiltinSceneId; }

bool is_scene_id(std::string_view text) { return is_lower_hex(text, 64) || is_builtin_scene_id(text); }

}  // namespace dacrt::server
