#include "cli/render_options.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>
#include <thread>

#include "command_line/command_line_parser.h"
#include "command_line/frame_range.h"
#include "command_line/option_checks.h"
#include "render/job_limits.h"

namespace dacrt::cli {
namespace {

using command_line::add_integer;

// The renderer's own limits (render(): validate_settings), so that the message names the option.
constexpr int kMaxImageSize = 16384, kMaxSpp = 65536, kMaxBounces = 64;
// The renderer's ceiling on width * height * spp, the most --max-samples may ask for.
constexpr uint64_t kMaxPixelSamples = uint64_t(kMaxImageSize) * kMaxImageSize * kMaxSpp;

/// A file name, not empty, ending in one of `suffixes` (none: any name).
CLI::Validator file_name(std::vector<std::string> suffixes = {}) {
  return CLI::Validator(
      [suffixes](std::string& path) -> std::string {
        if (path.empty()) return "empty file name";
        if (suffixes.empty()) return "";
        for (const std::string& suffix : suffixes) {
          if (ends_with_ignoring_case(path, suffix)) return "";
        }
        std::string allowed = suffixes[0];
        for (size_t i = 1; i < suffixes.size(); ++i) allowed += " or " + suffixes[i];
        return "'" + path + "' must end in " + allowed;
      },
      "");
}

/// The methods a render can use; "naive" is brute force (every ray against every triangle), for tiny scenes.
const std::vector<std::string>& known_methods() {
  static const std::vector<std::string> methods{"afra", "ours", "embree", "naive"};
  return methods;
}

std::string method_problem(const std::string& text) {
  const auto& known = known_methods();
  if (std::find(known.begin(), known.end(), text) != known.end()) return "";
  return "unknown method '" + text + "' (expected afra, ours, embree or naive)";
}

/// "R,G,B" or a single grey value; radiance, so never negative.
Vec3f parse_environment(const std::string& option, const std::string& text) {
  const std::vector<std::string> parts = command_line::split_list(option, text);
  if (parts.size() != 1 && parts.size() != 3) {
    throw std::invalid_argument(option + ": expected R,G,B, one grey value or auto, got '" + text + "'");
  }
  float rgb[3];
  for (int c = 0; c < 3; ++c) {
    rgb[c] = command_line::parse_finite_float(option, parts[parts.size() == 1 ? 0 : c]);
    if (rgb[c] < 0.f) throw std::invalid_argument(option + ": radiance must not be negative, got '" + text + "'");
  }
  return Vec3f{rgb[0], rgb[1], rgb[2]};
}

Vec3f parse_point(const std::string& option, const std::string& text) {
  const std::vector<float> xyz = command_line::parse_finite_triple(option, text);
  return Vec3f{xyz[0], xyz[1], xyz[2]};
}

int logical_cpus() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : int(std::min<unsigned>(n, 4096));
}

/// Options that only mean something with --sweep, for the error when one comes without it.
const std::vector<std::string>& sweep_only_options() {
  static const std::vector<std::string> options{"--spp-max", "--bounces-max", "--methods", "--reference-spp",
                                                "--repeat", "--sweep-out"};
  return options;
}

/// What the command line holds as text until it is checked as a whole (lists, vectors, the camera).
struct RawArguments {
  std::vector<std::string> scenes;
  std::string environment, methods, eye, target, up, view, frames;
  int framing_frame = 0;
  float fov = CameraPose{}.vertical_fov_degrees;
};

const char* kUsage =
    "usage: dacrt-render [SCENE] [options] --out OUT.exr | --stats STATS.json | --preview OUT.png\n"
    "       dacrt-render [SCENE] --sweep --sweep-out OUT.csv|OUT.json [sweep options] [job options]\n"
    "\n"
    "Path-traces SCENE with divide-and-conquer ray tracing and writes an EXR, a PNG preview and JSON statistics.\n"
    "SCENE: a .gltf or .glb file, or a built-in scene: cornell (the default), hall, atrium, terrain.";

/// After the options: the limits (from render/job_limits.h, so the help cannot disagree with the check) and the
/// exit statuses.
std::string footer() {
  const JobLimits limits = kDefaultJobLimits;
  return "Jobs above dacrt-server's default limits (" + std::to_string(limits.max_image_side) +
         " pixels a side, " + std::to_string(limits.max_pixel_samples) + " samples in width x height x spp, " +
         std::to_string(limits.max_bounces) +
         " bounces)\n"
         "are refused unless --max-samples or --allow-large raises them; a render expected to take more than about\n"
         "10 s first prints an estimate from a short probe render.\n"
         "Exit status: 0 on success, 2 for bad arguments, 1 for errors in the scene, images or rendering,\n"
         "130 when interrupted (Ctrl-C cancels the render at once, wherever it is).";
}

/// Declares every option of dacrt-render on `app`, bound to `o` and `raw`; the defaults --help shows are the
/// values they hold now.
void add_options(CLI::App& app, RenderOptions& o, RawArguments& raw) {
  RenderSettings& s = o.settings;
  command_line::configure_app(app, kUsage, footer());
  app.add_option("SCENE", raw.scenes, "a .gltf or .glb file, or a built-in scene name (default: cornell)")
      ->option_text(" ");
  app.add_flag("-h,--help", o.help, "print this help and exit");
  app.add_flag("--version", o.version, "print the version and exit");

  const std::string job = "Job";
  add_integer(app, "--width", s.width, 1, kMaxImageSize, "W", "image width in pixels")->group(job);
  add_integer(app, "--height", s.height, 1, kMaxImageSize, "H", "image height in pixels")->group(job);
  add_integer(app, "--spp", s.spp, 1, kMaxSpp, "N", "samples per pixel")->group(job);
  add_integer(app, "--sample-begin", s.sample_begin, 0, kMaxSpp - 1, "B",
              "render only samples B, B+1, ... of the --spp (a part of the job, for dacrt-merge)")
      ->group(job);
  app.add_option("--frames", raw.frames,
                 "render frames A to B (every STEP-th) of the scene's animation, frame n at n / --fps s;\n"
                 "each output's #### becomes the frame number")
      ->option_text("A-B[:STEP]")
      ->group(job);
  app.add_option("--fps", o.frames.fps, "frames per second of --frames")->capture_default_str()->group(job);
  app.add_option("--animation", o.frames.animation, "which animation --frames plays: a name or an index (default: the first)")
      ->option_text("NAME|INDEX")
      ->group(job);
  app.add_option("--framing-frame", raw.framing_frame,
                 "with --frames, without a camera of the scene's or --eye: frame the camera on frame N's pose\n"
                 "(default: the first of --frames), so that parts of one sequence rendered apart share it")
      ->check(CLI::NonNegativeNumber)
      ->option_text("N")
      ->group(job);
  app.add_flag("--resume", o.frames.resume,
               "with --frames and --out: skip the frames whose EXR this same job already wrote (its\n"
               "dacrt/jobHash, frame and time match), e.g. after an interrupted sequence")
      ->group(job);
  add_integer(app, "--sample-count", s.sample_count, 0, kMaxSpp, "N",
              "how many samples from --sample-begin, 0 = to --spp; the EXR holds their mean and\n"
              "dacrt/sampleBegin, dacrt/sampleCount")
      ->group(job);
  add_integer(app, "--bounces", s.bounces, 0, kMaxBounces, "B",
              "maximum path depth; 0 shows emitters and the environment only")
      ->group(job);
  app.add_option("--method", s.method,
                 "afra (Afra 2012), ours (Nabata et al. 2013), embree (Embree 3), naive (brute force,\n"
                 "tiny scenes only); the same seed gives the same image with afra, ours and naive")
      ->check(CLI::Validator(method_problem, ""))
      ->option_text("M")
      ->capture_default_str()
      ->group(job);
  add_integer<uint64_t>(app, "--seed", s.seed, 0, std::numeric_limits<uint64_t>::max(), "S",
                        "seed of every random decision; the image does not depend on --threads")
      ->group(job);
  add_integer(app, "--threads", s.threads, 0, 4096, "T", "worker threads, 0 = every logical CPU")->group(job);
  add_integer(app, "--camera", s.camera, -1, std::numeric_limits<int>::max(), "I",
              "the scene's camera I (0-based); -1 = its first, or a camera framing the scene")
      ->group(job);
  app.add_option("--environment", raw.environment,
                 "constant environment radiance R,G,B, linear (or one grey value; 0: black), or auto (the default\n"
                 "without --environment-map): a white sky (radiance 1) where nothing in the scene emits light, else none")
      ->option_text("R,G,B")
      ->group(job);
  app.add_option("--environment-map", s.environment_map,
                 "an equirectangular image (EXR, HDR, PNG), scaled by --environment when given")
      ->check(file_name())
      ->option_text("F")
      ->group(job);
  app.add_flag("--aovs", s.aovs,
               "also write albedo.R/G/B, N.X/Y/Z (world-space shading normal) and Z (distance) channels")
      ->group(job);
  app.add_flag("--force-all-effects", s.force_all_effects,
               "build every shading stage even where the scene does not need it")
      ->group(job);
  add_integer<uint64_t>(app, "--max-paths-per-wave", s.max_paths_per_wave, 1, uint64_t(1) << 32, "N",
                        "paths traced together; bounds memory, never changes the image")
      ->group(job);
  add_integer(app, "--bins", s.dacrt.bin_count, 2, 64, "K", "DACRT: SAH bins per node")->group(job);
  add_integer(app, "--leaf-rays", s.dacrt.leaf_max_rays, 1, 1 << 20, "N", "DACRT: rays of a leaf")->group(job);
  add_integer(app, "--leaf-triangles", s.dacrt.leaf_max_triangles, 2, 1 << 20, "N", "DACRT: triangles of a leaf")
      ->group(job);
  app.add_flag("--allow-large", o.allow_large,
               "lift the default limits on the job (below); only the renderer's own maxima remain")
      ->group(job);
  add_integer<uint64_t>(app, "--max-samples", o.max_samples, 1, kMaxPixelSamples, "N",
                        "allow width x height x spp up to N instead of the default limit (below)")
      ->default_str("")
      ->group(job);

  const std::string camera = "Free camera (the service's camera.pose)";
  app.add_option("--eye", raw.eye, "where the camera is; with --target, replaces the scene's camera")
      ->option_text("X,Y,Z")
      ->group(camera);
  app.add_option("--target", raw.target, "the point it looks at (must differ from --eye)")
      ->option_text("X,Y,Z")
      ->group(camera);
  app.add_option("--up", raw.up, "which way is up in the image (default 0,1,0; not parallel to the view)")
      ->option_text("X,Y,Z")
      ->group(camera);
  app.add_option("--fov", raw.fov, "vertical field of view in degrees, in (0, 180)")
      ->check(CLI::Validator(
          [](std::string& text) {
            const std::string problem = command_line::number_problem(text, 0, 180);
            if (!problem.empty()) return problem;
            // As the float the camera uses: 179.9999999 is 180, 1e-50 is 0.
            const float degrees = std::strtof(text.c_str(), nullptr);
            return degrees > 0.f && degrees < 180.f ? std::string() : text + " is outside (0, 180) degrees";
          },
          ""))
      ->option_text("DEG")
      ->capture_default_str()
      ->group(camera);

  const std::string files = "Outputs";
  app.add_option("--out", o.out_path,
                 "the image: RGBA float EXR with dacrt/* metadata (method, spp, bounces, seed, sceneHash,\n"
                 "renderTimeSeconds, version)")
      ->check(file_name({".exr"}))
      ->option_text("F")
      ->group(files);
  app.add_option("--stats", o.stats_path, "statistics as JSON (schema: README, \"dacrt-render statistics\")")
      ->check(file_name())
      ->option_text("F")
      ->group(files);
  app.add_option("--preview", o.preview_path,
                 "a tone-mapped sRGB PNG; with --frames, a .gif without #### is one animated GIF of them all")
      ->check(file_name({".png", ".gif"}))
      ->option_text("F")
      ->group(files);
  app.add_option("--view", raw.view,
                 "the preview's view transform: standard (clamped, radiance 1 is white), filmic (ACES) or\n"
                 "reinhard (default standard)")
      ->option_text("V")
      ->group(files);
  app.add_option("--exposure", o.preview_exposure, "stops the preview is brightened by before the view transform")
      ->check(command_line::number_in(-64, 64))
      ->option_text("STOPS")
      ->capture_default_str()
      ->group(files);
  app.add_option("--reference", o.reference_path,
                 "an EXR of the same size: RMSE, relative MSE and PSNR against it go into the statistics")
      ->check(file_name())
      ->option_text("F")
      ->group(files);
  app.add_flag("--progress", o.progress, "show progress even when stderr is not a terminal (one line per phase)")
      ->group(files);

  const std::string sweep = "Sweep (what accuracy costs in time)";
  app.add_flag("--sweep", o.sweep.enabled,
               "render a reference once (first method, --reference-spp samples, --bounces-max bounces;\n"
               "or read it from --reference), then every method at spp 1, 2, 4 ... N and bounces\n"
               "0 ... B, and tabulate time against error")
      ->group(sweep);
  add_integer(app, "--spp-max", o.sweep.spp_max, 1, kMaxSpp, "N", "the series' largest spp (default: --spp)")
      ->default_str("")
      ->group(sweep);
  add_integer(app, "--bounces-max", o.sweep.bounces_max, 0, kMaxBounces, "B",
              "the series' largest bounces (default: --bounces)")
      ->default_str("")
      ->group(sweep);
  app.add_option("--methods", raw.methods, "comma-separated; the reference is rendered with the first")
      ->option_text("L")
      ->default_str("afra,ours,embree")
      ->group(sweep);
  add_integer(app, "--reference-spp", o.sweep.reference_spp, 2, kMaxSpp, "M",
              "samples of the reference (default: 16 x --spp-max); must exceed --spp-max")
      ->default_str("")
      ->group(sweep);
  add_integer(app, "--repeat", o.sweep.repeat, 1, 100, "R",
              "render each row R times and report the fastest (timings on a busy machine)")
      ->group(sweep);
  app.add_option("--sweep-out", o.sweep.outputs,
                 "the table, .csv or .json (give it twice for both); --out/--stats/--preview then\n"
                 "describe the reference render")
      ->check(file_name({".csv", ".json"}))
      ->option_text("F")
      ->expected(1)  // one file per --sweep-out, so that a SCENE after it stays the scene
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->group(sweep);
}

/// The free camera: --eye and --target together, --up and --fov only with them, never with --camera, and a pose
/// the camera can use (the renderer's own check, find_camera_pose_problem).
void resolve_camera(const CLI::App& app, const RawArguments& raw, RenderSettings& s) {
  const bool eye = app.count("--eye") > 0, target = app.count("--target") > 0;
  if (!eye && !target) {
    for (const char* option : {"--up", "--fov"}) {
      if (app.count(option)) throw std::invalid_argument(std::string(option) + " needs --eye and --target");
    }
    return;
  }
  if (!eye) throw std::invalid_argument("--target needs --eye (where the camera looks from)");
  if (!target) throw std::invalid_argument("--eye needs --target (the point the camera looks at)");
  if (app.count("--camera")) {
    throw std::invalid_argument("--camera: give the scene's camera I or --eye/--target, not both");
  }
  CameraPose pose;
  pose.eye = parse_point("--eye", raw.eye);
  pose.target = parse_point("--target", raw.target);
  if (app.count("--up")) pose.up = parse_point("--up", raw.up);
  pose.vertical_fov_degrees = raw.fov;
  if (const auto problem = find_camera_pose_problem(pose, {"--eye", "--target", "--up", "--fov"})) {
    throw std::invalid_argument(problem->field + ": " + problem->message);
  }
  s.camera_pose = pose;
}

/// "16384 x 16384 x 65536 = 1.76e+13"
}  // namespace

bool ends_with_ignoring_case(const std::string& text, const std::string& suffix) {
  if (text.size() < suffix.size()) return false;
  return std::equal(suffix.begin(), suffix.end(), text.end() - suffix.size(),
                    [](char a, char b) { return std::tolower(uint8_t(a)) == std::tolower(uint8_t(b)); });
}

bool is_sequence_gif(const std::string& path) {
  return ends_with_ignoring_case(path, ".gif") && path.find('#') == std::string::npos;
}

std::string frame_path(const std::string& pattern, int frame) {
  const size_t begin = pattern.find('#');
  if (begin == std::string::npos) return pattern;
  const size_t end = pattern.find_first_not_of('#', begin);
  const size_t width = (end == std::string::npos ? pattern.size() : end) - begin;
  std::string number = std::to_string(frame);
  if (number.size() < width) number.insert(0, width - number.size(), '0');
  return pattern.substr(0, begin) + number + (end == std::string::npos ? "" : pattern.substr(end));
}

namespace {

std::string samples_text(uint64_t width, uint64_t height, uint64_t spp) {
  char product[32];
  std::snprintf(product, sizeof product, "%.3g", double(width) * double(height) * double(spp));
  return std::to_string(width) + " x " + std::to_string(height) + " x " + std::to_string(spp) + " = " + product;
}

/// The server's default limits (render/job_limits.h) unless --allow-large lifts them or --max-samples moves the
/// one on samples. A sweep is checked at its largest render, the reference.
void check_job_limits(const RenderOptions& o) {
  if (o.allow_large) {
    if (o.max_samples > 0) throw std::invalid_argument("--max-samples: --allow-large already lifts every limit");
    return;
  }
  const JobLimits limits = kDefaultJobLimits;
  const std::string raise = "; give --allow-large to render it anyway";
  const RenderSettings& s = o.settings;
  const auto check_at_most = [&](const char* option, int64_t value, int64_t limit) {
    if (value > limit) {
      throw std::invalid_argument(std::string(option) + ": " + std::to_string(value) + " is above " +
                                  std::to_string(limit) + ", the default limit (dacrt-server's too)" + raise);
    }
  };
  check_at_most("--width", s.width, limits.max_image_side);
  check_at_most("--height", s.height, limits.max_image_side);
  const bool rendered_reference = o.sweep.enabled && o.reference_path.empty();
  // A part of a job (--sample-begin/--sample-count) costs its own samples.
  const int spp = !o.sweep.enabled    ? s.samples_taken()
                  : rendered_reference ? std::max(o.sweep.reference_spp, o.sweep.spp_max)
                                       : o.sweep.spp_max;
  const int bounces = o.sweep.enabled ? o.sweep.bounces_max : s.bounces;
  const char* spp_option = rendered_reference ? "--reference-spp"
                           : o.sweep.enabled  ? "--spp-max"
                           : s.sample_count > 0 ? "--sample-count"
                                                : "--spp";
  check_at_most(spp_option, spp, limits.max_spp);
  check_at_most(o.sweep.enabled ? "--bounces-max" : "--bounces", bounces, limits.max_bounces);
  const uint64_t samples = uint64_t(s.width) * uint64_t(s.height) * uint64_t(spp);
  const uint64_t max_samples = o.max_samples > 0 ? o.max_samples : limits.max_pixel_samples;
  if (samples > max_samples) {
    throw std::invalid_argument(
        std::string("--width x --height x ") + spp_option + ": " + samples_text(s.width, s.height, spp) +
        " samples are above " + std::to_string(max_samples) +
        (o.max_samples > 0 ? " (--max-samples)" : " (the default limit; dacrt-server's too)") +
        "; give --max-samples N or --allow-large to render it anyway");
  }
}

}  // namespace

std::string camera_as_options(const CameraPose& pose) {
  const auto number = [](float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", double(v));  // 9 significant digits round-trip any float
    return std::string(text);
  };
  const auto triple = [&](const Vec3f& v) { return number(v.x) + "," + number(v.y) + "," + number(v.z); };
  return "--eye " + triple(pose.eye) + " --target " + triple(pose.target) + " --up " + triple(pose.up) + " --fov " +
         number(pose.vertical_fov_degrees);
}

namespace {

/// --frames A-B[:STEP] (and --fps, --animation, --resume, --framing-frame, which need it): the range read and
/// checked; its outputs must name the frame with a run of '#' when there is more than one.
void resolve_frames(const CLI::App& app, const RawArguments& raw, RenderOptions& o) {
  FrameOptions& f = o.frames;
  if (!app.count("--frames")) {
    for (const char* option : {"--fps", "--animation", "--resume", "--framing-frame"}) {
      if (app.count(option)) throw std::invalid_argument(std::string(option) + " needs --frames");
    }
    return;
  }
  if (f.resume && o.out_path.empty()) {
    throw std::invalid_argument("--resume needs --out: the EXRs already written are how it knows what is done");
  }
  f.enabled = true;
  if (app.count("--framing-frame")) f.framing_frame = raw.framing_frame;
  const command_line::FrameRange range = command_line::parse_frame_range("--frames", raw.frames);
  command_line::check_fps("--fps", f.fps);
  f.first = range.first, f.last = range.last, f.step = range.step;
  if (is_sequence_gif(o.preview_path) && f.fps / f.step > 100) {
    throw std::invalid_argument("--preview: a GIF shows at most 100 frames per second, and --fps / the step of --frames is " +
                                std::to_string(f.fps / f.step));
  }
  if (o.sweep.enabled) throw std::invalid_argument("--frames is not valid with --sweep");
  if (!o.reference_path.empty()) throw std::invalid_argument("--reference is not valid with --frames (one reference, many frames)");
  if (f.frames().size() > 1) {
    for (const auto& [option, path] : {std::pair<const char*, const std::string*>{"--out", &o.out_path},
                                       {"--stats", &o.stats_path},
                                       {"--preview", &o.preview_path}}) {
      if (!path->empty() && path->find('#') == std::string::npos && !(path == &o.preview_path && is_sequence_gif(*path))) {
        throw std::invalid_argument(std::string(option) + ": '" + *path + "' has no #### for the frame number, so " +
                                    "every frame would overwrite it");
      }
    }
  }
}

}  // namespace

std::string render_usage() {
  CLI::App app("", "dacrt-render");
  RenderOptions defaults;
  defaults.settings.threads = 0;  // what the command line starts from: 0 = every logical CPU
  RawArguments raw;
  add_options(app, defaults, raw);
  return app.help();
}

RenderOptions parse_render_options(const std::vector<std::string>& args) {
  RenderOptions o;
  o.settings.threads = 0;
  RawArguments raw;
  CLI::App app("", "dacrt-render");
  add_options(app, o, raw);
  command_line::parse_arguments(app, args);
  if (raw.scenes.size() > 1) {
    throw std::invalid_argument("unexpected argument '" + raw.scenes[1] +
                                "': only one SCENE may be given (the first was '" + raw.scenes[0] + "')");
  }
  if (!raw.scenes.empty()) {
    if (raw.scenes[0].empty()) throw std::invalid_argument("SCENE: empty scene name");
    o.scene = raw.scenes[0];
  }
  // --sweep-out is the one option that may repeat: a CSV and a JSON of the same table.
  command_line::refuse_repeats(app, {"--sweep-out"});
  if (o.help || o.version) return o;

  if (o.settings.threads == 0) o.settings.threads = logical_cpus();
  if (app.count("--environment")) {
    if (raw.environment == "auto") {
      o.settings.environment_auto = true;
    } else {
      o.settings.environment = parse_environment("--environment", raw.environment);
    }
  } else if (o.settings.environment_map.empty()) {
    // A glTF file with no light of its own (most sample models, which viewers show under a sky) is lit by
    // the white sky instead of rendering black; the statistics and a warning say so. --environment 0: black.
    o.settings.environment_auto = true;
  }
  if (app.count("--view")) {
    try {
      o.preview_view = parse_view_transform(raw.view);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--") + e.what());
    }
  }
  if (app.count("--methods")) {
    for (const std::string& m : command_line::split_list("--methods", raw.methods)) {
      if (std::find(o.sweep.methods.begin(), o.sweep.methods.end(), m) != o.sweep.methods.end()) {
        throw std::invalid_argument("--methods: '" + m + "' is given twice");
      }
      if (const std::string problem = method_problem(m); !problem.empty()) {
        throw std::invalid_argument("--methods: " + problem);
      }
      o.sweep.methods.push_back(m);
    }
  }
  resolve_camera(app, raw, o.settings);

  const RenderSettings& js = o.settings;
  if (js.sample_begin >= js.spp) {
    throw std::invalid_argument("--sample-begin: " + std::to_string(js.sample_begin) + " is not below --spp " +
                                std::to_string(js.spp));
  }
  if (js.sample_count > js.spp - js.sample_begin) {
    throw std::invalid_argument("--sample-count: samples " + std::to_string(js.sample_begin) + " + " +
                                std::to_string(js.sample_count) + " run past --spp " + std::to_string(js.spp));
  }
  resolve_frames(app, raw, o);
  SweepOptions& sw = o.sweep;
  if (sw.enabled && (app.count("--sample-begin") || app.count("--sample-count"))) {
    throw std::invalid_argument(std::string(app.count("--sample-begin") ? "--sample-begin" : "--sample-count") +
                                " is not valid with --sweep (a sweep renders whole jobs)");
  }
  if (!sw.enabled) {
    for (const std::string& option : sweep_only_options()) {
      if (app.count(option)) throw std::invalid_argument(option + " is only valid with --sweep");
    }
    if (o.out_path.empty() && o.stats_path.empty() && o.preview_path.empty()) {
      throw std::invalid_argument("nothing to write: give --out OUT.exr, --stats STATS.json or --preview OUT.png");
    }
  } else {
    if (sw.outputs.empty()) throw std::invalid_argument("--sweep needs --sweep-out OUT.csv or OUT.json");
    if (sw.spp_max == 0) sw.spp_max = o.settings.spp;
    if (sw.bounces_max < 0) sw.bounces_max = o.settings.bounces;
    if (sw.methods.empty()) sw.methods = {"afra", "ours", "embree"};
    if (sw.reference_spp == 0) {
      if (sw.spp_max > kMaxSpp / 16) {
        throw std::invalid_argument("--spp-max: 16 x " + std::to_string(sw.spp_max) +
                                    " reference samples are too many; give --reference-spp");
      }
      sw.reference_spp = 16 * sw.spp_max;
    }
    if (!o.reference_path.empty() && (!o.out_path.empty() || !o.stats_path.empty() || !o.preview_path.empty())) {
      throw std::invalid_argument("--out, --stats and --preview describe the sweep's reference render; with "
                                  "--reference '" + o.reference_path + "' none is rendered");
    }
    if (o.reference_path.empty() && sw.reference_spp <= sw.spp_max) {
      throw std::invalid_argument("--reference-spp: " + std::to_string(sw.reference_spp) +
                                  " must exceed --spp-max " + std::to_string(sw.spp_max) +
                                  " (the reference has to be far less noisy than the series)");
    }
  }
  // Every output a different file, or one would silently overwrite another.
  std::vector<std::string> outputs{o.out_path, o.stats_path, o.preview_path};
  outputs.insert(outputs.end(), sw.outputs.begin(), sw.outputs.end());
  std::set<std::string> distinct;
  for (const std::string& path : outputs) {
    if (path.empty()) continue;
    if (!distinct.insert(std::filesystem::path(path).lexically_normal().string()).second) {
      throw std::invalid_argument("'" + path + "' is given as two different outputs");
    }
  }
  try {
    validate_config(o.settings.dacrt);  // the ranges above already hold it; this keeps the two from drifting apart
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--bins/--leaf-rays/--leaf-triangles: ") + e.what());
  }
  check_job_limits(o);
  return o;
}

void check_paths(const RenderOptions& o) {
  namespace fs = std::filesystem;
  const auto check_input = [](const std::string& option, const std::string& path) {
    if (path.empty()) return;
    std::error_code error;
    if (!fs::is_regular_file(path, error)) {
      throw std::invalid_argument(option + ": '" + path + "' is not a readable file");
    }
  };
  const auto check_output = [](const std::string& option, const std::string& path) {
    if (path.empty()) return;
    std::error_code error;
    const fs::path folder = fs::path(path).parent_path();
    if (!folder.empty() && !fs::is_directory(folder, error)) {
      throw std::invalid_argument(option + ": folder '" + folder.string() + "' does not exist");
    }
    if (fs::is_directory(path, error)) throw std::invalid_argument(option + ": '" + path + "' is a folder");
  };
  check_input("--reference", o.reference_path);
  check_input("--environment-map", o.settings.environment_map);
  check_output("--out", o.out_path);
  check_output("--stats", o.stats_path);
  check_output("--preview", o.preview_path);
  for (const std::string& path : o.sweep.outputs) check_output("--sweep-out", path);
}

std::vector<int> sweep_spp_series(int spp_max) {
  std::vector<int> series;
  for (int spp = 1; spp < spp_max; spp *= 2) series.push_back(spp);
  series.push_back(spp_max);
  return series;
}

}  // namespace dacrt::cli
