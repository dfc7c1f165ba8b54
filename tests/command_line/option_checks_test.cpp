// The checks the three programs' command lines share: every message names what is wrong and the allowed range,
// and CLI11 reports them under the option's name.

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>

#include "command_line/command_line_parser.h"
#include "command_line/option_checks.h"

namespace dacrt::command_line {
namespace {

TEST(OptionChecks, IntegerProblemsNameTheRange) {
  EXPECT_EQ(integer_problem<int>("12", 1, 16), "");
  EXPECT_EQ(integer_problem<int>("0", 1, 16), "0 is out of range [1, 16]");
  EXPECT_EQ(integer_problem<int>("abc", 1, 16), "'abc' is not an integer in [1, 16]");
  EXPECT_EQ(integer_problem<int>("4x", 1, 16), "'4x' is not an integer in [1, 16]");
  EXPECT_EQ(integer_problem<int>("", 1, 16), "empty value, expected an integer in [1, 16]");
  EXPECT_EQ(integer_problem<int>("99999999999", 1, 16), "99999999999 is out of range [1, 16]");
  EXPECT_EQ(integer_problem<uint64_t>("-3", 0, 5), "'-3' is not an integer in [0, 5]");
  EXPECT_EQ(integer_problem<uint64_t>("18446744073709551615", 0, std::numeric_limits<uint64_t>::max()), "");
  EXPECT_EQ(parse_integer<int>("--listen (port)", "8080", 0, 65535), 8080);
  EXPECT_THROW(parse_integer<int>("--listen (port)", "70000", 0, 65535), std::invalid_argument);
}

TEST(OptionChecks, NumbersAreFiniteAndInRange) {
  EXPECT_EQ(number_problem("0.5", 0, 1), "");
  EXPECT_EQ(number_problem("1.5", 0, 1), "1.5 is out of range [0, 1]");
  EXPECT_EQ(number_problem("inf", -64, 64), "'inf' is not a finite number in [-64, 64]");
  EXPECT_EQ(number_problem("nan", 0, 1), "'nan' is not a finite number in [0, 1]");
  EXPECT_EQ(number_problem("", 0, 1), "empty value, expected a number in [0, 1]");
  EXPECT_EQ(parse_finite_triple("--eye", "1,-2.5,3e2"), (std::vector<float>{1.f, -2.5f, 300.f}));
  EXPECT_THROW(parse_finite_triple("--eye", "1,2"), std::invalid_argument);
  EXPECT_THROW(parse_finite_triple("--eye", "1,,2"), std::invalid_argument);
  EXPECT_THROW(parse_finite_triple("--eye", "1,2,1e39"), std::invalid_argument) << "beyond a float";
}

/// The message of the std::invalid_argument that parsing `args` with `app` throws.
std::string parse_error(CLI::App& app, const std::vector<std::string>& args) {
  try {
    parse_arguments(app, args, " (no words here)");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CommandLineParser, ErrorsNameTheOptionAndWordsNoOptionTakes) {
  const auto make = [](CLI::App& app, int& n, bool& flag) {
    configure_app(app, "usage: test", "");
    add_integer(app, "--count", n, 1, 9, "N", "how many");
    app.add_flag("--flag", flag, "a flag");
  };
  int n = 3;
  bool flag = false;
  {
    CLI::App app;
    make(app, n, flag);
    EXPECT_EQ(parse_error(app, {"--count", "10"}), "--count: 10 is out of range [1, 9]");
  }
  {
    CLI::App app;
    make(app, n, flag);
    // Decimal, as the message says: CLI11's own conversion would take a leading 0 for octal ("08" invalid).
    EXPECT_EQ(parse_error(app, {"--count", "08"}), "");
    EXPECT_EQ(n, 8);
  }
  {
    CLI::App app;
    make(app, n, flag);
    EXPECT_EQ(parse_error(app, {"--bogus=1"}), "unknown option '--bogus'");
  }
  {
    CLI::App app;
    make(app, n, flag);
    EXPECT_EQ(parse_error(app, {"stray"}), "unexpected argument 'stray' (no words here)");
  }
  {
    CLI::App app;
    make(app, n, flag);
    EXPECT_EQ(parse_error(app, {"--flag=yes"}), "--flag takes no value");
  }
  {
    CLI::App app;
    make(app, n, flag);
    EXPECT_EQ(parse_error(app, {"--count"}), "--count needs a value");
  }
  {
    CLI::App app;
    make(app, n, flag);
    EXPECT_EQ(parse_error(app, {"--count", "4", "--count=5"}), "") << "the last value wins";
    EXPECT_EQ(n, 5);
    EXPECT_THROW(refuse_repeats(app), std::invalid_argument);
  }
  {
    CLI::App app;
    n = 3;
    make(app, n, flag);
    EXPECT_NE(app.help().find("how many, N in [1, 9] (default: 3)"), std::string::npos) << app.help();
    EXPECT_EQ(app.help().rfind("usage: test", 0), 0u) << app.help();
  }
}

}  // namespace
}  // namespace dacrt::command_line
