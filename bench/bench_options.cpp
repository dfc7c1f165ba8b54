#include "bench_options.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <stdexcept>

#include "bench_methods.h"
#include "dacrt/kernels/kernel_table.h"
#include "scene_naming.h"

namespace dacrt::bench {
namespace {

template <typename Int>
Int parse_integer(const std::string& option, const std::string& text, Int lo, Int hi) {
  Int value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw std::invalid_argument(option + ": '" + text + "' is not an integer");
  }
  if (value < lo || value > hi) {
    throw std::invalid_argument(option + ": " + text + " is out of range [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  }
  return value;
}

/// A number in [0, 1].
float parse_fraction(const std::string& option, const std::string& text) {
  float value = 0.f;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw std::invalid_argument(option + ": '" + text + "' is not a number");
  }
  if (!(value >= 0.f && value <= 1.f)) throw std::invalid_argument(option + ": " + text + " is not in [0, 1]");
  return value;
}

/// Comma-separated items, none empty, none repeated.
std::vector<std::string> parse_list(const std::string& option, const std::string& text) {
  std::vector<std::string> items;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) throw std::invalid_argument(option + ": empty item in '" + text + "'");
    if (std::find(items.begin(), items.end(), item) != items.end()) {
      throw std::invalid_argument(option + ": '" + item + "' is given twice");
    }
    items.push_back(item);
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

KernelIsa parse_isa(const std::string& text) {
  if (text == "auto") return KernelIsa::automatic;
  if (text == "scalar") return KernelIsa::scalar;
  if (text == "avx2") return KernelIsa::avx2;
  if (text == "avx512") return KernelIsa::avx512;
  throw std::invalid_argument("--isa: '" + text + "' is not one of auto, scalar, avx2, avx512");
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
  return
      "usage: dacrt-bench [--scene FILE.glb|FILE.gltf|NAME]... [--sizes 512,1024,2048,4096] [--spp 4]\n"
      "                   [--kinds primary,secondary,diffuse] [--methods afra,ours,embree] [--threads 1]\n"
      "                   [--ablation] [--improvements-ablation] [--json OUT.json] [--seed S] [--repeat N] [--isa auto|scalar|avx2|avx512]\n"
      "                   [--bins K] [--leaf-rays N] [--leaf-triangles N] [--chunks-per-thread N]\n"
      "                   [--skip-alpha A] [--sampling-min-rays N] [--sampling-saving F] [--samples N_s]\n"
      "                   [--double-miss right|neither] [--explain-mismatches N] [--explain-csv F] [--profile]\n"
      "                   [--profile-choices]\n"
      "\n"
      "Times closest-hit tracing of ray streams with each method and checks that the methods agree.\n"
      "  --scene S    a glTF file or a procedural scene name (hall, atrium, terrain); repeatable, each scene\n"
      "               once; default: every procedural scene. A file is named by the shortest suffix of its path\n"
      "               (without the extension) that no other scene of the run has, scene.gltf/scene.glb by its\n"
      "               folder: a/scene.gltf and b/scene.gltf are \"a\" and \"b\"\n"
      "  --sizes L    square image sizes (default 512,1024)\n"
      "  --spp N      camera rays per pixel (default 4)\n"
      "  --kinds L    primary: camera rays; secondary: mirror rays from the primary hits; diffuse:\n"
      "               cosine-distributed bounces from the primary hits (default primary). The primary hits\n"
      "               that secondary rays start from are Embree's, whichever methods are measured\n"
      "  --methods L  afra, ours, embree, embree-robust (Embree with RTC_SCENE_FLAG_ROBUST), naive,\n"
      "               ours-no-split-cost, ours-no-order, ours-no-skip (default afra,ours,embree)\n"
      "  --threads N  threads per trace (default 1, the seed paper's setting)\n"
      "  --ablation   also run ours with each of its three mechanisms switched off in turn\n"
      "  --improvements-ablation  also run issue 9's improvements switched off in turn and both methods as\n"
      "               published: ours-algorithm-2-order, ours-sample-all, ours-split-any-saving,\n"
      "               ours-skip-at-0.5, afra-second-at-back, afra-all-front, afra-paper, ours-paper\n"
      "  --json F     write every result, with all counters, to F\n"
      "  --seed S     seed of the pixel jitter and the diffuse bounces (default 1)\n"
      "  --repeat N   after a first (cold) call on a fresh tracer, trace each stream N more times (warm,\n"
      "               reusing the tracer's buffers) and report their median (default 3); both are\n"
      "               split into setup (ray records, results back) and traverse\n"
      "  --isa I      SIMD kernels of the DACRT methods (default auto)\n"
      "  --bins K, --leaf-rays N, --leaf-triangles N\n"
      "               DACRT parameters shared by afra and ours (defaults 16, 8, 8: see dacrt_config.h)\n"
      "  --skip-alpha A, --sampling-min-rays N, --sampling-saving F, --samples N_s\n"
      "               ours' parameters (defaults 0.6, 1000, 0.15, 100: Nabata eq. 6 is 0.5, §4.1; F: a node\n"
      "               samples only where F of the box tests below it repay the sampling, 0: never asks)\n"
      "  --chunks-per-thread N  with --threads > 1, the DACRT stream is cut into threads * N pieces\n"
      "  --double-miss M  where ours counts a sample that misses both candidate boxes: right (Nabata et al.\n"
      "               Algorithm 2, default) or neither\n"
      "  --explain-mismatches N  trace up to N rays per stream and method on which the method and the\n"
      "               reference disagree again by brute force in double precision, and print who is right:\n"
      "               tie, self_hit, reference_wrong, other_wrong, edge_graze or unexplained (see\n"
      "               bench/mismatch_explainer.h), with counts by reason and a few examples\n"
      "  --explain-csv F  write every ray checked by --explain-mismatches to F as CSV\n"
      "  --profile    time each phase of the DACRT recursion (sampling, binning, classification, partition or\n"
      "               the one-pass filter, leaves) per band of 4 depths, with work counts and unit costs, and\n"
      "               ours' sampling decisions; printed after the table and written to the JSON (\"profile\")\n"
      "  --profile-choices  --profile, and at the top-most nodes where ours' sampled split differs from the\n"
      "               SAH's, also trace the SAH's split on a copy: what the choices cost or saved, measured\n"
      "               (the copies add to the times: not for timings)\n"
      "\n"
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
      "Exit status: 0 on success, 2 for bad arguments, 1 for other errors, 3 when two DACRT methods\n"
      "disagree on some ray's closest hit (the results are still printed and written).\n";
}

BenchOptions parse_bench_options(const std::vector<std::string>& args) {
  BenchOptions o;
  bool scenes_given = false;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string option = args[i], value;
    bool has_inline_value = false;
    if (const size_t eq = option.find('='); option.starts_with("--") && eq != std::string::npos) {
      value = option.substr(eq + 1);
      option = option.substr(0, eq);
      has_inline_value = true;
    }
    const auto take_value = [&]() -> std::string {
      if (has_inline_value) return value;
      if (i + 1 >= args.size()) throw std::invalid_argument(option + " needs a value");
      return args[++i];
    };
    if (option == "--help" || option == "-h") {
      o.help = true;
    } else if (option == "--profile") {
      if (has_inline_value) throw std::invalid_argument("--profile takes no value");
      o.profile = true;
    } else if (option == "--profile-choices") {
      if (has_inline_value) throw std::invalid_argument("--profile-choices takes no value");
      o.profile = o.profile_split_choices = true;
    } else if (option == "--ablation") {
      if (has_inline_value) throw std::invalid_argument("--ablation takes no value");
      o.ablation = true;
    } else if (option == "--improvements-ablation") {
      if (has_inline_value) throw std::invalid_argument("--improvements-ablation takes no value");
      o.improvements_ablation = true;
    } else if (option == "--scene") {
      const std::string scene = take_value();
      if (scene.empty()) throw std::invalid_argument("--scene: empty scene name");
      if (!scenes_given) o.scenes.clear();
      scenes_given = true;
      o.scenes.push_back(scene);
    } else if (option == "--sizes") {
      o.sizes.clear();
      for (const std::string& s : parse_list(option, take_value())) {
        o.sizes.push_back(parse_integer(option, s, 1, 65535));
      }
    } else if (option == "--spp") {
      o.spp = parse_integer(option, take_value(), 1, 1 << 16);
    } else if (option == "--kinds") {
      o.kinds = parse_list(option, take_value());
      for (const std::string& k : o.kinds) {
        if (k != "primary" && k != "secondary" && k != "diffuse") {
          throw std::invalid_argument("--kinds: '" + k + "' is not one of primary, secondary, diffuse");
        }
      }
    } else if (option == "--methods") {
      o.methods = parse_list(option, take_value());
      for (const std::string& m : o.methods) {
        if (!is_known_method(m)) {
          std::string known;
          for (const std::string& name : known_method_names()) known += (known.empty() ? "" : ", ") + name;
          throw std::invalid_argument("--methods: unknown method '" + m + "' (known: " + known + ")");
        }
      }
    } else if (option == "--threads") {
      o.threads = parse_integer(option, take_value(), 1, 4096);
    } else if (option == "--json") {
      o.json_path = take_value();
      if (o.json_path.empty()) throw std::invalid_argument("--json: empty file name");
    } else if (option == "--seed") {
      o.seed = parse_integer<uint64_t>(option, take_value(), 0, std::numeric_limits<uint64_t>::max());
    } else if (option == "--repeat") {
      o.repeat = parse_integer(option, take_value(), 1, 1000);
    } else if (option == "--isa") {
      o.isa = parse_isa(take_value());
    } else if (option == "--chunks-per-thread") {
      o.chunks_per_thread = parse_integer(option, take_value(), 1, 1024);
    } else if (option == "--double-miss") {
      const std::string v = take_value();
      if (v != "right" && v != "neither") throw std::invalid_argument("--double-miss: expected right or neither, got '" + v + "'");
      o.dacrt.double_miss_counts_right = v == "right";
    } else if (option == "--explain-mismatches") {
      o.explain_mismatches = parse_integer<size_t>(option, take_value(), 0, size_t(1) << 32);
    } else if (option == "--explain-csv") {
      o.explain_csv_path = take_value();
      if (o.explain_csv_path.empty()) throw std::invalid_argument("--explain-csv: empty file name");
    } else if (option == "--skip-alpha") {
      o.dacrt.skip_alpha_threshold = parse_fraction(option, take_value());
    } else if (option == "--sampling-min-rays") {
      o.dacrt.sampling_min_rays = parse_integer(option, take_value(), 1, 1 << 30);
    } else if (option == "--sampling-saving") {
      o.dacrt.sampling_expected_saving = parse_fraction(option, take_value());
    } else if (option == "--samples") {
      o.dacrt.sample_count = parse_integer(option, take_value(), 1, kMaxSamples);
    } else if (option == "--bins") {
      o.dacrt.bin_count = parse_integer(option, take_value(), 2, 64);
    } else if (option == "--leaf-rays") {
      o.dacrt.leaf_max_rays = parse_integer(option, take_value(), 1, 1 << 20);
    } else if (option == "--leaf-triangles") {
      o.dacrt.leaf_max_triangles = parse_integer(option, take_value(), 2, 1 << 20);
    } else if (option.starts_with("-")) {
      throw std::invalid_argument("unknown option '" + option + "'");
    } else {
      throw std::invalid_argument("unexpected argument '" + option + "' (scenes are given with --scene)");
    }
  }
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
  if (o.ablation) add_methods(ablation_method_names());
  if (o.improvements_ablation) add_methods(recursion_ablation_method_names());
  return o;
}

}  // namespace dacrt::bench
