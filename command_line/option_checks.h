#pragma once
// Value checks for command-line options whose messages name the allowed range ("--width: 70000 is out of range
// [1, 16384]"). CLI11 runs a Validator on the option's text before it converts it, so a bad value never reaches
// CLI11's own, vaguer "Could not convert" error.

#include <CLI/CLI.hpp>

#include <charconv>
#include <stdexcept>
#include <string>
#include <vector>

namespace dacrt::command_line {

/// "[lo, hi]", as every range in a message or in --help is written.
template <typename Int>
std::string range_text(Int lo, Int hi) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about "[" + std::to_string(lo).
  std::string text = "[";
  text += std::to_string(lo);
  text += ", ";
  text += std::to_string(hi);
  text += "]";
  return text;
}

/// What is wrong with `text` as a decimal integer in [lo, hi]; empty when nothing is.
template <typename Int>
std::string integer_problem(const std::string& text, Int lo, Int hi) {
  if (text.empty()) return "empty value, expected an integer in " + range_text(lo, hi);
  Int value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  const bool digits_only = ptr == end;
  if (ec == std::errc::result_out_of_range && digits_only) return text + " is out of range " + range_text(lo, hi);
  if (ec != std::errc() || !digits_only) return "'" + text + "' is not an integer in " + range_text(lo, hi);
  if (value < lo || value > hi) return text + " is out of range " + range_text(lo, hi);
  return "";
}

/// `text` as an integer in [lo, hi]; throws std::invalid_argument "what: <problem>" otherwise. For values that are
/// parts of an option (the port of HOST:PORT), where no Validator sees them on their own.
template <typename Int>
Int parse_integer(const std::string& what, const std::string& text, Int lo, Int hi) {
  const std::string problem = integer_problem(text, lo, hi);
  if (!problem.empty()) throw std::invalid_argument(what + ": " + problem);
  Int value{};
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

/// The CLI11 check of an integer option: integer_problem() as its message. A good value is rewritten in plain
/// decimal, because CLI11 then converts with strtoll(..., 0), which would read "010" as octal 8.
template <typename Int>
CLI::Validator integer_in(Int lo, Int hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) {
        std::string problem = integer_problem(text, lo, hi);
        if (problem.empty()) text = std::to_string(parse_integer("", text, lo, hi));
        return problem;
      },
      range_text(lo, hi));
}

/// What is wrong with `text` as a finite decimal number in [lo, hi]; empty when nothing is.
std::string number_problem(const std::string& text, double lo, double hi);

/// `text` as a finite number; throws std::invalid_argument "what: <problem>" otherwise.
float parse_finite_float(const std::string& what, const std::string& text);

/// The CLI11 check of a number option: number_problem() as its message.
CLI::Validator number_in(double lo, double hi);

/// Comma-separated items, none empty ("a,,b" is refused); `what` names the option in the error.
std::vector<std::string> split_list(const std::string& what, const std::string& text);

/// "X,Y,Z": three finite numbers (as 32-bit floats, which the renderer uses); `what` names the option.
std::vector<float> parse_finite_triple(const std::string& what, const std::string& text);

}  // namespace dacrt::command_line
