#include "bench_options.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "bench_methods.h"
#include "command_line/command_line_parser.h"
#include "command_line/option_checks.h"
#include "dacrt/kernels/kernel_table.h"
#include "output/scene_hash.h"
#include "scene_naming.h"

namespace dacrt::bench {
namespace {

using command_line::add_integer;

/// Comma-separated items, none empty, none repeated.
std::vector<std::string> parse_list(const std::string& option, const std::string& text) {
  std::vector<std::string> items;
  for (const std::string& item : command_line::split_list(option, text)) {
    if (std::find(items.begin(), items.end(), item) != items.end()) {
      throw std::invalid_argument(option + ": '" + item + "' is given twice");
    }
    items.push_back(item);
  }
  return items;
}

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ",") + item;
  return text;
}

KernelIsa parse_isa(const std::string& text) {
  if (text == "auto") return KernelIsa::automatic;
  if (text == "scalar") return KernelIsa::scalar;
  if (text == "avx2") return KernelIsa::avx2;
  if (text == "avx512") return KernelIsa::avx512;
  throw std::invalid_argument("--isa: '" + text + "' is not one of auto, scalar, avx2, avx512");
}

/// A CLI11 check that the value is one of `allowed`, whose message lists them.
CLI::Validator one_of(std::vector<std::string> allowed) {
  return CLI::Validator(
      [allowed](std::string& text) -> std::string {
        if (std::find(allowed.begin(), allowed.end(), text) != allowed.end()) return "";
        std::string list;
        for (size_t i = 0; i < allowed.size(); ++i) {
          list += (i == 0 ? "" : i + 1 == allowed.size() ? " or " : ", ") + allowed[i];
        }
        return "expected " + list + ", got '" + text + "'";
      },
      "");
}

/// What the command line holds as text until it is checked as a whole (lists, names).
struct RawArguments {
  std::string sizes, kinds, methods, isa = "auto", double_miss, frames;
};

// The synopsis names placeholders only; the defaults are in the option list, captured from BenchOptions.
const char* kUsage =
    "usage: dacrt-bench [--scene FILE.glb|FILE.gltf|NAME]... [--sizes N,N...] [--spp N] [--kinds KIND,KIND...]\n"
    "                   [--methods METHOD,METHOD...] [--threads N] [--ablation] [--improvements-ablation]\n"
    "                   [--json OUT.json] [--seed S] [--repeat N] [--isa auto|scalar|avx2|avx512] [--bins K]\n"
    "                   [--leaf-rays N] [--leaf-triangles N] [--chunks-per-thread N] [--skip-alpha A]\n"
    "                   [--sampling-min-rays N] [--sampling-saving F] [--samples N_s]\n"
    "                   [--double-miss right|neither] [--explain-mismatches N] [--explain-csv F] [--profile]\n"
    "                   [--profile-choices] [--frames A-B[:STEP] [--fps F] [--animation NAME|INDEX]]\n"
    "\n"
    "Times closest-hit tracing of ray streams with each method and checks that the methods agree.";

const char* kFooter =
    "Hits are compared with the first DACRT method given (the reference). Per ray: identical (same\n"
    "triangle, same t), t_ulp_difference (same triangle, t within tolerance), t_mismatch (same triangle,\n"
    "t beyond it), tie (another triangle at the same distance that a double-precision check confirms the\n"
    "ray meets: coplanar duplicates, shared edges) or mismatch (hit vs miss, another triangle at another\n"
    "distance, or a triangle the ray does not meet). Tolerance: |t_a - t_b| <= 1e-5 max(t_a, t_b)\n"
    "+ 64 FLT_EPSILON s / |d|, s the largest |coordinate| of the origin and the hit point; an edge may be\n"
    "missed by 64 FLT_EPSILON s. DACRT methods must be identical to each other on every ray.\n"
    "JSON: {\"machine\": {...}, \"results\": [{\"scene\" (the name above), \"scene_file\" (the path as given, null\n"
    "for a procedural scene), \"triangles\", \"size\", \"spp\", \"kind\", \"method\", \"threads\", \"rays\",\n"
    "\"build_ms\", \"trace_ms\", the tracer's counters, \"hits\", \"reference\", \"identical\",\n"
    "\"t_ulp_differences\", \"t_mismatches\", \"ties\", \"mismatches\", \"explained\" (with\n"
    "--explain-mismatches: {\"disagreements\", \"sample\", and a count per class}), memory, \"seed\",\n"
    "\"repeat\"}]}.\n"
    "With --frames, one animated glTF --scene is posed at each frame and every method builds (embree: a new\n"
    "BVH, embree-refit: a refit of the first frame's) and traces the same streams on it; the camera stays\n"
    "the first frame's. Defaults then: --methods afra,ours,embree,embree-refit --kinds primary,diffuse\n"
    "--sizes 128,256,512,1024,2048 --spp 1. JSON: {\"machine\", \"scene\", \"animation\", \"fps\", \"frames\":\n"
    "[{\"frame\", \"time_s\", \"update_ms\", \"results\": [{\"size\", \"kind\", \"method\", \"rays\", \"build_ms\",\n"
    "\"trace_ms\", \"total_ms\", cold ones, hit counts}]}], \"medians\", \"crossovers\"} (bench/dynamic_report_json.h).\n"
    "Exit status: 0 on success, 2 for bad arguments, 1 for other errors, 3 when two DACRT methods\n"
    "disagree on some ray's closest hit (the results are still printed and written).";

/// Declares every option on `app`, bound to `o` and `raw`; the defaults --help shows are the values they hold.
void add_options(CLI::App& app, BenchOptions& o, RawArguments& raw) {
  std::vector<std::string> sizes;
  for (const int size : o.sizes) sizes.push_back(std::to_string(size));
  raw.sizes = join(sizes);
  raw.kinds = join(o.kinds);
  raw.methods = join(o.methods);
  raw.isa = isa_name(o.isa);
  raw.double_miss = o.dacrt.double_miss_counts_right ? "right" : "neither";
  command_line::configure_app(app, kUsage, kFooter);
  app.add_flag("-h,--help", o.help, "print this help and exit");
  app.add_option("--scene", o.scenes,
                 "a glTF file or a procedural scene name (hall, atrium, terrain); repeatable, each scene\n"
                 "once; default: every procedural scene. A file is named by the shortest suffix of its path\n"
                 "(without the extension) that no other scene of the run has, scene.gltf/scene.glb by its\n"
                 "folder: a/scene.gltf and b/scene.gltf are \"a\" and \"b\"")
      ->check(CLI::Validator([](std::string& scene) { return scene.empty() ? "empty scene name" : ""; }, ""))
      ->option_text("S")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--sizes", raw.sizes, "square image sizes, comma-separated, each in [1, 65535]")
      ->option_text("L")
      ->capture_default_str();
  add_integer(app, "--spp", o.spp, 1, 1 << 16, "N", "camera rays per pixel");
  app.add_option("--kinds", raw.kinds,
                 "primary: camera rays; secondary: mirror rays from the primary hits; diffuse:\n"
                 "cosine-distributed bounces from the primary hits. The primary hits that secondary\n"
                 "rays start from are Embree's, whichever methods are measured")
      ->option_text("L")
      ->capture_default_str();
  app.add_option("--methods", raw.methods,
                 "afra, ours, embree, embree-robust (Embree with RTC_SCENE_FLAG_ROBUST), embree-refit\n"
                 "(Embree's dynamic scene, refitted on each --frames frame after the first), naive,\n"
                 "ours-no-split-cost, ours-no-order, ours-no-skip")
      ->option_text("L")
      ->capture_default_str();
  add_integer(app, "--threads", o.threads, 1, 4096, "N", "threads per trace (1 is the seed paper's setting)");
  app.add_flag("--ablation", o.ablation, "also run ours with each of its three mechanisms switched off in turn");
  app.add_flag("--improvements-ablation", o.improvements_ablation,
               "also run issue 9's improvements switched off in turn and both methods as\n"
               "published: ours-algorithm-2-order, ours-sample-all, ours-split-any-saving,\n"
               "ours-skip-at-0.5, afra-second-at-back, afra-all-front, afra-paper, ours-paper");
  app.add_option("--json", o.json_path, "write every result, with all counters, to F")
      ->check(CLI::Validator([](std::string& path) { return path.empty() ? "empty file name" : ""; }, ""))
      ->option_text("F");
  add_integer<uint64_t>(app, "--seed", o.seed, 0, std::numeric_limits<uint64_t>::max(), "S",
                        "seed of the pixel jitter and the diffuse bounces");
  add_integer(app, "--repeat", o.repeat, 1, 1000, "N",
              "after a first (cold) call on a fresh tracer, trace each stream N more times (warm,\n"
              "reusing the tracer's buffers) and report their median; both are split into setup\n"
              "(ray records, results back) and traverse");
  app.add_option("--isa", raw.isa, "SIMD kernels of the DACRT methods: auto, scalar, avx2 or avx512")
      ->option_text("I")
      ->capture_default_str();
  add_integer(app, "--bins", o.dacrt.bin_count, 2, 64, "K", "DACRT bins, shared by afra and ours (dacrt_config.h)");
  add_integer(app, "--leaf-rays", o.dacrt.leaf_max_rays, 1, 1 << 20, "N", "DACRT: rays of a leaf");
  add_integer(app, "--leaf-triangles", o.dacrt.leaf_max_triangles, 2, 1 << 20, "N", "DACRT: triangles of a leaf");
  add_integer(app, "--chunks-per-thread", o.chunks_per_thread, 1, 1024, "N",
              "with --threads > 1, the DACRT stream is cut into threads * N pieces");
  app.add_option("--skip-alpha", o.dacrt.skip_alpha_threshold,
                 "ours: alpha above which a child gets its rays unfiltered (Nabata eq. 6 is 0.5), in [0, 1]")
      ->check(command_line::number_in(0, 1))
      ->option_text("A")
      ->capture_default_str();
  add_integer(app, "--sampling-min-rays", o.dacrt.sampling_min_rays, 1, 1 << 30, "N",
              "ours: rays a node needs before it samples (Nabata §4.1)");
  app.add_option("--sampling-saving", o.dacrt.sampling_expected_saving,
                 "ours: a node samples only where F of the box tests below it repay the sampling\n"
                 "(0: never asks), in [0, 1]")
      ->check(command_line::number_in(0, 1))
      ->option_text("F")
      ->capture_default_str();
  add_integer(app, "--samples", o.dacrt.sample_count, 1, kMaxSamples, "N_s", "ours: rays sampled per node");
  app.add_option("--double-miss", raw.double_miss,
                 "where ours counts a sample that misses both candidate boxes: right (Nabata et al.\n"
                 "Algorithm 2) or neither")
      ->check(one_of({"right", "neither"}))
      ->option_text("M")
      ->capture_default_str();
  add_integer<size_t>(app, "--explain-mismatches", o.explain_mismatches, 0, size_t(1) << 32, "N",
                      "trace up to N rays per stream and method on which the method and the\n"
                      "reference disagree again by brute force in double precision, and print who is right:\n"
                      "tie, self_hit, reference_wrong, other_wrong, edge_graze or unexplained (see\n"
                      "bench/mismatch_explainer.h), with counts by reason and a few examples; 0 = off");
  app.add_option("--explain-csv", o.explain_csv_path, "write every ray checked by --explain-mismatches to F as CSV")
      ->check(CLI::Validator([](std::string& path) { return path.empty() ? "empty file name" : ""; }, ""))
      ->option_text("F");
  app.add_flag("--profile", o.profile,
               "time each phase of the DACRT recursion (sampling, binning, classification, partition or\n"
               "the one-pass filter, leaves) per band of 4 depths, with work counts and unit costs, and\n"
               "ours' sampling decisions; printed after the table and written to the JSON (\"profile\")");
  app.add_flag("--profile-choices", o.profile_split_choices,
               "--profile, and at the top-most nodes where ours' sampled split differs from the\n"
               "SAH's, also trace the SAH's split on a copy: what the choices cost or saved, measured\n"
               "(the copies add to the times: not for timings)");
  app.add_option("--frames", raw.frames,
                 "the dynamic benchmark: frames A to B (every STEP-th) of the --scene's animation, frame n\n"
                 "at n / --fps s; per frame the pose, then each method's build and trace")
      ->option_text("A-B[:STEP]");
  app.add_option("--fps", o.fps, "frames per second of --frames")->option_text("F")->capture_default_str();
  app.add_option("--animation", o.animation, "which animation --frames plays: a name or an index (default: the first)")
      ->option_text("NAME|INDEX");
}

/// --frames and the options that go with it; the range is checked against the animation's length by the
/// dynamic benchmark, which reads the file.
void resolve_frames(const CLI::App& app, const RawArguments& raw, BenchOptions& o) {
  if (!app.count("--frames")) {
    for (const char* option : {"--fps", "--animation"}) {
      if (app.count(option)) throw std::invalid_argument(std::string(option) + " needs --frames");
    }
    return;
  }
  o.frames = command_line::parse_frame_range("--frames", raw.frames);
  command_line::check_fps("--fps", o.fps);
  if (o.scenes.size() != 1 || !output::is_gltf_path(o.scenes.front())) {
    throw std::invalid_argument("--frames needs exactly one --scene, an animated .gltf or .glb file");
  }
  if (o.explain_mismatches > 0) throw std::invalid_argument("--explain-mismatches is not valid with --frames");
  if (o.profile) throw std::invalid_argument("--profile is not valid with --frames (profile one frame without it)");
  const DynamicDefaults defaults;
  if (!app.count("--methods")) o.methods = defaults.methods;
  if (!app.count("--kinds")) o.kinds = defaults.kinds;
  if (!app.count("--sizes")) o.sizes = defaults.sizes;
  if (!app.count("--spp")) o.spp = defaults.spp;
}

}  // namespace

std::string isa_name(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::automatic: return "auto";
    case KernelIsa::scalar: return "scalar";
    case KernelIsa::avx2: return "avx2";
    case KernelIsa::avx512: return "avx512";
  }
  return "unknown";
}

std::string bench_usage() {
  BenchOptions defaults;
  RawArguments raw;
  CLI::App app("", "dacrt-bench");
  add_options(app, defaults, raw);
  return app.help();
}

BenchOptions parse_bench_options(const std::vector<std::string>& args) {
  BenchOptions o;
  RawArguments raw;
  CLI::App app("", "dacrt-bench");
  add_options(app, o, raw);
  command_line::parse_arguments(app, args, " (scenes are given with --scene)");
  if (o.help) return o;
  if (o.profile_split_choices) o.profile = true;
  o.sizes.clear();
  for (const std::string& s : parse_list("--sizes", raw.sizes)) {
    o.sizes.push_back(command_line::parse_integer("--sizes", s, 1, 65535));
  }
  o.kinds = parse_list("--kinds", raw.kinds);
  for (const std::string& k : o.kinds) {
    if (k != "primary" && k != "secondary" && k != "diffuse") {
      throw std::invalid_argument("--kinds: '" + k + "' is not one of primary, secondary, diffuse");
    }
  }
  o.methods = parse_list("--methods", raw.methods);
  for (const std::string& m : o.methods) {
    if (!is_known_method(m)) {
      std::string known;
      for (const std::string& name : known_method_names()) known += (known.empty() ? "" : ", ") + name;
      throw std::invalid_argument("--methods: unknown method '" + m + "' (known: " + known + ")");
    }
  }
  o.isa = parse_isa(raw.isa);
  o.dacrt.double_miss_counts_right = raw.double_miss == "right";
  for (const int size : o.sizes) {
    if (uint64_t(size) * uint64_t(size) * uint64_t(o.spp) > std::numeric_limits<uint32_t>::max()) {
      throw std::invalid_argument("--sizes/--spp: " + std::to_string(size) + "^2 x " + std::to_string(o.spp) +
                                  " rays exceed 2^32 - 1");
    }
  }
  label_scenes(o.scenes);  // throws for a scene given twice
  if (!o.explain_csv_path.empty() && o.explain_mismatches == 0) {
    throw std::invalid_argument("--explain-csv needs --explain-mismatches N");
  }
  const auto add_methods = [&o](const std::vector<std::string>& names) {
    for (const std::string& m : names) {
      if (std::find(o.methods.begin(), o.methods.end(), m) == o.methods.end()) o.methods.push_back(m);
    }
  };
  resolve_frames(app, raw, o);
  if (o.ablation) add_methods(ablation_method_names());
  if (o.improvements_ablation) add_methods(recursion_ablation_method_names());
  return o;
}

}  // namespace dacrt::bench
