// dacrt-bench's --help: it lists the defaults the parser really starts from, and the README's usage block says
// the same as --help (issue 10: the README showed --sizes 512,1024,2048,4096 and all three kinds).

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "bench_option_refusal.h"
#include "bench_options.h"

namespace dacrt::bench {
namespace {

/// `text` with every run of white space made one space, trimmed.
std::string squeeze(const std::string& text) {
  std::istringstream words(text);
  std::string out, word;
  while (words >> word) out += (out.empty() ? "" : " ") + word;
  return out;
}

TEST(BenchOptions, HelpListsTheDefaultsTheParserStartsFrom) {
  const BenchOptions defaults = parse_bench_options({});
  const std::string help = bench_usage();
  std::string sizes;
  for (const int size : defaults.sizes) sizes += (sizes.empty() ? "" : ",") + std::to_string(size);
  EXPECT_NE(help.find("(default: " + sizes + ")"), std::string::npos) << help;
  EXPECT_NE(help.find("(default: primary)"), std::string::npos) << help;
  EXPECT_NE(help.find("(default: afra,ours,embree)"), std::string::npos) << help;
  EXPECT_NE(help.find("(default: " + std::to_string(defaults.repeat) + ")"), std::string::npos) << help;
  EXPECT_NE(help.find("(default: 0.6)"), std::string::npos) << "--skip-alpha\n" << help;
  EXPECT_NE(help.find("(default: right)"), std::string::npos) << "--double-miss\n" << help;
}

TEST(BenchOptions, ReadmeUsageBlockMatchesHelp) {
  std::ifstream in(std::string(DACRT_SOURCE_DIR) + "/README.md");
  const std::string readme{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const size_t section = readme.find("\n## dacrt-bench\n");
  ASSERT_NE(section, std::string::npos);
  const size_t open = readme.find("```\n", section);
  const size_t close = readme.find("```", open + 4);
  ASSERT_NE(close, std::string::npos);
  const std::string block = readme.substr(open + 4, close - open - 4);

  const std::string help = bench_usage();
  ASSERT_EQ(help.rfind("usage: ", 0), 0u);
  const std::string usage = help.substr(7, help.find("\n\n") - 7);  // the synopsis, up to the first blank line
  EXPECT_EQ(squeeze(block), squeeze(usage));
  // The defaults the prose after the block names are the parser's.
  std::string sizes;
  for (const int size : parse_bench_options({}).sizes) sizes += (sizes.empty() ? "" : ",") + std::to_string(size);
  EXPECT_NE(readme.find("(`--sizes " + sizes + " --spp 4 --kinds primary", close), std::string::npos);
}

TEST(BenchOptions, ParsingRefusesBadValuesByName) {
  const auto refused = expect_refused;
  refused({"--sizes", "512,,1024"}, "--sizes");
  refused({"--sizes", "0"}, "[1, 65535]");
  refused({"--sizes", "512,512"}, "given twice");
  refused({"--kinds", "primary,tertiary"}, "--kinds");
  refused({"--isa", "sse9"}, "--isa");
  refused({"--double-miss", "left"}, "--double-miss");
  refused({"--threads", "0"}, "--threads: 0 is out of range [1, 4096]");
  refused({"stray.glb"}, "scenes are given with --scene");
  refused({"--frobnicate"}, "unknown option '--frobnicate'");
  refused({"--explain-csv", "x.csv"}, "--explain-mismatches");
  const BenchOptions o = parse_bench_options({"--scene", "hall", "--scene", "terrain", "--sizes", "64,128",
                                              "--threads=2", "--profile-choices", "--isa", "scalar"});
  EXPECT_EQ(o.scenes, (std::vector<std::string>{"hall", "terrain"}));
  EXPECT_EQ(o.sizes, (std::vector<int>{64, 128}));
  EXPECT_EQ(o.threads, 2);
  EXPECT_TRUE(o.profile) << "--profile-choices implies --profile";
  EXPECT_EQ(o.isa, KernelIsa::scalar);
}

}  // namespace
}  // namespace dacrt::bench
