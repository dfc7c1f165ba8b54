#include "server/core/message_text.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>

namespace dacrt::server {
namespace {

/// The length of the valid UTF-8 sequence starting at text[i], or 0 when none starts there.
size_t sequence_length(const std::string& text, size_t i) {
  const uint8_t c = uint8_t(text[i]);
  size_t extra = 0;
  uint8_t second_lo = 0x80, second_hi = 0xBF;  // the range allowed for the byte after the lead byte
  if (c < 0x80) {
    return 1;
  } else if (c >= 0xC2 && c <= 0xDF) {
    extra = 1;
  } else if (c >= 0xE0 && c <= 0xEF) {
    extra = 2;
    if (c == 0xE0) second_lo = 0xA0;  // overlong
    if (c == 0xED) second_hi = 0x9F;  // surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    extra = 3;
    if (c == 0xF0) second_lo = 0x90;  // overlong
    if (c == 0xF4) second_hi = 0x8F;  // above U+10FFFF
  } else {
    return 0;
  }
  if (text.size() - i <= extra) return 0;
  for (size_t k = 1; k <= extra; ++k) {
    const uint8_t b = uint8_t(text[i + k]);
    const uint8_t lo = k == 1 ? second_lo : 0x80, hi = k == 1 ? second_hi : 0xBF;
    if (b < lo || b > hi) return 0;
  }
  return extra + 1;
}

}  // namespace

bool is_valid_utf8(const std::string& text) {
  for (size_t i = 0; i < text.size();) {
    const size_t n = sequence_length(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string as_valid_utf8(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const size_t n = sequence_length(text, i);
    if (n == 0) {
      out.push_back('?');
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return out;
}

std::string quoted_for_message(const std::string& text) {
  std::string out = "'";
  const size_t shown = std::min<size_t>(text.size(), 120);
  for (size_t i = 0; i < shown; ++i) {
    const uint8_t c = uint8_t(text[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\' && c != '\'') {
      out.push_back(char(c));
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      out += escaped;
    }
  }
  if (shown < text.size()) out += "...";
  return out + "'";
}

namespace {

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

}  // namespace

std::string without_folder(std::string message, const std::filesystem::path& folder) {
  replace_all(message, folder.string() + "/", "");
  replace_all(message, folder.string(), "the upload");
  return as_valid_utf8(message);
}

}  // namespace dacrt::server
