#include "command_line/option_checks.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace dacrt::command_line {
namespace {

/// Shortest text that reads back as the same double ("0.5", "1e+300").
std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  double back = 0;
  for (int digits = 1; digits <= 17; ++digits) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", digits, value);
    if (std::sscanf(shorter, "%lf", &back) == 1 && back == value) return shorter;
  }
  return text;
}

}  // namespace

std::string number_problem(const std::string& text, double lo, double hi) {
  const std::string range = "[" + number_text(lo) + ", " + number_text(hi) + "]";
  if (text.empty()) return "empty value, expected a number in " + range;
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
    return "'" + text + "' is not a finite number in " + range;
  }
  if (value < lo || value > hi) return text + " is out of range " + range;
  return "";
}

float parse_finite_float(const std::string& what, const std::string& text) {
  const double largest = double(std::numeric_limits<float>::max());
  const std::string problem = number_problem(text, -largest, largest);
  if (!problem.empty()) throw std::invalid_argument(what + ": " + problem);
  float value = 0.f;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

CLI::Validator number_in(double lo, double hi) {
  return CLI::Validator([lo, hi](std::string& text) { return number_problem(text, lo, hi); },
                        "[" + number_text(lo) + ", " + number_text(hi) + "]");
}

std::vector<std::string> split_list(const std::string& what, const std::string& text) {
  std::vector<std::string> items;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (items.back().empty()) throw std::invalid_argument(what + ": empty item in '" + text + "'");
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

std::vector<float> parse_finite_triple(const std::string& what, const std::string& text) {
  const std::vector<std::string> parts = split_list(what, text);
  if (parts.size() != 3) throw std::invalid_argument(what + ": expected X,Y,Z (three numbers), got '" + text + "'");
  std::vector<float> values;
  for (const std::string& part : parts) values.push_back(parse_finite_float(what, part));
  return values;
}

}  // namespace dacrt::command_line
