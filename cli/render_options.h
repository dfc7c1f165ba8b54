#pragma once
// The command line of dacrt-render: the scene, the job (RenderSettings), the files to write, and the sweep.

#include <optional>
#include <string>
#include <vector>

#include "command_line/frame_range.h"
#include "image/tone_map.h"
#include "render/render_settings.h"

namespace dacrt::cli {

/// --sweep: renders one reference, then every (method, bounces, spp) of the series, and tabulates error vs time.
struct SweepOptions {
  bool enabled = false;
  int spp_max = 0;                   ///< the series is 1, 2, 4, ... up to this (and this); 0 until resolved
  int bounces_max = -1;              ///< bounces 0 ... this; -1 until resolved
  std::vector<std::string> methods;  ///< the reference is rendered with the first
  int reference_spp = 0;             ///< samples of the reference; default 16 * spp_max
  int repeat = 1;                    ///< renders per row; the fastest one's times are reported (images are equal)
  std::vector<std::string> outputs;  ///< .csv and/or .json files for the table
};

/// --frames A-B[:STEP]: an animated glTF file rendered at frames A, A+STEP, ... B, frame n at time n / fps
/// seconds of the chosen animation; every output path's run of '#' becomes the zero-padded frame number.
struct FrameOptions : command_line::FrameRange {  // first, last, step and frames() (command_line/frame_range.h)
  bool enabled = false;
  double fps = 24.0;
  std::string animation;  ///< a name or an index; empty: the first
  /// --framing-frame: the frame whose pose an automatic camera frames (unset: the first of the range).
  std::optional<int> framing_frame;
  /// --resume: a frame whose --out EXR already holds it, rendered by this same job, is not rendered again.
  bool resume = false;
};

/// `pattern` with its first run of '#' replaced by `frame`, zero-padded to the run's length (frame.####.exr ->
/// frame.0012.exr); unchanged when it has none.
std::string frame_path(const std::string& pattern, int frame);
/// Whether `text` ends in `suffix`, ASCII letters compared without case (file extensions).
bool ends_with_ignoring_case(const std::string& text, const std::string& suffix);
/// A --preview that names one animated GIF of a whole --frames sequence: it ends in .gif (any case) and has no
/// '#' for a frame number. (Without --frames, or with ####, a .gif preview holds one frame.)
bool is_sequence_gif(const std::string& path);

struct RenderOptions {
  std::string scene;           ///< file or built-in name; empty: the built-in Cornell box
  RenderSettings settings;     ///< threads resolved: 0 (the default) becomes the number of logical CPUs
  std::string out_path;        ///< .exr; with --sweep: the reference image
  std::string stats_path;      ///< JSON statistics (schema in the README); with --sweep: the reference's
  std::string preview_path;    ///< .png, tone-mapped
  float preview_exposure = 0;  ///< stops, applied before the view transform
  ViewTransform preview_view = ViewTransform::standard;  ///< --view
  std::string reference_path;  ///< .exr to compare against; with --sweep: used instead of rendering one
  bool progress = false;       ///< show progress on stderr even when it is not a terminal
  /// Jobs above the server's default limits (render/job_limits.h) are refused unless one of these says otherwise.
  bool allow_large = false;    ///< --allow-large: only the renderer's own maxima apply
  uint64_t max_samples = 0;    ///< --max-samples N: width * height * spp up to N; 0: the default limit
  SweepOptions sweep;
  FrameOptions frames;
  bool help = false;
  bool version = false;
};

/// Parses argv[1..] (with CLI11). Throws std::invalid_argument whose message names the bad argument and what is
/// wrong with it (the allowed range, the limit and the option that raises it). Checks only the arguments
/// themselves; check_paths() looks at the file system. --eye/--target/--up/--fov fill settings.camera_pose.
RenderOptions parse_render_options(const std::vector<std::string>& args);

/// Before anything is rendered: every input file exists and every output's folder does, so that a long render
/// never ends in "cannot write". Throws std::invalid_argument naming the option.
void check_paths(const RenderOptions& options);

/// The spp values of a sweep: 1, 2, 4, ... below spp_max, then spp_max.
std::vector<int> sweep_spp_series(int spp_max);

/// The pose as dacrt-render options: "--eye X,Y,Z --target X,Y,Z --up X,Y,Z --fov DEG", every number with the
/// digits that read back as the same float, so the same options give the same camera bit for bit.
std::string camera_as_options(const CameraPose& pose);

/// The --help text: every option with its range and its true default.
std::string render_usage();

}  // namespace dacrt::cli
