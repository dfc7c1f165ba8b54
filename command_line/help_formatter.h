#pragma once
// --help of the three programs: a hand-written usage synopsis, then CLI11's option list in which every option
// shows its allowed range and its default as the parser really has it (captured from the bound variable, so the
// help cannot drift from the code).

#include <CLI/CLI.hpp>

#include <string>

namespace dacrt::command_line {

class HelpFormatter : public CLI::Formatter {
 public:
  /// `usage`: the text before the option list ("usage: dacrt-render [SCENE] ...", blank line, what it does).
  explicit HelpFormatter(std::string usage);
  std::string make_usage(const CLI::App* app, std::string name) const override;
  /// The option's description, then " (default: D)" when it takes a value and has a default.
  std::string make_option_desc(const CLI::Option* option) const override;

 private:
  std::string usage_;
};

}  // namespace dacrt::command_line
