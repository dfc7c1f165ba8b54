#include "cli/render_options.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>
#include <thread>

namespace dacrt::cli {
namespace {

// The renderer's own limits (render(): validate_settings), so that the message names the option.
constexpr int kMaxImageSize = 16384, kMaxSpp = 65536, kMaxBounces = 64;

template <typename Int>
Int parse_integer(const std::string& option, const std::string& text, Int lo, Int hi) {
  Int value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec == std::errc::result_out_of_range) {
    throw std::invalid_argument(option + ": '" + text + "' is " + (text.empty() ? "empty" : "out of range") +
                                ", expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  if (ec != std::errc() || ptr != end) throw std::invalid_argument(option + ": '" + text + "' is not an integer");
  if (value < lo || value > hi) {
    throw std::invalid_argument(option + ": " + text + " is out of range [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  }
  return value;
}

float parse_float(const std::string& option, const std::string& text) {
  float value = 0.f;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw std::invalid_argument(option + ": '" + text + "' is not a finite number");
  }
  return value;
}

std::vector<std::string> split_commas(const std::string& option, const std::string& text) {
  std::vector<std::string> items;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (items.back().empty()) throw std::invalid_argument(option + ": empty item in '" + text + "'");
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

bool ends_with_ignoring_case(const std::string& text, const std::string& suffix) {
  if (text.size() < suffix.size()) return false;
  return std::equal(suffix.begin(), suffix.end(), text.end() - suffix.size(),
                    [](char a, char b) { return std::tolower(uint8_t(a)) == std::tolower(uint8_t(b)); });
}

std::string require_suffix(const std::string& option, const std::string& path, const std::string& suffix) {
  if (path.empty()) throw std::invalid_argument(option + ": empty file name");
  if (!ends_with_ignoring_case(path, suffix)) {
    throw std::invalid_argument(option + ": '" + path + "' must end in " + suffix);
  }
  return path;
}

/// The methods a render can use; "naive" is brute force (every ray against every triangle), for tiny scenes.
const std::vector<std::string>& known_methods() {
  static const std::vector<std::string> methods{"afra", "ours", "embree", "naive"};
  return methods;
}

std::string parse_method(const std::string& option, const std::string& text) {
  const auto& known = known_methods();
  if (std::find(known.begin(), known.end(), text) == known.end()) {
    throw std::invalid_argument(option + ": unknown method '" + text + "' (expected afra, ours, embree or naive)");
  }
  return text;
}

/// "R,G,B" or a single grey value; radiance, so never negative.
Vec3f parse_environment(const std::string& option, const std::string& text) {
  const std::vector<std::string> parts = split_commas(option, text);
  if (parts.size() != 1 && parts.size() != 3) {
    throw std::invalid_argument(option + ": expected R,G,B (or one grey value), got '" + text + "'");
  }
  float rgb[3];
  for (int c = 0; c < 3; ++c) {
    rgb[c] = parse_float(option, parts[parts.size() == 1 ? 0 : c]);
    if (rgb[c] < 0.f) throw std::invalid_argument(option + ": radiance must not be negative, got '" + text + "'");
  }
  return Vec3f{rgb[0], rgb[1], rgb[2]};
}

int logical_cpus() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : int(std::min<unsigned>(n, 4096));
}

/// Options that only mean something with --sweep, for the error when one comes without it.
const std::set<std::string>& sweep_only_options() {
  static const std::set<std::string> options{"--spp-max", "--bounces-max", "--methods", "--reference-spp",
                                             "--repeat", "--sweep-out"};
  return options;
}

}  // namespace

std::string render_usage() {
  return
      "usage: dacrt-render [SCENE] [--width W] [--height H] [--spp N] [--bounces B]\n"
      "                    [--method afra|ours|embree|naive] [--seed S] [--threads T] [--camera I]\n"
      "                    [--out OUT.exr] [--stats STATS.json] [--preview OUT.png] [--reference REF.exr]\n"
      "                    [--environment R,G,B] [--environment-map FILE] [--aovs] [--force-all-effects]\n"
      "                    [--exposure STOPS] [--progress] [--bins K] [--leaf-rays N] [--leaf-triangles N]\n"
      "                    [--max-paths-per-wave N]\n"
      "       dacrt-render [SCENE] --sweep --sweep-out OUT.csv|OUT.json [--spp-max N] [--bounces-max B]\n"
      "                    [--methods afra,ours,embree] [--reference-spp M] [--repeat R] [job options]\n"
      "\n"
      "Path-traces SCENE with divide-and-conquer ray tracing and writes an EXR, a PNG preview and JSON statistics.\n"
      "  SCENE           a .gltf or .glb file, or a built-in scene: cornell (the default), hall, atrium, terrain\n"
      "  --width W, --height H   image size in pixels (default 512 x 512)\n"
      "  --spp N         samples per pixel (default 16)\n"
      "  --bounces B     maximum path depth; 0 shows emitters and the environment only (default 4)\n"
      "  --method M      afra (Afra 2012), ours (Nabata et al. 2013), embree (Embree 3), naive (brute force,\n"
      "                  tiny scenes only); the same seed gives the same image with afra, ours and naive\n"
      "  --seed S        seed of every random decision (default 1); the image does not depend on --threads\n"
      "  --threads T     worker threads; 0 = every logical CPU (default 0)\n"
      "  --camera I      the scene's camera I (0-based); -1 = its first, or a camera framing the scene (default -1)\n"
      "  --out F         the image: RGBA float EXR with dacrt/* metadata (method, spp, bounces, seed, sceneHash,\n"
      "                  renderTimeSeconds, version)\n"
      "  --stats F       statistics as JSON (schema: README, \"dacrt-render statistics\")\n"
      "  --preview F     a tone-mapped sRGB PNG; --exposure STOPS brightens it first (default 0)\n"
      "  --reference F   an EXR of the same size: RMSE, relative MSE and PSNR against it go into the statistics\n"
      "  --environment R,G,B     constant environment radiance, linear RGB (or one grey value; default 0)\n"
      "  --environment-map F     an equirectangular image (EXR, HDR, PNG), scaled by --environment when given\n"
      "  --aovs          also write albedo.R/G/B, N.X/Y/Z (world-space shading normal) and Z (distance) channels\n"
      "  --force-all-effects     build every shading stage even where the scene does not need it\n"
      "  --progress      show progress even when stderr is not a terminal (one line per phase)\n"
      "  --bins K, --leaf-rays N, --leaf-triangles N   DACRT parameters (defaults 16, 8, 8)\n"
      "  --max-paths-per-wave N  paths traced together (default 2^24); bounds memory, never changes the image\n"
      "Sweep (what accuracy costs in time):\n"
      "  --sweep         render a reference once (first method, --reference-spp samples, --bounces-max bounces;\n"
      "                  or read it from --reference), then every method at spp 1, 2, 4 ... N and bounces\n"
      "                  0 ... B, and tabulate time against error\n"
      "  --spp-max N     default: --spp          --bounces-max B   default: --bounces\n"
      "  --methods L     default: afra,ours,embree\n"
      "  --reference-spp M   default: 16 * N; must exceed N\n"
      "  --repeat R      render each row R times and report the fastest (default 1; timings on a busy machine)\n"
      "  --sweep-out F   the table, .csv or .json (give it twice for both); --out/--stats/--preview then\n"
      "                  describe the reference render\n"
      "  --help, --version\n"
      "Exit status: 0 on success, 2 for bad arguments, 1 for errors in the scene, images or rendering,\n"
      "130 when interrupted (Ctrl-C cancels the render at once, wherever it is).\n";
}

RenderOptions parse_render_options(const std::vector<std::string>& args) {
  RenderOptions o;
  o.settings.threads = 0;
  std::set<std::string> seen;
  bool scene_given = false, options_ended = false;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string option = args[i], value;
    if (options_ended || option == "-" || !option.starts_with("-")) {
      if (scene_given) {
        throw std::invalid_argument("unexpected argument '" + option +
                                    "': only one SCENE may be given (the first was '" + o.scene + "')");
      }
      if (option.empty()) throw std::invalid_argument("SCENE: empty scene name");
      o.scene = option;
      scene_given = true;
      continue;
    }
    if (option == "--") {
      options_ended = true;
      continue;
    }
    bool has_inline_value = false;
    if (const size_t eq = option.find('='); option.starts_with("--") && eq != std::string::npos) {
      value = option.substr(eq + 1);
      option = option.substr(0, eq);
      has_inline_value = true;
    }
    // --sweep-out is the one option that may repeat: a CSV and a JSON of the same table.
    if (!seen.insert(option).second && option != "--sweep-out") {
      throw std::invalid_argument(option + " is given twice");
    }
    const auto take_value = [&]() -> std::string {
      if (has_inline_value) return value;
      if (i + 1 >= args.size()) throw std::invalid_argument(option + " needs a value");
      return args[++i];
    };
    const auto no_value = [&]() {
      if (has_inline_value) throw std::invalid_argument(option + " takes no value");
    };
    RenderSettings& s = o.settings;
    if (option == "--help" || option == "-h") {
      no_value();
      o.help = true;
    } else if (option == "--version") {
      no_value();
      o.version = true;
    } else if (option == "--width") {
      s.width = parse_integer(option, take_value(), 1, kMaxImageSize);
    } else if (option == "--height") {
      s.height = parse_integer(option, take_value(), 1, kMaxImageSize);
    } else if (option == "--spp") {
      s.spp = parse_integer(option, take_value(), 1, kMaxSpp);
    } else if (option == "--bounces") {
      s.bounces = parse_integer(option, take_value(), 0, kMaxBounces);
    } else if (option == "--method") {
      s.method = parse_method(option, take_value());
    } else if (option == "--seed") {
      s.seed = parse_integer<uint64_t>(option, take_value(), 0, std::numeric_limits<uint64_t>::max());
    } else if (option == "--threads") {
      s.threads = parse_integer(option, take_value(), 0, 4096);
    } else if (option == "--camera") {
      s.camera = parse_integer(option, take_value(), -1, std::numeric_limits<int>::max());
    } else if (option == "--environment") {
      s.environment = parse_environment(option, take_value());
    } else if (option == "--environment-map") {
      s.environment_map = take_value();
      if (s.environment_map.empty()) throw std::invalid_argument(option + ": empty file name");
    } else if (option == "--aovs") {
      no_value();
      s.aovs = true;
    } else if (option == "--force-all-effects") {
      no_value();
      s.force_all_effects = true;
    } else if (option == "--max-paths-per-wave") {
      s.max_paths_per_wave = parse_integer<uint64_t>(option, take_value(), 1, uint64_t(1) << 32);
    } else if (option == "--bins") {
      s.dacrt.bin_count = parse_integer(option, take_value(), 2, 64);
    } else if (option == "--leaf-rays") {
      s.dacrt.leaf_max_rays = parse_integer(option, take_value(), 1, 1 << 20);
    } else if (option == "--leaf-triangles") {
      s.dacrt.leaf_max_triangles = parse_integer(option, take_value(), 2, 1 << 20);
    } else if (option == "--out") {
      o.out_path = require_suffix(option, take_value(), ".exr");
    } else if (option == "--stats") {
      o.stats_path = take_value();
      if (o.stats_path.empty()) throw std::invalid_argument(option + ": empty file name");
    } else if (option == "--preview") {
      o.preview_path = require_suffix(option, take_value(), ".png");
    } else if (option == "--exposure") {
      o.preview_exposure = parse_float(option, take_value());
      if (std::fabs(o.preview_exposure) > 64.f) throw std::invalid_argument(option + ": stops must be in [-64, 64]");
    } else if (option == "--reference") {
      o.reference_path = take_value();
      if (o.reference_path.empty()) throw std::invalid_argument(option + ": empty file name");
    } else if (option == "--progress") {
      no_value();
      o.progress = true;
    } else if (option == "--sweep") {
      no_value();
      o.sweep.enabled = true;
    } else if (option == "--spp-max") {
      o.sweep.spp_max = parse_integer(option, take_value(), 1, kMaxSpp);
    } else if (option == "--bounces-max") {
      o.sweep.bounces_max = parse_integer(option, take_value(), 0, kMaxBounces);
    } else if (option == "--methods") {
      const std::string list = take_value();
      for (const std::string& m : split_commas(option, list)) {
        if (std::find(o.sweep.methods.begin(), o.sweep.methods.end(), m) != o.sweep.methods.end()) {
          throw std::invalid_argument(option + ": '" + m + "' is given twice");
        }
        o.sweep.methods.push_back(parse_method(option, m));
      }
    } else if (option == "--reference-spp") {
      o.sweep.reference_spp = parse_integer(option, take_value(), 2, kMaxSpp);
    } else if (option == "--repeat") {
      o.sweep.repeat = parse_integer(option, take_value(), 1, 100);
    } else if (option == "--sweep-out") {
      const std::string path = take_value();
      if (!ends_with_ignoring_case(path, ".csv") && !ends_with_ignoring_case(path, ".json")) {
        throw std::invalid_argument(option + ": '" + path + "' must end in .csv or .json");
      }
      o.sweep.outputs.push_back(path);
    } else {
      throw std::invalid_argument("unknown option '" + option + "' (see --help)");
    }
  }
  if (o.help || o.version) return o;

  if (o.settings.threads == 0) o.settings.threads = logical_cpus();
  SweepOptions& sw = o.sweep;
  if (!sw.enabled) {
    for (const std::string& option : sweep_only_options()) {
      if (seen.count(option)) throw std::invalid_argument(option + " is only valid with --sweep");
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
