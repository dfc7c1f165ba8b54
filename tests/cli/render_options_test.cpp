// Option parsing of dacrt-render, in process: defaults, every kind of bad argument and the sweep's rules.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cli/render_options.h"
#include "render/job_limits.h"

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
  // Without --environment, a scene with no light of its own is lit by the white sky (auto); an explicit value
  // or an environment map turns that off.
  EXPECT_TRUE(d.settings.environment_auto);
  EXPECT_TRUE(parse_render_options({"--out", "x.exr", "--environment", "auto"}).settings.environment_auto);
  EXPECT_FALSE(parse_render_options({"--out", "x.exr", "--environment", "0"}).settings.environment_auto);
  EXPECT_FALSE(parse_render_options({"--out", "x.exr", "--environment-map", "sky.hdr"}).settings.environment_auto);
  EXPECT_EQ(d.preview_view, ViewTransform::standard);
  EXPECT_EQ(parse_render_options({"--out", "x.exr", "--view", "filmic"}).preview_view, ViewTransform::filmic);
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
      {{"--out", "a.exr", "--view", "aces"}, "--view"},
      {{"--environment", "automatic", "--out", "a.exr"}, "--environment"},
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

/// What --help says about `option`: from its name (followed by a space, as the option column prints it) to the
/// next option or the end of its group.
std::string help_line(const std::string& option) {
  const std::string help = render_usage();
  const size_t at = help.find("\n  " + option + " ");
  if (at == std::string::npos) return "";
  const size_t end = std::min(help.find("\n  -", at + 1), help.find("\n\n", at + 1));
  return help.substr(at + 1, end == std::string::npos ? std::string::npos : end - at - 1);
}

TEST(RenderOptions, HelpListsTheTrueDefaults) {
  const RenderSettings d;
  const std::vector<std::pair<std::string, std::string>> defaults{
      {"--width", std::to_string(d.width)},     {"--height", std::to_string(d.height)},
      {"--spp", std::to_string(d.spp)},         {"--bounces", std::to_string(d.bounces)},
      {"--method", d.method},                   {"--seed", std::to_string(d.seed)},
      {"--threads", "0"},                       {"--camera", std::to_string(d.camera)},
      {"--bins", std::to_string(d.dacrt.bin_count)}, {"--leaf-rays", std::to_string(d.dacrt.leaf_max_rays)},
      {"--fov", "45"},                          {"--repeat", "1"}};
  for (const auto& [option, value] : defaults) {
    const std::string line = help_line(option);
    EXPECT_NE(line.find("(default: " + value + ")"), std::string::npos) << option << ": '" << line << "'";
  }
  // And the ranges the parser enforces.
  EXPECT_NE(help_line("--width").find("[1, 16384]"), std::string::npos) << help_line("--width");
  EXPECT_NE(help_line("--bounces").find("[0, 64]"), std::string::npos) << help_line("--bounces");
}

TEST(RenderOptions, ARepeatedOptionIsNamed) {
  EXPECT_NE(parse_error({"--out", "a.exr", "--spp", "4", "--spp", "8"}).find("--spp is given twice"),
            std::string::npos);
  EXPECT_NE(parse_error({"--out", "a.exr", "--width", "x"}).find("[1, 16384]"), std::string::npos)
      << "a value that is not a number is told the range too";
}

TEST(RenderOptions, EverythingAfterADoubleDashIsTheScene) {
  EXPECT_EQ(parse_render_options({"--out", "a.exr", "--", "--odd name.glb"}).scene, "--odd name.glb");
  EXPECT_NE(parse_error({"--out", "a.exr", "--", "a.glb", "--spp"}).find("only one SCENE"), std::string::npos);
}

TEST(RenderOptions, FreeCameraFillsThePose) {
  const RenderOptions o = parse_render_options(
      {"--eye", "1,2.5,-3", "--target", "0,0.5,0", "--fov", "30", "--out", "a.exr"});
  ASSERT_TRUE(o.settings.camera_pose.has_value());
  const CameraPose& p = *o.settings.camera_pose;
  EXPECT_EQ(p.eye.x, 1.f);
  EXPECT_EQ(p.eye.y, 2.5f);
  EXPECT_EQ(p.eye.z, -3.f);
  EXPECT_EQ(p.target.y, 0.5f);
  EXPECT_EQ(p.up.y, 1.f) << "--up defaults to +y";
  EXPECT_EQ(p.up.x, 0.f);
  EXPECT_EQ(p.vertical_fov_degrees, 30.f);
  EXPECT_EQ(o.settings.camera, -1);
  const RenderOptions up = parse_render_options(
      {"--eye", "0,0,5", "--target", "0,0,0", "--up", "1,0,0", "--out", "a.exr"});
  EXPECT_EQ(up.settings.camera_pose->up.x, 1.f);
  EXPECT_EQ(up.settings.camera_pose->vertical_fov_degrees, CameraPose{}.vertical_fov_degrees);
  EXPECT_FALSE(parse_render_options({"--out", "a.exr"}).settings.camera_pose.has_value());
}

TEST(RenderOptions, PrintedCameraOptionsReadBackAsTheSamePose) {
  CameraPose pose;
  pose.eye = {0.1f, -2.3456789f, 1e-7f};
  pose.target = {3.f, 1.f / 3.f, -7.25f};
  pose.up = {0.f, 0.f, 1.f};
  pose.vertical_fov_degrees = 37.123456f;
  std::vector<std::string> args;
  std::string word;
  for (const char c : camera_as_options(pose) + " ") {
    if (c != ' ') {
      word += c;
    } else if (!word.empty()) {
      args.push_back(word);
      word.clear();
    }
  }
  args.insert(args.end(), {"--out", "a.exr"});
  const CameraPose back = *parse_render_options(args).settings.camera_pose;
  EXPECT_EQ(back.eye.x, pose.eye.x);
  EXPECT_EQ(back.eye.y, pose.eye.y);
  EXPECT_EQ(back.eye.z, pose.eye.z);
  EXPECT_EQ(back.target.y, pose.target.y);
  EXPECT_EQ(back.target.z, pose.target.z);
  EXPECT_EQ(back.up.z, pose.up.z);
  EXPECT_EQ(back.vertical_fov_degrees, pose.vertical_fov_degrees);
}

TEST(RenderOptions, BadCamerasAreNamed) {
  const std::vector<std::string> look{"--eye", "0,0,5", "--target", "0,0,0", "--out", "a.exr"};
  const auto with = [&look](std::vector<std::string> more) {
    std::vector<std::string> args = look;
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"--eye", "1,2", "--target", "0,0,0", "--out", "a.exr"}, "--eye: expected X,Y,Z"},
      {{"--eye", "1,inf,3", "--target", "0,0,0", "--out", "a.exr"}, "--eye"},
      {{"--eye", "1,2,3", "--target", "0,x,0", "--out", "a.exr"}, "--target"},
      {{"--eye", "1,2,3", "--target", "1,2,3", "--out", "a.exr"}, "--target: must differ from --eye"},
      {{"--eye", "0,0,0", "--target", "0,1,0", "--out", "a.exr"}, "--up: must not be parallel"},
      {with({"--up", "0,0,0"}), "--up: must not be zero"},
      {with({"--fov", "180"}), "--fov"},
      {with({"--fov", "0"}), "--fov"},
      {with({"--fov", "nan"}), "--fov"},
      {with({"--fov", "179.99999999"}), "--fov"},  // 180 as the camera's float
      {with({"--camera", "0"}), "--camera"},
      {{"--eye", "1,2,3", "--out", "a.exr"}, "--eye needs --target"},
      {{"--target", "1,2,3", "--out", "a.exr"}, "--target needs --eye"},
      {{"--up", "1,0,0", "--out", "a.exr"}, "--up needs --eye and --target"},
      {{"--fov", "30", "--out", "a.exr"}, "--fov needs --eye and --target"},
  };
  for (const auto& [args, named] : cases) {
    const std::string message = parse_error(args);
    EXPECT_NE(message.find(named), std::string::npos) << "message '" << message << "' does not say " << named;
  }
}

TEST(RenderOptions, JobsAboveTheServersLimitsNeedAnOptionThatRaisesThem) {
  const JobLimits limits = kDefaultJobLimits;
  const std::string side = std::to_string(limits.max_image_side + 1);
  const std::string wide = parse_error({"--width", side, "--out", "a.exr"});
  EXPECT_NE(wide.find("--width"), std::string::npos) << wide;
  EXPECT_NE(wide.find(std::to_string(limits.max_image_side)), std::string::npos) << wide;
  EXPECT_NE(wide.find("--allow-large"), std::string::npos) << wide;
  EXPECT_NE(parse_error({"--height", side, "--out", "a.exr"}).find("--height"), std::string::npos);
  const std::string deep = parse_error({"--bounces", std::to_string(limits.max_bounces + 1), "--out", "a.exr"});
  EXPECT_NE(deep.find("--bounces"), std::string::npos) << deep;

  // 4096^2 x 16 is exactly 2^28, the limit; one spp more is over it.
  EXPECT_NO_THROW(parse_render_options({"--width", "4096", "--height", "4096", "--spp", "16", "--out", "a.exr"}));
  const std::vector<std::string> big{"--width", "4096", "--height", "4096", "--spp", "17", "--out", "a.exr"};
  const std::string many = parse_error(big);
  EXPECT_NE(many.find("--spp"), std::string::npos) << many;
  EXPECT_NE(many.find(std::to_string(limits.max_pixel_samples)), std::string::npos) << many;
  EXPECT_NE(many.find("--max-samples"), std::string::npos) << many;
  // The job: 16384^2 x 65536 = 1.8e13 samples.
  EXPECT_NE(parse_error({"--width", "16384", "--height", "16384", "--spp", "65536", "--out", "a.exr"})
                .find("--allow-large"),
            std::string::npos);

  const auto plus = [](std::vector<std::string> args, std::vector<std::string> more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  EXPECT_EQ(parse_render_options(plus(big, {"--max-samples", "300000000"})).max_samples, 300000000u);
  EXPECT_NE(parse_error(plus(big, {"--max-samples", "1000"})).find("--max-samples"), std::string::npos);
  EXPECT_NE(parse_error({"--max-samples", "1000", "--out", "a.exr"}).find("(--max-samples)"), std::string::npos)
      << "a lower --max-samples is a limit too";
  const RenderOptions large = parse_render_options(
      {"--width", "16384", "--height", "16384", "--spp", "65536", "--bounces", "64", "--allow-large", "--out", "a.exr"});
  EXPECT_TRUE(large.allow_large);
  EXPECT_EQ(large.settings.bounces, 64);
  EXPECT_NE(parse_error(plus(big, {"--allow-large", "--max-samples", "5"})).find("--max-samples"), std::string::npos);

  // A sweep is checked at its reference: 16 x --spp-max samples per pixel.
  const std::vector<std::string> sweep{"--sweep", "--sweep-out", "t.csv", "--width", "4096", "--height", "4096"};
  EXPECT_NO_THROW(parse_render_options(plus(sweep, {"--spp", "1"})));
  EXPECT_NE(parse_error(plus(sweep, {"--spp", "2"})).find("--reference-spp"), std::string::npos);
}

TEST(RenderOptions, HelpNeedsNothingElse) {
  EXPECT_TRUE(parse_render_options({"--help"}).help);
  EXPECT_TRUE(parse_render_options({"-h"}).help);
  EXPECT_TRUE(parse_render_options({"--version"}).version);
  EXPECT_NE(render_usage().find("--sweep-out"), std::string::npos);
}

}  // namespace
}  // namespace dacrt::cli
