#pragma once
// The command line of dacrt-bench: which scenes, image sizes, ray kinds and methods to measure, and how.

#include <cstdint>
#include <string>

#include <optional>
#include <vector>

#include "command_line/frame_range.h"
#include "dacrt/dacrt_config.h"

#include "trace/tracer.h"

namespace dacrt::bench {

struct BenchOptions {
  std::vector<std::string> scenes;                    ///< files or procedural names; empty = every procedural scene
  std::vector<int> sizes{512, 1024};                  ///< square images, width = height
  int spp = 4;                                        ///< camera rays per pixel
  std::vector<std::string> kinds{"primary"};          ///< primary, secondary (mirror), diffuse
  std::vector<std::string> methods{"afra", "ours", "embree"};
  int threads = 1;
  int chunks_per_thread = TracerOptions{}.chunks_per_thread;  ///< DACRT stream pieces per thread (threads > 1)
  bool ablation = false;                              ///< also run `ours` with each mechanism off in turn
  bool improvements_ablation = false;                 ///< also run issue 9's improvements off, and the papers' methods
  std::string json_path;                              ///< empty: no JSON
  uint64_t seed = 1;
  int repeat = 3;                                     ///< warm calls after the cold one; their median is reported
  KernelIsa isa = KernelIsa::automatic;
  DacrtConfig dacrt;                                  ///< shared parameters of afra and ours (--bins, --leaf-*)
  /// --explain-mismatches N: check up to N disagreeing rays per stream and method against the double-precision
  /// oracle and report their classes (mismatch_explainer.h); 0 = off.
  size_t explain_mismatches = 0;
  std::string explain_csv_path;                       ///< --explain-csv F: every checked ray as a CSV line
  bool profile = false;                               ///< --profile: time each phase of the DACRT recursion
  bool profile_split_choices = false;                 ///< --profile-choices: also trace the SAH's alternatives
  /// --frames A-B[:STEP]: the dynamic benchmark (dynamic_bench.h) over these frames of the one --scene's
  /// animation, each frame posed at frame / fps seconds. Unset: the static benchmark.
  std::optional<command_line::FrameRange> frames;
  double fps = 24.0;                                  ///< --fps, with --frames
  std::string animation;                              ///< --animation NAME|INDEX, with --frames; empty: the first
  bool help = false;
};

/// What --frames changes when --methods, --kinds, --sizes or --spp are not given: the issue 15 sweep.
struct DynamicDefaults {
  std::vector<std::string> methods{"afra", "ours", "embree", "embree-refit"};
  std::vector<std::string> kinds{"primary", "diffuse"};
  std::vector<int> sizes{128, 256, 512, 1024, 2048};
  int spp = 1;
};

/// Parses argv[1..] (without the program name). Throws std::invalid_argument naming the bad argument.
BenchOptions parse_bench_options(const std::vector<std::string>& args);

std::string bench_usage();

std::string isa_name(KernelIsa isa);

}  // namespace dacrt::bench
