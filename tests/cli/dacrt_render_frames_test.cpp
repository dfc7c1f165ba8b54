// dacrt-render --frames on an animated glTF written here (a quad sliding along x, one unit per second): one
// EXR per frame named by its ####, each posed at frame / fps seconds and saying so in its header; ranges that
// are inverted, past the animation's end or for a scene without one are refused naming the problem.

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/cli_test_support.h"
#include "cli/exr_header.h"
#include "cli/render_options.h"
#include "image/image_io.h"

namespace dacrt::cli_testing {
namespace {

using scene_testing::GltfWriter;
using scene_testing::TempDir;

/// A unit quad facing +z whose node slides from x = 0 at t = 0 to x = 2 at t = 2 s, lit by a white sky.
std::string sliding_quad(const TempDir& dir) {
  GltfWriter w;
  const int positions = w.add_positions({{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}});
  const std::vector<uint16_t> indices = {0, 1, 2, 0, 2, 3};
  const int node = w.add_node({{"mesh", w.add_mesh(positions, w.add_indices(indices))}});
  w.set_scene({node});
  const std::vector<float> times = {0.f, 2.f}, xs = {0.f, 0.f, 0.f, 2.f, 0.f, 0.f};
  const int input = w.add_accessor(w.add_view(times.data(), 8), scene_testing::kFloat, 2, "SCALAR");
  const int output = w.add_accessor(w.add_view(xs.data(), 24), scene_testing::kFloat, 2, "VEC3");
  w.doc["animations"].push_back({{"name", "slide"},
                                 {"samplers", {{{"input", input}, {"output", output}}}},
                                 {"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", "translation"}}}}}}});
  return w.write_embedded(dir, "slide.gltf");
}

std::vector<std::string> frame_job(const std::string& scene, std::vector<std::string> more) {
  std::vector<std::string> args{scene, "--width", "24", "--height", "8", "--spp", "1", "--bounces", "1", "--threads",
                                "1", "--environment", "1", "--eye", "1,0,4", "--target", "1,0,0", "--fov", "40"};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

/// The mean x of the pixels the quad covers (alpha 1), in pixels.
double covered_centre_x(const ImageRGBA& image) {
  double sum = 0, n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y)[3] > 0.5f) sum += x, ++n;
  return n > 0 ? sum / n : -1.0;
}

TEST(DacrtRenderFrames, EachFrameIsPosedAtItsTimeAndNamedByItsNumber) {
  TempDir dir;
  const std::string scene = sliding_quad(dir);
  const CliRun run = run_cli(dir, frame_job(scene, {"--frames", "0-2", "--fps", "1", "--out", "f.###.exr",
                                                    "--stats", "f.###.json"}));
  ASSERT_EQ(run.exit_status, 0) << run.err;
  double previous = -1;
  for (int frame = 0; frame <= 2; ++frame) {
    const std::string name = "f.00" + std::to_string(frame) + ".exr";
    ASSERT_TRUE(std::filesystem::exists(dir.file(name))) << name;
    EXPECT_TRUE(std::filesystem::exists(dir.file("f.00" + std::to_string(frame) + ".json")));
    const ExrHeader header = read_exr_header(dir.file(name));
    EXPECT_EQ(header.int_value("dacrt/frame"), frame);
    EXPECT_FLOAT_EQ(header.float_value("dacrt/animationTime"), float(frame));
    EXPECT_EQ(header.string_value("dacrt/animation"), "0 'slide'");
    const double centre = covered_centre_x(read_image(dir.file(name)));
    EXPECT_GT(centre, previous) << "the quad slides right, frame " << frame;
    previous = centre;
  }
  EXPECT_NE(run.out.find("frame 2 (t = 2 s of animation 0 'slide')"), std::string::npos) << run.out;
}

TEST(DacrtRenderFrames, AGifPreviewWithoutHashesHoldsTheWholeSequence) {
  TempDir dir;
  const std::string scene = sliding_quad(dir);
  const CliRun run = run_cli(dir, frame_job(scene, {"--frames", "0-4:2", "--fps", "2", "--preview", "slide.gif",
                                                    "--out", "f.#.exr"}));
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_NE(run.out.find("wrote slide.gif (3 frames at 1 fps)"), std::string::npos) << run.out;
  // The grey quad (base colour 0.8) slides right across the white sky from one GIF frame to the next.
  std::unique_ptr<OIIO::ImageInput> gif = OIIO::ImageInput::open(dir.file("slide.gif"));
  ASSERT_TRUE(gif) << OIIO::geterror();
  int frames = 0;
  double previous = -1;
  for (; gif->seek_subimage(frames, 0); ++frames) {
    const OIIO::ImageSpec& spec = gif->spec();
    ASSERT_EQ(spec.width, 24);
    ASSERT_EQ(spec.height, 8);
    std::vector<uint8_t> rgba(size_t(spec.width) * size_t(spec.height) * 4);
    ASSERT_TRUE(gif->read_image(frames, 0, 0, 4, OIIO::TypeUInt8, rgba.data())) << gif->geterror();
    double sum = 0, n = 0;
    for (int p = 0; p < spec.width * spec.height; ++p)
      if (rgba[4 * size_t(p)] < 245) sum += p % spec.width, ++n;
    ASSERT_GT(n, 0) << "GIF frame " << frames << " shows no quad";
    EXPECT_GT(sum / n, previous) << "GIF frame " << frames;
    previous = sum / n;
  }
  EXPECT_EQ(frames, 3);
  EXPECT_TRUE(std::filesystem::exists(dir.file("f.2.exr")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("f.4.exr")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("slide.png")));
}

TEST(DacrtRenderFrames, ResumeSkipsTheFramesThisJobFinishedAndRedoesTheRest) {
  TempDir dir;
  const std::string scene = sliding_quad(dir);
  const std::vector<std::string> job = frame_job(scene, {"--frames", "0-2", "--fps", "1", "--out", "f.#.exr", "--resume"});
  ASSERT_EQ(run_cli(dir, job).exit_status, 0);
  // As after an interruption during frame 1: frames 0 and 2 are there, 1 is not.
  std::filesystem::remove(dir.file("f.1.exr"));
  const auto written_at = [&](int frame) { return std::filesystem::last_write_time(dir.file("f." + std::to_string(frame) + ".exr")); };
  const auto frame0 = written_at(0), frame2 = written_at(2);
  const CliRun resumed = run_cli(dir, job);
  ASSERT_EQ(resumed.exit_status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("frame 0: done already (f.0.exr), skipped"), std::string::npos) << resumed.out;
  EXPECT_NE(resumed.out.find("frame 1 (t = 1 s"), std::string::npos) << resumed.out;
  EXPECT_NE(resumed.out.find("frame 2: done already"), std::string::npos) << resumed.out;
  EXPECT_EQ(written_at(0), frame0);
  EXPECT_EQ(written_at(2), frame2);
  EXPECT_EQ(read_exr_header(dir.file("f.1.exr")).int_value("dacrt/frame"), 1);
  // Another job (another seed) over the same files: nothing of the first one counts as done.
  std::vector<std::string> other = job;
  other.insert(other.end(), {"--seed", "9"});
  const CliRun redone = run_cli(dir, other);
  ASSERT_EQ(redone.exit_status, 0) << redone.err;
  EXPECT_EQ(redone.out.find("done already"), std::string::npos) << redone.out;
}

TEST(DacrtRenderFrames, AFramingFrameGivesPartsOfOneSequenceTheCameraOfTheWhole) {
  TempDir dir;
  const std::string scene = sliding_quad(dir);
  // No --eye: the camera is framed on the scene. Frame 2 rendered alone, framed on frame 0 as the whole range
  // 0-2 is, must be the whole range's frame 2; framed on itself, the quad sits where frame 0 shows it.
  const std::vector<std::string> common = {scene, "--width", "24", "--height", "8", "--spp", "1", "--bounces", "1",
                                           "--threads", "1", "--environment", "1", "--fps", "1"};
  const auto render = [&](std::vector<std::string> more) {
    std::vector<std::string> args = common;
    args.insert(args.end(), more.begin(), more.end());
    const CliRun run = run_cli(dir, args);
    EXPECT_EQ(run.exit_status, 0) << run.err;
  };
  render({"--frames", "0-2", "--out", "whole.#.exr"});
  render({"--frames", "2-2", "--framing-frame", "0", "--out", "part.exr"});
  render({"--frames", "2-2", "--out", "alone.exr"});
  const ImageRGBA whole = read_image(dir.file("whole.2.exr")), part = read_image(dir.file("part.exr")),
                  alone = read_image(dir.file("alone.exr"));
  EXPECT_EQ(whole.pixels, part.pixels);
  const double start = covered_centre_x(read_image(dir.file("whole.0.exr")));
  EXPECT_GT(covered_centre_x(whole), start + 1) << "the quad slides right in the framed sequence";
  EXPECT_NEAR(covered_centre_x(alone), start, 0.5) << "a frame framed on itself keeps the quad in place";
}

TEST(DacrtRenderFrames, BadRangesAreRefusedNamingTheProblem) {
  TempDir dir;
  const std::string scene = sliding_quad(dir);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--frames", "3-1", "--out", "f.#.exr"}, "--frames: 3-1 is inverted"},
      {{"--frames", "0-49", "--out", "f.#.exr"}, "--frames: frame 49 is at 2.042 s, past the end of animation 0 'slide'"},
      {{"--frames", "0-1", "--out", "f.exr"}, "--out: 'f.exr' has no #### for the frame number"},
      {{"--frames", "0-2:0", "--out", "f.#.exr"}, "--frames: the step must be at least 1"},
      {{"--frames", "a-b", "--out", "f.#.exr"}, "--frames: expected A-B or A-B:STEP"},
      {{"--frames", "0-1", "--animation", "run", "--out", "f.#.exr"}, "no animation 'run' (the file has 0 'slide')"},
      {{"--fps", "30", "--out", "f.exr"}, "--fps needs --frames"},
      {{"--resume", "--out", "f.exr"}, "--resume needs --frames"},
      {{"--framing-frame", "1", "--out", "f.exr"}, "--framing-frame needs --frames"},
      {{"--frames", "0-1", "--resume", "--stats", "f.#.json"}, "--resume needs --out"},
      {{"--frames", "0-1", "--preview", "f.jpg"}, "--preview: 'f.jpg' must end in .png or .gif"},
      {{"--frames", "0-1", "--fps", "400", "--preview", "f.gif"}, "--preview: a GIF shows at most 100 frames per second"},
  };
  for (const auto& [more, message] : cases) {
    const CliRun run = run_cli(dir, frame_job(scene, more));
    EXPECT_NE(run.exit_status, 0) << message;
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
  }
  const CliRun builtin = run_cli(dir, {"--frames", "0-1", "--out", "f.#.exr"});
  EXPECT_EQ(builtin.exit_status, 2);
  EXPECT_NE(builtin.err.find("the built-in scene 'cornell' has no animation"), std::string::npos) << builtin.err;
}

TEST(FramePath, ReplacesTheFirstRunOfHashesByTheZeroPaddedFrame) {
  EXPECT_EQ(cli::frame_path("frame.####.exr", 12), "frame.0012.exr");
  EXPECT_EQ(cli::frame_path("a#.png", 7), "a7.png");
  EXPECT_EQ(cli::frame_path("x##", 123), "x123");
  EXPECT_EQ(cli::frame_path("plain.exr", 3), "plain.exr");
  EXPECT_EQ(cli::frame_path("", 3), "");
}

}  // namespace
}  // namespace dacrt::cli_testing
