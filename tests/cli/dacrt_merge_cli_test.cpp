// dacrt-merge as a user runs it: parts rendered by dacrt-render --sample-begin/--sample-count merge into the
// image of the whole job; mismatched parts are refused with exit status 2 naming the problem, and nothing is
// written; bad arguments name the option.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_test_support.h"
#include "cli/exr_header.h"
#include "image/image_io.h"

namespace dacrt::cli_testing {
namespace {

using scene_testing::TempDir;

CliRun run_merge(const TempDir& dir, const std::vector<std::string>& args) {
  return run_program(DACRT_MERGE_EXE, dir, args);
}

TEST(DacrtMergeCli, PartsMergeIntoTheWholeRender) {
  TempDir dir;
  ASSERT_EQ(run_cli(dir, small_job({"--out", "whole.exr", "--stats", "whole.json"})).exit_status, 0);
  const CliRun a = run_cli(dir, small_job({"--sample-count", "1", "--out", "a.exr", "--stats", "a.json"}));
  ASSERT_EQ(a.exit_status, 0) << a.err;
  EXPECT_NE(a.out.find("samples [0, 1) of 4 spp"), std::string::npos) << a.out;
  ASSERT_EQ(run_cli(dir, small_job({"--sample-begin", "1", "--out", "b.exr", "--stats", "b.json"})).exit_status, 0);
  const ExrHeader part = read_exr_header(dir.file("b.exr"));
  EXPECT_EQ(part.int_value("dacrt/sampleBegin"), 1);
  EXPECT_EQ(part.int_value("dacrt/sampleCount"), 3);
  EXPECT_EQ(part.int_value("dacrt/spp"), 4);

  const CliRun merged = run_merge(dir, {"b.exr", "a.exr", "--out", "m.exr", "--stats", "b.json", "a.json",
                                        "--stats-out", "m.json", "--preview", "m.png"});
  ASSERT_EQ(merged.exit_status, 0) << merged.err;
  EXPECT_NE(merged.out.find("merged 2 parts"), std::string::npos) << merged.out;
  const ImageRGBA whole = read_image(dir.file("whole.exr")), m = read_image(dir.file("m.exr"));
  ASSERT_EQ(m.pixels.size(), whole.pixels.size());
  for (size_t i = 0; i < m.pixels.size(); ++i) {
    ASSERT_NEAR(m.pixels[i], whole.pixels[i], std::max(1e-6f, 2.4e-7f * std::fabs(whole.pixels[i]))) << i;
  }
  const ExrHeader header = read_exr_header(dir.file("m.exr"));
  EXPECT_EQ(header.int_value("dacrt/sampleBegin"), 0);
  EXPECT_EQ(header.int_value("dacrt/sampleCount"), 4);
  EXPECT_EQ(header.int_value("dacrt/mergedParts"), 2);
  EXPECT_EQ(header.string_value("dacrt/jobHash"), read_exr_header(dir.file("whole.exr")).string_value("dacrt/jobHash"));
  const nlohmann::json stats = read_json(dir.file("m.json")), whole_stats = read_json(dir.file("whole.json"));
  EXPECT_EQ(stats["totals"]["rays"], whole_stats["totals"]["rays"]);
  EXPECT_TRUE(std::filesystem::exists(dir.file("m.png")));
}

TEST(DacrtMergeCli, MismatchedPartsAreRefusedAndNothingIsWritten) {
  TempDir dir;
  ASSERT_EQ(run_cli(dir, small_job({"--sample-count", "2", "--out", "a.exr"})).exit_status, 0);
  ASSERT_EQ(run_cli(dir, with_value(small_job({"--sample-begin", "2", "--out", "b.exr"}), "--seed", "8")).exit_status, 0);
  CliRun run = run_merge(dir, {"a.exr", "b.exr", "--out", "m.exr"});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find("are parts of different jobs: dacrt/seed is 7 in a.exr, 8 in b.exr"), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("m.exr")));
  run = run_merge(dir, {"a.exr", "--out", "m.exr"});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find("samples [2, 4) of 4 are in no part"), std::string::npos) << run.err;
  run = run_merge(dir, {"missing.exr", "--out", "m.exr"});
  EXPECT_EQ(run.exit_status, 1);
  EXPECT_NE(run.err.find("missing.exr"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("m.exr")));
}

TEST(DacrtMergeCli, BadArgumentsNameTheOption) {
  TempDir dir;
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--out", "m.exr"}, "PART: give the parts' EXRs"},
      {{"a.exr"}, "nothing to write"},
      {{"a.exr", "--out", "m.exr", "--stats-out", "m.json"}, "--stats-out needs the parts' --stats"},
      {{"a.exr", "b.exr", "--out", "m.exr", "--stats", "a.json", "--stats-out", "m.json"},
       "--stats: 1 statistics files for 2 parts"},
      {{"a.exr", "--out", "a.exr"}, "'a.exr' is both a part and an output"},
      {{"a.exr", "--out", "m.exr", "--bogus"}, "--bogus"},
  };
  for (const auto& [args, message] : cases) {
    const CliRun run = run_merge(dir, args);
    EXPECT_EQ(run.exit_status, 2) << message;
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
  }
  const CliRun help = run_merge(dir, {"--help"});
  EXPECT_EQ(help.exit_status, 0);
  EXPECT_NE(help.out.find("usage: dacrt-merge PART.exr..."), std::string::npos);
}

TEST(DacrtRenderCli, SampleRangeOptionsAreCheckedAgainstTheSpp) {
  TempDir dir;
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--sample-begin", "4"}, "--sample-begin: 4 is not below --spp 4"},
      {{"--sample-begin", "1", "--sample-count", "4"}, "--sample-count: samples 1 + 4 run past --spp 4"},
      {{"--sample-begin", "-1"}, "--sample-begin"},
  };
  for (const auto& [args, message] : cases) {
    std::vector<std::string> all = small_job(args);
    all.insert(all.end(), {"--out", "x.exr"});
    const CliRun run = run_cli(dir, all);
    EXPECT_EQ(run.exit_status, 2) << message;
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
  }
}

}  // namespace
}  // namespace dacrt::cli_testing
