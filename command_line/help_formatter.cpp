#include "command_line/help_formatter.h"

#include <utility>

namespace dacrt::command_line {

HelpFormatter::HelpFormatter(std::string usage) : usage_(std::move(usage)) {
  column_width(30);
}

std::string HelpFormatter::make_usage(const CLI::App*, std::string) const { return usage_ + "\n"; }

std::string HelpFormatter::make_option_desc(const CLI::Option* option) const {
  std::string description = option->get_description();
  if (option->get_type_size() != 0 && !option->get_default_str().empty()) {
    description += " (default: " + option->get_default_str() + ")";
  }
  return description;
}

}  // namespace dacrt::command_line
