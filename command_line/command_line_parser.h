#pragma once
// One way for the three programs to set up CLI11 and run it: errors come back as std::invalid_argument (a library
// never prints or exits; main() does), unknown options and stray words get messages of our own, and --help is an
// ordinary flag that main() answers.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "command_line/option_checks.h"

namespace dacrt::command_line {

/// Sets up `app`: the HelpFormatter with `usage`, `footer` after the options, no CLI11 help flag (the caller adds
/// -h/--help as a flag), "--flag=value" refused for flags, and every option taking its last value when given
/// twice (callers that refuse repeats check Option::count() afterwards).
void configure_app(CLI::App& app, const std::string& usage, const std::string& footer);

/// Adds the option `name` bound to `value` with the integer check [lo, hi], its default shown in --help, and
/// `value_name` (W, N, ...) as the placeholder.
template <typename Int>
CLI::Option* add_integer(CLI::App& app, const std::string& name, Int& value, Int lo, Int hi,
                         const std::string& value_name, const std::string& description) {
  return app.add_option(name, value, description + ", " + value_name + " in " + range_text(lo, hi))
      ->transform(integer_in(lo, hi))  // a transform, not a check: it may rewrite the text (see integer_in)
      ->option_text(value_name)
      ->capture_default_str();
}

/// Parses `args` (argv[1..]) into `app`. Throws std::invalid_argument with CLI11's message (which names the
/// option) or, for a word no option takes, "unknown option '--x'" / "unexpected argument 'x'" + `stray_hint`.
void parse_arguments(CLI::App& app, const std::vector<std::string>& args, const std::string& stray_hint = "");

/// The options given more than once, by name, for the programs that refuse repeats.
void refuse_repeats(const CLI::App& app, const std::vector<std::string>& repeatable = {});

}  // namespace dacrt::command_line

