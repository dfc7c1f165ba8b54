// Option parsing of dacrt-render, in process: defaults, every kind of bad argument and the sweep's rules.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cli/render_options.h"

namespace dacrt::cli {
namespace {

/// The message of the invalid_argument that parsing `args` throws; fails the test when nothing is thrown.
std::string parse_error(const std::vector<std::string>& args) {
  try {
    parse_render_options(args);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for arguments starting with " << (args.empty() ? "" : args[0]);
  return "";
}

TEST(RenderOptions, DefaultsAndEveryJobOption) {
  const RenderOptions o = parse_render_options(
      {"scene.glb", "--width", "640", "--height=360", "--spp", "8", "--bounces", "0", "--method", "afra", "--seed",
       "18446744073709551615", "--threads", "3", "--camera", "2", "--out", "a.EXR", "--stats", "s.json", "--preview",
       "p.png", "--reference", "r.exr", "--environment", "0.5,1,2", "--environment-map", "sky.hdr", "--aovs",
       "--force-all-effects", "--exposure", "-1.5", "--progress", "--bins", "8", "--leaf-rays", "4",
       "--leaf-triangles", "16", "--max-paths-per-wave", "1000"});
  EXPECT_EQ(o.scene, "scene.glb");
  EXPECT_EQ(o.settings.width, 640);
  EXPECT_EQ(o.settings.height, 360);
  EXPECT_EQ(o.settings.spp, 8);
  EXPECT_EQ(o.settings.bounces, 0);
  EXPECT_EQ(o.settings.method, "afra");
  EXPECT_EQ(o.settings.seed, 18446744073709551615ull);
  EXPECT_EQ(o.settings.threads, 3);
  EXPECT_EQ(o.settings.camera, 2);
  EXPECT_EQ(o.out_path, "a.EXR");
  EXPECT_EQ(o.stats_path, "s.json");
  EXPECT_EQ(o.preview_path, "p.png");
  EXPECT_EQ(o.reference_path, "r.exr");
  EXPECT_EQ(o.settings.environment.x, 0.5f);
  EXPECT_EQ(o.settings.environment.y, 1.f);
  EXPECT_EQ(o.settings.environment.z, 2.f);
  EXPECT_EQ(o.settings.environment_map, "sky.hdr");
  EXPECT_TRUE(o.settings.aovs);
  EXPECT_TRUE(o.settings.force_all_effects);
  EXPECT_EQ(o.preview_exposure, -1.5f);
  EXPECT_TRUE(o.progress);
  EXPECT_EQ(o.settings.dacrt.bin_count, 8);
  EXPECT_EQ(o.settings.dacrt.leaf_max_rays, 4);
  EXPECT_EQ(o.settings.dacrt.leaf_max_triangles, 16);
  EXPECT_EQ(o.settings.max_paths_per_wave, 1000u);
  EXPECT_FALSE(o.sweep.enabled);

  const RenderOptions d = parse_render_options({"--out", "x.exr"});
  EXPECT_EQ(d.scene, "");  // the built-in Cornell box
  EXPECT_EQ(d.settings.width, RenderSettings{}.width);
  EXPECT_EQ(d.settings.spp, RenderSettings{}.spp);
  EXPECT_EQ(d.settings.method, "ours");
  EXPECT_EQ(d.settings.camera, -1);
  // --threads 0, the default, means every logical CPU.
  const unsigned cpus = std::thread::hardware_concurrency();
  EXPECT_EQ(d.settings.threads, cpus == 0 ? 1 : int(cpus));
  EXPECT_EQ(parse_render_options({"--out", "x.exr", "--environment", "0.25"}).settings.environment.y, 0.25f);
}

TEST(RenderOptions, EveryBadArgumentNamesTheOption) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"--width", "0", "--out", "a.exr"}, "--width"},
      {{"--width", "abc", "--out", "a.exr"}, "--width"},
      {{"--height", "70000", "--out", "a.exr"}, "--height"},
      {{"--width", "16385", "--out", "a.exr"}, "--width"},
      {{"--bounces", "65", "--out", "a.exr"}, "--bounces"},
      {{"--max-paths-per-wave", "0", "--out", "a.exr"}, "--max-paths-per-wave"},
      {{"--spp", "-1", "--out", "a.exr"}, "--spp"},
      {{"--spp", "4x", "--out", "a.exr"}, "--spp"},
      {{"--bounces", "", "--out", "a.exr"}, "--bounces"},
      {{"--method", "bvh", "--out", "a.exr"}, "--method"},
      {{"--seed", "-3", "--out", "a.exr"}, "--seed"},
      {{"--seed", "99999999999999999999", "--out", "a.exr"}, "--seed"},
      {{"--threads", "5000", "--out", "a.exr"}, "--threads"},
      {{"--camera", "-2", "--out", "a.exr"}, "--camera"},
      {{"--environment", "1,2", "--out", "a.exr"}, "--environment"},
      {{"--environment", "1,-2,3", "--out", "a.exr"}, "--environment"},
      {{"--environment", "1,nan,3", "--out", "a.exr"}, "--environment"},
      {{"--environment", "1,,3", "--out", "a.exr"}, "--environment"},
      {{"--out", "a.png"}, "--out"},
      {{"--out", "a.exr", "--preview", "p.jpg"}, "--preview"},
      {{"--out", "a.exr", "--exposure", "inf"}, "--exposure"},
      {{"--out", "a.exr", "--bins", "1"}, "--bins"},
      {{"--out", "a.exr", "--leaf-triangles", "1"}, "--leaf-triangles"},
      {{"--out", "a.exr", "--bogus"}, "--bogus"},
      {{"--out", "a.exr", "--aovs=yes"}, "--aovs"},
      {{"--out"}, "--out"},
      {{"--out", "a.exr", "--spp", "4", "--spp", "8"}, "--spp"},
      {{"one.glb", "two.glb", "--out", "a.exr"}, "two.glb"},
      {{"--stats", "a.png", "--preview", "./a.png"}, "two different outputs"},
      {{"--out", "a.exr", "--spp-max", "8"}, "--spp-max"},
      {{"--out", "a.exr", "--methods", "afra"}, "--methods"},
      {{"--out", "a.exr", "--repeat", "3"}, "--repeat"},
      {{"--sweep", "--sweep-out", "t.csv", "--repeat", "0"}, "--repeat"},
      {{"--out", "a.exr", "--sweep-out", "t.csv"}, "--sweep-out"},
      {{"--sweep"}, "--sweep-out"},
      {{"--sweep", "--sweep-out", "t.txt"}, "--sweep-out"},
      {{"--sweep", "--sweep-out", "t.csv", "--methods", "afra,afra"}, "--methods"},
      {{"--sweep", "--sweep-out", "t.csv", "--methods", "afra,nope"}, "--methods"},
      {{"--sweep", "--sweep-out", "t.csv", "--spp-max", "16", "--reference-spp", "16"}, "--reference-spp"},
      {{"--sweep", "--sweep-out", "t.csv", "--reference", "r.exr", "--out", "a.exr"}, "--reference"},
  };
  for (const auto& [args, named] : cases) {
    const std::string message = parse_error(args);
    EXPECT_NE(message.find(named), std::string::npos) << "message '" << message << "' does not name " << named;
  }
  EXPECT_NE(parse_error({}).find("nothing to write"), std::string::npos);
}

TEST(RenderOptions, SweepDefaultsFollowTheJob) {
  const RenderOptions o =
      parse_render_options({"--sweep", "--spp", "8", "--bounces", "2", "--sweep-out", "t.csv", "--sweep-out",
                            "t.json"});
  ASSERT_TRUE(o.sweep.enabled);
  EXPECT_EQ(o.sweep.spp_max, 8);
  EXPECT_EQ(o.sweep.bounces_max, 2);
  EXPECT_EQ(o.sweep.reference_spp, 128);  // 16 x spp-max
  EXPECT_EQ(o.sweep.methods, (std::vector<std::string>{"afra", "ours", "embree"}));
  EXPECT_EQ(o.sweep.outputs, (std::vector<std::string>{"t.csv", "t.json"}));
  EXPECT_EQ(o.sweep.repeat, 1);
  // A reference file replaces the rendered reference, so its spp no longer has to exceed the series'.
  EXPECT_NO_THROW(parse_render_options({"--sweep", "--sweep-out", "t.csv", "--spp-max", "16", "--reference-spp",
                                        "16", "--reference", "r.exr"}));
}

TEST(RenderOptions, SweepSppSeriesDoublesUpToTheMaximum) {
  EXPECT_EQ(sweep_spp_series(1), (std::vector<int>{1}));
  EXPECT_EQ(sweep_spp_series(8), (std::vector<int>{1, 2, 4, 8}));
  EXPECT_EQ(sweep_spp_series(12), (std::vector<int>{1, 2, 4, 8, 12}));
}

TEST(RenderOptions, HelpNeedsNothingElse) {
  EXPECT_TRUE(parse_render_options({"--help"}).help);
  EXPECT_TRUE(parse_render_options({"-h"}).help);
  EXPECT_TRUE(parse_render_options({"--version"}).version);
  EXPECT_NE(render_usage().find("--sweep-out"), std::string::npos);
}

}  // namespace
}  // namespace dacrt::cli
