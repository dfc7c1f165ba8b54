// dacrt-bench's timing and profile (bench/bench_runner.cpp, report_json.cpp, report_profile.cpp) and the options
// that drive them: cold and warm calls are both reported and split into setup and traverse, --profile reaches the
// JSON, and bad values of the new options are refused by name.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "bench_methods.h"
#include "bench_option_refusal.h"
#include "bench_options.h"
#include "bench_runner.h"
#include "report_json.h"
#include "report_profile.h"
#include "scene/scene_test_support.h"

namespace dacrt::bench {
namespace {

TEST(BenchTiming, ColdAndWarmAreSplitIntoSetupAndTraverseAndTheProfileReachesTheJson) {
  BenchOptions options = parse_bench_options({"--scene", "hall", "--sizes", "32", "--spp", "1", "--methods",
                                              "afra,ours,afra-paper", "--repeat", "3", "--profile"});
  ASSERT_TRUE(options.profile);
  std::ostringstream log;
  const BenchRun run = run_benchmark(options, log);
  ASSERT_EQ(run.results.size(), 3u) << log.str();
  EXPECT_EQ(run.dacrt_disagreements, 0u);
  for (const BenchResult& r : run.results) {
    SCOPED_TRACE(r.method);
    EXPECT_GT(r.cold_ms, 0.0);
    EXPECT_GT(r.trace_ms, 0.0);
    EXPECT_GE(r.cold_ms, r.cold_traverse_ms);
    EXPECT_NEAR(r.setup_ms + r.traverse_ms, r.trace_ms, 1e-9);
    EXPECT_NEAR(r.cold_setup_ms + r.cold_traverse_ms, r.cold_ms, 1e-9);
    EXPECT_LE(r.warm_min_ms, r.trace_ms);  // the median of three is not below their minimum
    ASSERT_NE(r.stats.profile, nullptr);
  }
  std::ostringstream profile_text;
  print_profiles(run.results, profile_text);
  EXPECT_NE(profile_text.str().find("profile hall 32^2 primary ours"), std::string::npos) << profile_text.str();
  EXPECT_NE(profile_text.str().find("classification"), std::string::npos) << "afra-paper's two-pass filter";

  dacrt::scene_testing::TempDir dir;
  const std::string path = dir.file("out.json");
  write_json_report(run.results, options, path);
  std::ifstream in(path);
  const nlohmann::json doc = nlohmann::json::parse(in);
  EXPECT_TRUE(doc["machine"].contains("isa_used"));
  for (const nlohmann::json& r : doc["results"]) {
    for (const char* key : {"trace_ms", "warm_setup_ms", "warm_traverse_ms", "warm_min_ms", "cold_ms",
                            "cold_setup_ms", "cold_traverse_ms", "ray_swaps", "profile"}) {
      EXPECT_TRUE(r.contains(key)) << key;
    }
    EXPECT_TRUE(r["profile"]["phases"].contains("leaves"));
    EXPECT_EQ(r["profile"]["depth_bands"].size(), size_t(kDepthBands));
  }
}

TEST(BenchTiming, NewOptionsParseAndRefuseBadValuesByName) {
  const BenchOptions defaults = parse_bench_options({});
  EXPECT_EQ(defaults.repeat, 3);
  EXPECT_FALSE(defaults.profile);
  const BenchOptions o = parse_bench_options({"--skip-alpha", "0.7", "--sampling-min-rays", "2000",
                                              "--sampling-saving", "0", "--samples", "50",
                                              "--improvements-ablation"});
  EXPECT_FLOAT_EQ(o.dacrt.skip_alpha_threshold, 0.7f);
  EXPECT_EQ(o.dacrt.sampling_min_rays, 2000);
  EXPECT_EQ(o.dacrt.sampling_expected_saving, 0.f);
  EXPECT_EQ(o.dacrt.sample_count, 50);
  for (const std::string& m : recursion_ablation_method_names()) {
    EXPECT_NE(std::find(o.methods.begin(), o.methods.end(), m), o.methods.end()) << m;
    EXPECT_TRUE(is_dacrt_method(m)) << m;
    EXPECT_FALSE(variant_base(m).empty()) << m;
  }
  const auto refused = expect_refused;
  refused({"--skip-alpha", "1.5"}, "--skip-alpha");
  refused({"--sampling-saving", "x"}, "--sampling-saving");
  refused({"--samples", "0"}, "--samples");
  refused({"--profile=yes"}, "--profile");
  refused({"--methods", "ours-two-pass"}, "unknown method");
}

}  // namespace
}  // namespace dacrt::bench
