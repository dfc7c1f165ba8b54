// The built dacrt-render, run as a user runs it, on the default scene (the Cornell box) at 32x32: the files it
// writes (EXR metadata and channels read by an independent header parser, PNG, statistics with every field the
// README documents), the error against a reference, determinism across threads and DACRT methods, bad
// arguments, progress output and a tiny sweep.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_test_support.h"
#include "cli/exr_header.h"
#include "image/image_io.h"
#include "render/job_limits.h"
#include "render/renderer.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_render_scene_loader.h"

namespace dacrt::cli_testing {
namespace {

using scene_testing::TempDir;

TEST(DacrtRenderCli, WritesExrWithMetadataAndAovChannels) {
  TempDir dir;
  const CliRun run = run_cli(dir, small_job({"--out", "a.exr", "--aovs", "--preview", "a.png", "--stats", "a.json"}));
  ASSERT_EQ(run.exit_status, 0) << run.err;
  EXPECT_NE(run.out.find("ours"), std::string::npos) << run.out;

  const ExrHeader header = read_exr_header(dir.file("a.exr"));
  const std::set<std::string> channels(header.channels.begin(), header.channels.end());
  for (const char* c : {"R", "G", "B", "A", "albedo.R", "albedo.G", "albedo.B", "N.X", "N.Y", "N.Z", "Z"}) {
    EXPECT_TRUE(channels.count(c)) << "missing channel " << c;
  }
  EXPECT_EQ(channels.size(), 11u);
  for (const int type : header.channel_types) EXPECT_EQ(type, 2) << "channels are 32-bit float";

  ASSERT_TRUE(header.has("dacrt/method") && header.has("dacrt/spp") && header.has("dacrt/bounces") &&
              header.has("dacrt/seed") && header.has("dacrt/sceneHash") && header.has("dacrt/renderTimeSeconds") &&
              header.has("dacrt/version"));
  EXPECT_EQ(header.attributes.at("dacrt/method").type, "string");
  EXPECT_EQ(header.string_value("dacrt/method"), "ours");
  EXPECT_EQ(header.attributes.at("dacrt/spp").type, "int");
  EXPECT_EQ(header.int_value("dacrt/spp"), 4);
  EXPECT_EQ(header.int_value("dacrt/bounces"), 3);
  EXPECT_EQ(header.string_value("dacrt/seed"), "7");
  EXPECT_EQ(header.string_value("dacrt/version"), DACRT_PROJECT_VERSION);
  const std::string hash = header.string_value("dacrt/sceneHash");
  EXPECT_EQ(hash.rfind("sha256:", 0), 0u) << hash;
  EXPECT_EQ(hash.size(), 7u + 64u);
  EXPECT_EQ(header.attributes.at("dacrt/renderTimeSeconds").type, "float");
  const float seconds = header.float_value("dacrt/renderTimeSeconds");
  EXPECT_TRUE(std::isfinite(seconds) && seconds > 0.f) << seconds;
  // The statistics' total time is the same render time.
  const nlohmann::json stats = read_json(dir.file("a.json"));
  EXPECT_NEAR(seconds, stats["totals"]["total_ms"].get<double>() / 1000.0, 1e-6 + 1e-6 * seconds);

  // What the image library reads back agrees with the header parser.
  const ImageMetadata metadata = read_image_metadata(dir.file("a.exr"));
  bool method_found = false;
  for (const auto& [name, value] : metadata.strings) method_found |= name == "dacrt/method" && value == "ours";
  EXPECT_TRUE(method_found);
  const ImageRGBA image = read_image(dir.file("a.exr"));
  EXPECT_EQ(image.width, 32);
  EXPECT_EQ(image.height, 32);
  EXPECT_EQ(count_nonfinite_pixels(image), 0u);
  double sum = 0;
  for (const float v : image.pixels) sum += v;
  EXPECT_GT(sum, 0.0) << "the lit Cornell box renders black";
  const ImageRGBA preview = read_image(dir.file("a.png"));
  EXPECT_EQ(preview.width, 32);
  EXPECT_EQ(preview.height, 32);

  // Without --aovs only the colour channels are written.
  ASSERT_EQ(run_cli(dir, small_job({"--out", "b.exr"})).exit_status, 0);
  const ExrHeader plain = read_exr_header(dir.file("b.exr"));
  EXPECT_EQ(std::set<std::string>(plain.channels.begin(), plain.channels.end()),
            (std::set<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(plain.string_value("dacrt/sceneHash"), hash) << "the built-in scene's hash is not stable";
}

/// The field paths the README's "dacrt-render statistics" section documents: the first backticked word of every
/// table row of that section ("bounces[].bounce" for a field of the objects in an array). Rows marked
/// "(trace-call counters" stand for an object holding every counter of the section's second table, whose rows
/// start with a dot ("`.rays`").
std::set<std::string> documented_statistics_fields() {
  std::istringstream readme(read_text(std::string(DACRT_SOURCE_DIR) + "/README.md"));
  std::set<std::string> fields;
  std::vector<std::string> counter_objects, counters;
  std::string line;
  int section_level = 0;
  while (std::getline(readme, line)) {
    if (line.starts_with("#")) {
      const int level = int(line.find_first_not_of('#'));
      if (section_level > 0 && level <= section_level) break;
      if (line.find("dacrt-render statistics") != std::string::npos) section_level = level;
      continue;
    }
    if (section_level == 0 || !line.starts_with("| `")) continue;
    const size_t end = line.find('`', 3);
    if (end == std::string::npos) continue;
    const std::string field = line.substr(3, end - 3);
    if (field.starts_with(".")) {
      counters.push_back(field);
    } else if (line.find("(trace-call counters") != std::string::npos) {
      counter_objects.push_back(field);
    } else {
      fields.insert(field);
    }
  }
  for (const std::string& object : counter_objects) {
    for (const std::string& counter : counters) fields.insert(object + counter);
  }
  return fields;
}

/// Every leaf of a JSON document as a path; the elements of arrays of objects share the path "name[]".
void leaf_paths(const nlohmann::json& j, const std::string& path, std::set<std::string>& out) {
  if (j.is_object() && !j.empty()) {
    for (const auto& [key, value] : j.items()) leaf_paths(value, path.empty() ? key : path + "." + key, out);
  } else if (j.is_array() && !j.empty() && j[0].is_object()) {
    for (const nlohmann::json& element : j) leaf_paths(element, path + "[]", out);
  } else {
    out.insert(path);
  }
}

TEST(DacrtRenderCli, StatisticsHaveEveryDocumentedFieldAndNoOther) {
  TempDir dir;
  ASSERT_EQ(run_cli(dir, with_value(small_job({"--out", "ref.exr"}), "--seed", "8")).exit_status, 0);
  const CliRun run = run_cli(dir, small_job({"--stats", "s.json", "--reference", "ref.exr"}));
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const nlohmann::json stats = read_json(dir.file("s.json"));

  const std::set<std::string> documented = documented_statistics_fields();
  ASSERT_GT(documented.size(), 40u) << "README section 'dacrt-render statistics' not found or too short";
  std::set<std::string> present;
  leaf_paths(stats, "", present);
  for (const std::string& field : present) EXPECT_TRUE(documented.count(field)) << "undocumented field " << field;
  for (const std::string& field : documented) {
    bool found = present.count(field) > 0;
    for (const std::string& p : present) found |= p.starts_with(field + ".") || p.starts_with(field + "[]");
    EXPECT_TRUE(found) << "documented field missing from the JSON: " << field;
  }

  // The values mean what they say.
  EXPECT_EQ(stats["format"], "dacrt-render-statistics");
  EXPECT_EQ(stats["job"]["width"], 32);
  EXPECT_EQ(stats["job"]["spp"], 4);
  EXPECT_EQ(stats["job"]["bounces"], 3);
  EXPECT_EQ(stats["job"]["seed"], 7);
  EXPECT_EQ(stats["job"]["threads"], 2);
  EXPECT_EQ(stats["job"]["method"], "ours");
  EXPECT_EQ(stats["dacrt"]["skip_filtering"], true);
  EXPECT_EQ(stats["dacrt"]["bin_count"], 16);
  EXPECT_GT(stats["scene"]["triangles"].get<int>(), 0);
  EXPECT_GT(stats["scene"]["emissive_triangles"].get<int>() + stats["scene"]["lights"].get<int>(), 0);
  EXPECT_EQ(stats["totals"]["nonfinite_pixels"], 0);
  EXPECT_EQ(stats["totals"]["nonfinite_contributions"], 0);
  EXPECT_EQ(stats["totals"]["refraction_rays"], 0) << "the Cornell box is opaque";
  EXPECT_GE(stats["totals"]["waves"].get<int>(), 1);
  EXPECT_EQ(stats["totals"]["primary_rays"], 32 * 32 * 4);
  EXPECT_EQ(stats["bounces"][0]["primary_rays"], 32 * 32 * 4);
  uint64_t rays = 0, skipped = 0;
  for (const nlohmann::json& b : stats["bounces"]) {
    rays += b["rays"].get<uint64_t>();
    skipped += b["skipped_filterings"].get<uint64_t>();
    EXPECT_EQ(b["skipped_filterings"].get<uint64_t>(),
              b["closest"]["skipped_filterings"].get<uint64_t>() + b["shadow"]["skipped_filterings"].get<uint64_t>());
  }
  EXPECT_EQ(stats["totals"]["rays"].get<uint64_t>(), rays);
  EXPECT_EQ(stats["totals"]["skipped_filterings"].get<uint64_t>(), skipped);
  EXPECT_GT(stats["totals"]["peak_rss_bytes"].get<uint64_t>(), 0u);
  EXPECT_GT(stats["reference"]["rmse"].get<double>(), 0.0) << "seeds 7 and 8 gave the same image";
  EXPECT_TRUE(stats["reference"]["psnr_db"].is_number());

  // Embree takes no DACRT options.
  ASSERT_EQ(run_cli(dir, small_job({"--stats", "e.json", "--method", "embree"})).exit_status, 0);
  EXPECT_TRUE(read_json(dir.file("e.json"))["dacrt"].is_null());
}

TEST(DacrtRenderCli, ReferenceAgainstItselfIsExact) {
  TempDir dir;
  ASSERT_EQ(run_cli(dir, small_job({"--out", "a.exr"})).exit_status, 0);
  // The same job again: the same image bit for bit, so every error is 0 and the PSNR infinite (null in JSON).
  const CliRun run = run_cli(dir, small_job({"--stats", "s.json", "--reference", "a.exr"}));
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const nlohmann::json reference = read_json(dir.file("s.json"))["reference"];
  EXPECT_EQ(reference["rmse"].get<double>(), 0.0);
  EXPECT_EQ(reference["relative_mse"].get<double>(), 0.0);
  EXPECT_TRUE(reference["psnr_db"].is_null()) << reference.dump();
}

TEST(DacrtRenderCli, SameImageForAnyThreadCountWaveSizeAndForAfraAndOurs) {
  TempDir dir;
  ASSERT_EQ(run_cli(dir, small_job({"--out", "t2.exr"})).exit_status, 0);
  ASSERT_EQ(run_cli(dir, with_value(small_job({"--out", "t1.exr"}), "--threads", "1")).exit_status, 0);
  ASSERT_EQ(run_cli(dir, small_job({"--out", "afra.exr", "--method", "afra"})).exit_status, 0);
  // Paths in waves of 1000 instead of all 4096 at once: the same image (random numbers are keyed per path).
  ASSERT_EQ(run_cli(dir, small_job({"--out", "waves.exr", "--max-paths-per-wave", "1000"})).exit_status, 0);
  const ImageRGBA reference = read_image(dir.file("t2.exr"));
  EXPECT_EQ(read_image(dir.file("t1.exr")).pixels, reference.pixels);
  EXPECT_EQ(read_image(dir.file("afra.exr")).pixels, reference.pixels);
  EXPECT_EQ(read_image(dir.file("waves.exr")).pixels, reference.pixels);
}

TEST(DacrtRenderCli, BadArgumentsExitNonZeroNamingTheArgument) {
  TempDir dir;
  ASSERT_EQ(run_cli(dir, {"--width", "16", "--height", "16", "--spp", "1", "--out", "small.exr"}).exit_status, 0);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"--spp", "0", "--out", "x.exr"}, "--spp"},
      {{"--width", "0", "--out", "x.exr"}, "--width"},
      {{"--method", "bvh", "--out", "x.exr"}, "--method"},
      {{"--frobnicate", "--out", "x.exr"}, "--frobnicate"},
      {{"--out", "x.jpg"}, "--out"},
      {{"--out", "no/such/folder/x.exr"}, "--out"},
      {{"--out", "x.exr", "--reference", "missing.exr"}, "--reference"},
      {small_job({"--out", "x.exr", "--reference", "small.exr"}), "--reference"},  // 16x16 against 32x32
      {{"--out", "x.exr", "--environment-map", "missing.hdr"}, "--environment-map"},
      {{"missing.glb", "--out", "x.exr"}, "missing.glb"},
      {{"no-such-scene", "--out", "x.exr"}, "no-such-scene"},
      {{"--sweep", "--methods", "afra", "--sweep-out", "t.txt"}, "--sweep-out"},
      {{}, "--out"},
  };
  for (const auto& [args, named] : cases) {
    const CliRun run = run_cli(dir, args);
    std::string joined;
    for (const std::string& a : args) joined += a + " ";
    EXPECT_NE(run.exit_status, 0) << joined;
    EXPECT_NE(run.exit_status, -1) << joined << ": crashed";
    EXPECT_NE(run.err.find(named), std::string::npos)
        << joined << ": stderr '" << run.err << "' does not name " << named;
    EXPECT_FALSE(std::filesystem::exists(dir.file("x.exr"))) << joined << ": wrote an output anyway";
  }
  // A bad argument is reported as such (status 2), a bad scene file as an error (status 1).
  EXPECT_EQ(run_cli(dir, {"--spp", "zero", "--out", "x.exr"}).exit_status, 2);
  scene_testing::write_text(dir.file("broken.glb"), "not a glb");
  const CliRun broken = run_cli(dir, {"broken.glb", "--out", "x.exr"});
  EXPECT_EQ(broken.exit_status, 1);
  EXPECT_NE(broken.err.find("broken.glb"), std::string::npos) << broken.err;
}

TEST(DacrtRenderCli, HelpAndVersion) {
  TempDir dir;
  const CliRun help = run_cli(dir, {"--help"});
  EXPECT_EQ(help.exit_status, 0);
  EXPECT_NE(help.out.find("usage: dacrt-render"), std::string::npos);
  const CliRun version = run_cli(dir, {"--version"});
  EXPECT_EQ(version.exit_status, 0);
  EXPECT_EQ(version.out, std::string("dacrt-render ") + DACRT_PROJECT_VERSION + "\n");
}

TEST(DacrtRenderCli, ProgressOnlyOnRequestWhenNotATerminalButAlwaysAFinalLine) {
  TempDir dir;
  const CliRun quiet = run_cli(dir, small_job({"--out", "a.exr"}));
  ASSERT_EQ(quiet.exit_status, 0);
  // stderr is a file here: no bar, one final line.
  EXPECT_EQ(std::count(quiet.err.begin(), quiet.err.end(), '\n'), 1) << quiet.err;
  EXPECT_NE(quiet.err.find("rendered"), std::string::npos) << quiet.err;
  EXPECT_EQ(quiet.err.find('\r'), std::string::npos);
  const CliRun verbose = run_cli(dir, small_job({"--out", "b.exr", "--progress"}));
  ASSERT_EQ(verbose.exit_status, 0);
  EXPECT_GT(std::count(verbose.err.begin(), verbose.err.end(), '\n'), 2) << verbose.err;
  EXPECT_NE(verbose.err.find("bounce"), std::string::npos) << verbose.err;
  EXPECT_EQ(verbose.err.find('\r'), std::string::npos) << "carriage returns in a log file";
}

/// One quad facing the camera, with the default material: no light, nothing emissive.
std::string unlit_quad(const TempDir& dir) {
  scene_testing::GltfWriter w;
  const std::vector<Vec3f> quad = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  const std::vector<uint16_t> indices = {0, 1, 2, 0, 2, 3};
  const int mesh = w.add_mesh(w.add_positions(quad), w.add_indices(indices));
  w.set_scene({w.add_node({{"mesh", mesh}})});
  return w.write_embedded(dir, "unlit.gltf");
}

TEST(DacrtRenderCli, UnlitScenesAreLitByTheAutoSkyByDefaultAndWarnWhenBlack) {
  TempDir dir;
  const std::string scene = unlit_quad(dir);
  std::vector<std::string> dark = small_job({"--out", "dark.exr", "--preview", "dark.png", "--environment", "0"});
  dark.insert(dark.begin(), scene);
  const CliRun black = run_cli(dir, dark);
  ASSERT_EQ(black.exit_status, 0) << black.err;
  EXPECT_NE(black.err.find("warning: nothing in the scene emits light and the environment is black"),
            std::string::npos) << black.err;
  float brightest = 0.f;
  const ImageRGBA dark_image = read_image(dir.file("dark.exr"));
  for (size_t i = 0; i < dark_image.pixels.size(); i += 4) brightest = std::max(brightest, dark_image.pixels[i]);
  EXPECT_EQ(brightest, 0.f);

  // The default (no --environment) is auto: a glTF model without lights is shown under the white sky.
  std::vector<std::string> sky = small_job({"--out", "sky.exr", "--preview", "sky.png", "--stats", "sky.json"});
  sky.insert(sky.begin(), scene);
  const CliRun lit = run_cli(dir, sky);
  ASSERT_EQ(lit.exit_status, 0) << lit.err;
  EXPECT_NE(lit.err.find("warning: nothing in the scene emits light: lit by a constant white environment"),
            std::string::npos) << lit.err;
  const nlohmann::json stats = nlohmann::json::parse(read_text(dir.file("sky.json")));
  EXPECT_EQ(stats["lit_by_auto_environment"], true);
  EXPECT_EQ(stats["job"]["environment_auto"], true);
  // Lit now: the grey quad (base colour 0.8) under a sky of 1 reflects about 0.8, which the standard view shows
  // as sRGB(0.8) = 231 of 255; Reinhard (the old preview) would have shown it as 168.
  const ImageRGBA lit_image = read_image(dir.file("sky.exr"));
  float lit_brightest = 0.f;
  for (size_t i = 0; i < lit_image.pixels.size(); i += 4) lit_brightest = std::max(lit_brightest, lit_image.pixels[i]);
  EXPECT_GT(lit_brightest, 0.5f);
  const ImageRGBA preview = read_image(dir.file("sky.png"));
  float preview_brightest = 0.f;
  for (size_t i = 0; i < preview.pixels.size(); i += 4) preview_brightest = std::max(preview_brightest, preview.pixels[i]);
  EXPECT_GT(preview_brightest * 255.f, 200.f);
  // --view names its values when given a bad one.
  std::vector<std::string> bad = small_job({"--out", "x.exr", "--view", "agx"});
  const CliRun refused = run_cli(dir, bad);
  EXPECT_NE(refused.exit_status, 0);
  EXPECT_NE(refused.err.find("--view: 'agx' is not a view transform (standard, filmic or reinhard)"),
            std::string::npos) << refused.err;
}

TEST(DacrtRenderCli, GlbSceneHashIsTheFileSha256) {
  TempDir dir;
  scene_testing::GltfWriter w;
  const int mesh = w.add_mesh(w.add_positions({{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}));
  w.set_scene({w.add_node({{"mesh", mesh}})});
  const std::string glb = w.write_glb(dir, "tri.glb");
  const CliRun run = run_cli(dir, {glb, "--width", "8", "--height", "8", "--spp", "1", "--environment", "1",
                                   "--out", "tri.exr"});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const std::string hash = read_exr_header(dir.file("tri.exr")).string_value("dacrt/sceneHash");
  // sha256sum (coreutils) is the independent check a user would run.
  FILE* pipe = popen(("sha256sum " + shell_quote(glb)).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char digest[65] = {};
  const size_t n = fread(digest, 1, 64, pipe);
  pclose(pipe);
  if (n != 64) GTEST_SKIP() << "sha256sum is not available";
  EXPECT_EQ(hash, std::string("sha256:") + digest);
}

/// The words after "camera (...): " on the line dacrt-render prints about its camera; empty when there is none.
std::vector<std::string> printed_camera_options(const std::string& out, std::string* source = nullptr) {
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    if (!line.starts_with("camera (")) continue;
    const size_t colon = line.find("): ");
    if (colon == std::string::npos) return {};
    if (source) *source = line.substr(8, colon - 8);
    std::istringstream words(line.substr(colon + 3));
    std::vector<std::string> options;
    std::string word;
    while (words >> word) options.push_back(word);
    return options;
  }
  return {};
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(DacrtRenderCli, PrintsTheAutomaticCameraAsOptionsThatGiveTheSameImage) {
  TempDir dir;
  scene_testing::GltfWriter w;  // no camera: the renderer frames the bounds
  const int mesh = w.add_mesh(w.add_positions({{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}));
  w.set_scene({w.add_node({{"mesh", mesh}})});
  const std::string glb = w.write_glb(dir, "tri.glb");
  const std::vector<std::string> job{glb, "--width", "24", "--height", "16", "--spp", "2", "--environment", "1",
                                     "--threads", "2"};
  const CliRun automatic = run_cli(dir, concat(job, {"--out", "auto.exr"}));
  ASSERT_EQ(automatic.exit_status, 0) << automatic.err;
  std::string source;
  const std::vector<std::string> camera = printed_camera_options(automatic.out, &source);
  ASSERT_EQ(camera.size(), 8u) << automatic.out;  // --eye E --target T --up U --fov F
  EXPECT_NE(source.find("framed"), std::string::npos) << source;
  // It is the pose the renderer chose: frame_bounds of the mesh, read back exactly.
  const CameraPose framed = frame_bounds(load_render_scene(glb).mesh.bounds());
  char eye[128];
  std::snprintf(eye, sizeof eye, "%.9g,%.9g,%.9g", double(framed.eye.x), double(framed.eye.y), double(framed.eye.z));
  EXPECT_EQ(camera[0], "--eye");
  EXPECT_EQ(camera[1], eye);

  const CliRun again = run_cli(dir, concat(concat(job, camera), {"--out", "posed.exr"}));
  ASSERT_EQ(again.exit_status, 0) << again.err;
  std::string again_source;
  printed_camera_options(again.out, &again_source);
  EXPECT_EQ(again_source, "as given");
  EXPECT_EQ(read_image(dir.file("posed.exr")).pixels, read_image(dir.file("auto.exr")).pixels);

  // And the options are used: the camera a little to the side gives another image.
  std::vector<std::string> moved = camera;
  moved[1] = "0.5," + moved[1].substr(moved[1].find(',') + 1);
  ASSERT_EQ(run_cli(dir, concat(concat(job, moved), {"--out", "moved.exr"})).exit_status, 0);
  EXPECT_NE(read_image(dir.file("moved.exr")).pixels, read_image(dir.file("auto.exr")).pixels);
}

TEST(DacrtRenderCli, CameraOptionsGiveTheImageOfTheSamePoseThroughTheLibrary) {
  TempDir dir;
  const CliRun run = run_cli(dir, small_job({"--eye", "0.3,0.9,2.5", "--target", "0,0.4,0", "--up", "0.1,1,0",
                                             "--fov", "50", "--out", "cli.exr"}));
  ASSERT_EQ(run.exit_status, 0) << run.err;
  RenderSettings s;  // small_job()'s settings
  s.width = s.height = 32;
  s.spp = 4;
  s.bounces = 3;
  s.seed = 7;
  s.threads = 2;
  s.camera_pose = CameraPose{{0.3f, 0.9f, 2.5f}, {0.f, 0.4f, 0.f}, {0.1f, 1.f, 0.f}, 50.f};
  const RenderResult library = render(load_render_scene_any(""), s);
  EXPECT_EQ(read_image(dir.file("cli.exr")).pixels, library.color.pixels);
}

TEST(DacrtRenderCli, RefusesJobsAboveTheServersLimitsUnlessAllowed) {
  TempDir dir;
  const std::string side = std::to_string(kDefaultJobLimits.max_image_side * 2);
  const CliRun huge = run_cli(dir, {"--width", side, "--height", side, "--spp", "65536", "--out", "x.exr"});
  EXPECT_EQ(huge.exit_status, 2) << huge.err;
  EXPECT_NE(huge.err.find("--width"), std::string::npos) << huge.err;
  EXPECT_NE(huge.err.find("--allow-large"), std::string::npos) << huge.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.exr")));
  const std::string deep = std::to_string(kDefaultJobLimits.max_bounces + 4);
  const CliRun refused = run_cli(dir, {"--width", "8", "--height", "8", "--spp", "1", "--bounces", deep, "--out",
                                       "x.exr"});
  EXPECT_EQ(refused.exit_status, 2);
  EXPECT_NE(refused.err.find("--bounces"), std::string::npos) << refused.err;
  const CliRun allowed = run_cli(dir, {"--width", "8", "--height", "8", "--spp", "1", "--bounces", deep,
                                       "--allow-large", "--out", "x.exr"});
  EXPECT_EQ(allowed.exit_status, 0) << allowed.err;
  EXPECT_EQ(read_exr_header(dir.file("x.exr")).int_value("dacrt/bounces"), kDefaultJobLimits.max_bounces + 4);
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream cell_stream(line);
    std::string cell;
    while (std::getline(cell_stream, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(DacrtRenderCli, TinySweepWritesEveryRow) {
  TempDir dir;
  const CliRun run = run_cli(dir, {"--width", "32", "--height", "32", "--threads", "2", "--sweep", "--spp-max", "2",
                                   "--bounces-max", "1", "--methods", "afra,ours", "--reference-spp", "16",
                                   "--sweep-out", "t.csv", "--sweep-out", "t.json", "--out", "ref.exr"});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const auto rows = csv_rows(read_text(dir.file("t.csv")));
  ASSERT_EQ(rows.size(), 1u + 2 * 2 * 2);  // header + (bounces 0, 1) x (spp 1, 2) x (afra, ours)
  EXPECT_EQ(rows[0], (std::vector<std::string>{"method", "spp", "bounces", "total_ms", "trace_ms", "shade_ms",
                                                "build_ms", "rays", "rays_per_second", "rmse", "relative_mse",
                                                "psnr_db", "nonfinite_pixels", "matches_first_method"}));
  size_t r = 1;
  std::map<std::pair<int, int>, double> rmse;  // (bounces, spp) -> afra's
  for (int bounces = 0; bounces <= 1; ++bounces) {
    for (const int spp : {1, 2}) {
      for (const char* method : {"afra", "ours"}) {
        const std::vector<std::string>& row = rows[r++];
        ASSERT_EQ(row.size(), rows[0].size());
        EXPECT_EQ(row[0], method);
        EXPECT_EQ(std::stoi(row[1]), spp);
        EXPECT_EQ(std::stoi(row[2]), bounces);
        EXPECT_GT(std::stod(row[3]), 0.0);
        EXPECT_GE(std::stod(row[3]), std::stod(row[4]));
        EXPECT_EQ(std::stoull(row[7]) >= uint64_t(32 * 32 * spp), true);
        const double error = std::stod(row[9]);
        EXPECT_TRUE(std::isfinite(error) && error > 0.0) << row[9];
        EXPECT_EQ(row[12], "0");
        EXPECT_EQ(row[13], "1") << "afra and ours differ at spp " << spp << " bounces " << bounces;
        rmse[{bounces, spp}] = error;
      }
    }
  }
  // The reference has direct light (1 bounce); without it the image misses all of it, a bias beyond any noise.
  EXPECT_LT(rmse[std::make_pair(1, 2)], rmse[std::make_pair(0, 2)]);

  const nlohmann::json table = read_json(dir.file("t.json"));
  EXPECT_EQ(table["format"], "dacrt-render-sweep");
  EXPECT_EQ(table["rows"].size(), 8u);
  EXPECT_EQ(table["reference"]["spp"], 16);
  EXPECT_EQ(table["reference"]["method"], "afra");
  const ExrHeader reference = read_exr_header(dir.file("ref.exr"));
  EXPECT_EQ(reference.int_value("dacrt/spp"), 16);
  EXPECT_EQ(reference.int_value("dacrt/bounces"), 1);

  // The reference written by the first sweep, read back by a second one instead of rendered again: the error of
  // the same (afra, spp 2, bounces 1) render against it is the same number.
  const CliRun again = run_cli(dir, {"--width", "32", "--height", "32", "--threads", "2", "--sweep", "--spp-max", "2",
                                     "--bounces-max", "1", "--methods", "afra", "--reference", "ref.exr",
                                     "--sweep-out", "again.csv", "--sweep-out", "again.json"});
  ASSERT_EQ(again.exit_status, 0) << again.err;
  const auto again_rows = csv_rows(read_text(dir.file("again.csv")));
  ASSERT_EQ(again_rows.size(), 1u + 2 * 2);
  EXPECT_EQ(again_rows.back()[0], "afra");
  EXPECT_EQ(std::stod(again_rows.back()[9]), rmse[std::make_pair(1, 2)]);
  EXPECT_EQ(read_json(dir.file("again.json"))["reference"]["file"], "ref.exr");
}

}  // namespace
}  // namespace dacrt::cli_testing
