#include "command_line/command_line_parser.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "command_line/help_formatter.h"

namespace dacrt::command_line {

void configure_app(CLI::App& app, const std::string& usage, const std::string& footer) {
  app.formatter(std::make_shared<HelpFormatter>(usage));
  app.footer(footer);
  app.set_help_flag();  // main() prints the help; CLI11's flag would throw CallForHelp from the library
  app.allow_extras();   // so that parse_arguments() can word the error for a word no option takes
  app.option_defaults()->disable_flag_override()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

void parse_arguments(CLI::App& app, const std::vector<std::string>& args, const std::string& stray_hint) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes its arguments last first
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& error) {
    // CLI11 names a flag given "--flag=value" without its dashes; say it as the user wrote it.
    const std::string message = error.what(), override_suffix = " was given a disallowed flag override";
    if (message.ends_with(override_suffix)) {
      const std::string name = message.substr(0, message.size() - override_suffix.size());
      throw std::invalid_argument((name.size() == 1 ? "-" : "--") + name + " takes no value");
    }
    // "--out: 1 required TEXT missing" names CLI11's type; say what the user lacks.
    const size_t colon = message.find(": ");
    if (colon != std::string::npos && message.ends_with(" missing") &&
        message.find(" required ", colon) != std::string::npos) {
      throw std::invalid_argument(message.substr(0, colon) + " needs a value");
    }
    throw std::invalid_argument(message);
  }
  std::vector<std::string> extras = app.remaining();
  // CLI11 files the "--" that ends the options among the unused words; what follows it went to the positionals.
  std::erase(extras, std::string("--"));
  if (extras.empty()) return;
  const std::string& first = extras.front();
  if (first.size() > 1 && first[0] == '-') {
    const std::string name = first.substr(0, first.find('='));
    throw std::invalid_argument("unknown option '" + name + "'");  // main() adds where the options are listed
  }
  throw std::invalid_argument("unexpected argument '" + first + "'" + stray_hint);
}

void refuse_repeats(const CLI::App& app, const std::vector<std::string>& repeatable) {
  for (const CLI::Option* option : app.get_options()) {
    if (option->count() <= 1 || option->get_positional()) continue;
    const std::string name = option->get_name();
    if (std::find(repeatable.begin(), repeatable.end(), name) != repeatable.end()) continue;
    throw std::invalid_argument(name + " is given twice");
  }
}

}  // namespace dacrt::command_line
