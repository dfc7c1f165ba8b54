// dacrt-bench --frames A-B[:STEP] --fps --animation: the range is read as dacrt-render reads it
// (command_line/frame_range.h) and bad ranges are refused naming the problem; the dynamic defaults apply
// only to what the command line leaves out.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench_option_refusal.h"
#include "bench_options.h"
#include "command_line/frame_range.h"

namespace dacrt::bench {
namespace {

TEST(DynamicBenchOptions, FrameRangesAreRefusedByName) {
  const std::string scene = "walk.gltf";
  expect_refused({"--scene", scene, "--frames", "5-2"}, "--frames: 5-2 is inverted");
  expect_refused({"--scene", scene, "--frames", "-1-3"}, "--frames");
  expect_refused({"--scene", scene, "--frames", "0-3:0"}, "the step must be at least 1");
  expect_refused({"--scene", scene, "--frames", "0-x"}, "expected A-B or A-B:STEP");
  expect_refused({"--scene", scene, "--frames", "0-3", "--fps", "0"}, "--fps");
  expect_refused({"--scene", scene, "--fps", "30"}, "--fps needs --frames");
  expect_refused({"--scene", scene, "--animation", "Walk"}, "--animation needs --frames");
  expect_refused({"--frames", "0-3"}, "--frames needs exactly one --scene");
  expect_refused({"--scene", "hall", "--frames", "0-3"}, "animated .gltf or .glb");
  expect_refused({"--scene", scene, "--scene", "b.glb", "--frames", "0-3"}, "exactly one --scene");
  expect_refused({"--scene", scene, "--frames", "0-3", "--profile"}, "--profile is not valid with --frames");
}

TEST(DynamicBenchOptions, NegativeFirstFrameIsNamed) {
  expect_invalid_argument([] { command_line::parse_frame_range("--frames", "-2-3"); }, "frame -2 is negative");
}

TEST(DynamicBenchOptions, PastTheAnimationsEndIsNamed) {
  // 1 s at 24 fps: frames 0-24.
  EXPECT_NO_THROW(command_line::check_frames_within("--frames", command_line::parse_frame_range("--frames", "0-24"),
                                                    24, 1.0, "0 'Walk'"));
  expect_invalid_argument(
      [] {
        command_line::check_frames_within("--frames", command_line::parse_frame_range("--frames", "0-30"), 24, 1.0,
                                          "0 'Walk'");
      },
      "frame 30 is at 1.25 s, past the end of animation 0 'Walk'");
}

TEST(DynamicBenchOptions, FramesGiveTheIssuesSweepUnlessOptionsSayOtherwise) {
  const BenchOptions d = parse_bench_options({"--scene", "walk.glb", "--frames", "2-8:3", "--fps", "30"});
  ASSERT_TRUE(d.frames.has_value());
  EXPECT_EQ(d.frames->frames(), (std::vector<int>{2, 5, 8}));
  EXPECT_EQ(d.fps, 30.0);
  EXPECT_EQ(d.methods, DynamicDefaults{}.methods);
  EXPECT_EQ(d.kinds, DynamicDefaults{}.kinds);
  EXPECT_EQ(d.sizes, DynamicDefaults{}.sizes);
  EXPECT_EQ(d.spp, 1);
  const BenchOptions o = parse_bench_options(
      {"--scene", "walk.glb", "--frames", "0-1", "--methods", "ours,embree-refit", "--sizes", "64", "--spp", "2"});
  EXPECT_EQ(o.methods, (std::vector<std::string>{"ours", "embree-refit"}));
  EXPECT_EQ(o.sizes, (std::vector<int>{64}));
  EXPECT_EQ(o.spp, 2);
  EXPECT_FALSE(parse_bench_options({}).frames.has_value());
}

}  // namespace
}  // namespace dacrt::bench
