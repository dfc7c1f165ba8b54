#include "cli/render_command.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "cli/interrupt.h"
#include "command_line/frame_range.h"
#include "cli/progress_bar.h"
#include "cli/render_estimate.h"
#include "output/job_hash.h"
#include "output/render_output.h"
#include "output/scene_hash.h"
#include "cli/sweep.h"
#include "cli/sweep_report.h"
#include "render/render_statistics_json.h"
#include "render/renderer.h"
#include "scene/animated_gltf_scene.h"
#include "scene/builtin_scenes.h"

namespace dacrt::cli {
namespace {

RenderScene load_scene_with_warnings(const std::string& name_or_path, const RenderSceneOptions& scene_options = {}) {
  RenderScene scene = load_render_scene_any(name_or_path, scene_options);
  for (const std::string& warning : scene.warnings) {
    std::fprintf(stderr, "dacrt-render: warning: %s\n", warning.c_str());
  }
  return scene;
}

/// Read before rendering, so a bad or mis-sized reference fails in a second, not after the render.
ImageRGBA read_reference(const std::string& path, int width, int height) {
  ImageRGBA reference;
  try {
    reference = read_image(path);
  } catch (const ImageError& e) {
    throw ImageError(std::string("--reference: ") + e.what());
  }
  if (reference.width != width || reference.height != height) {
    throw std::invalid_argument("--reference: '" + path + "' is " + std::to_string(reference.width) + "x" +
                                std::to_string(reference.height) + ", the render is " + std::to_string(width) + "x" +
                                std::to_string(height) + " (--width, --height)");
  }
  return reference;
}

std::string seconds(double ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", ms / 1000.0);
  return text;
}

RenderResult render_with_progress(const RenderScene& scene, const RenderSettings& settings, bool verbose,
                                  const std::string& label) {
  ProgressBar bar(stderr, ProgressBar::stderr_is_terminal(), verbose, label);
  RenderResult result = render(scene, settings, [&](const RenderProgress& p) { return bar.update(p); });
  bar.finish("rendered " + scene.name + " with " + settings.method + " in " + seconds(result.statistics.total_ms));
  // Loud, on stderr: a black image with exit status 0 must not pass unnoticed (nothing emits light).
  for (const std::string& warning : result.statistics.warnings) {
    std::fprintf(stderr, "dacrt-render: warning: %s\n", warning.c_str());
  }
  if (result.statistics.nonfinite_pixels > 0) {
    std::fprintf(stderr, "dacrt-render: warning: %llu pixels are NaN or infinite\n",
                 static_cast<unsigned long long>(result.statistics.nonfinite_pixels));
  }
  return result;
}

/// Where the camera is and where it came from, as options the user can edit and pass back (a model whose
/// bounds include a large invisible ground is framed too far away; this is where to start from).
void print_camera(const RenderScene& scene, const RenderSettings& s) {
  const CameraPose pose = choose_camera(scene, s);
  const std::string source = s.camera_pose      ? "as given"
                             : s.camera >= 0    ? "the scene's camera " + std::to_string(s.camera)
                             : !scene.cameras.empty() ? std::string("the scene's first camera")
                                                      : std::string("automatic: framed to fit the scene's bounds");
  std::printf("camera (%s): %s\n", source.c_str(), camera_as_options(pose).c_str());
  std::fflush(stdout);
}

/// Before a render of many samples: two probe renders say how long it will take, printed when that is long.
void print_estimate(const RenderScene& scene, const RenderSettings& s) {
  const std::optional<RenderSettings> small = estimate_probe_settings(s);
  if (!small) return;
  const RenderSettings large = *estimate_probe_settings(s, 4 * kProbeSamples);
  const auto time = [&scene](const RenderSettings& probe) {
    return ProbeTime{job_samples(probe), render(scene, probe).statistics.total_ms / 1000.0};
  };
  const ProbeTime small_time = time(*small), large_time = time(large);
  const double seconds = estimated_seconds(small_time, large_time, job_samples(s));
  if (seconds < kEstimateWorthSayingSeconds) return;
  std::fprintf(stderr,
               "dacrt-render: %.3g samples (%d x %d x %d spp, %d bounces); probes at %d x %d and %d x %d x 1 spp took "
               "%.2f s and %.2f s, so expect about %s (Ctrl-C cancels)\n",
               double(job_samples(s)), s.width, s.height, s.spp, s.bounces, small->width, small->height, large.width,
               large.height, small_time.seconds, large_time.seconds, duration_text(seconds).c_str());
}

/// Writes what was asked for and returns the names written, for the summary.
std::string write_outputs(const RenderOptions& options, const RenderScene& scene, const std::string& hash,
                          const RenderSettings& settings, const RenderResult& result,
                          const std::optional<ImageDifference>& difference, const ImageMetadata& extra = {}) {
  std::string written;
  const auto note = [&](const std::string& path) { written += (written.empty() ? "" : ", ") + path; };
  if (!options.out_path.empty()) {
    ImageMetadata metadata = output::render_metadata(settings, scene.source, hash, result.statistics.total_ms / 1000.0);
    metadata.append(extra);
    output::write_render_exr(options.out_path, result, metadata);
    note(options.out_path);
  }
  if (!options.preview_path.empty()) {
    if (ends_with_ignoring_case(options.preview_path, ".gif")) {
      write_animated_gif(options.preview_path, {result.color}, 1.0, options.preview_exposure, options.preview_view);
    } else {
      write_png_preview(options.preview_path, result.color, options.preview_exposure, options.preview_view);
    }
    note(options.preview_path);
  }
  if (!options.stats_path.empty()) {
    output::write_text_file(options.stats_path, render_report_json(scene, settings, result, difference));
    note(options.stats_path);
  }
  return written;
}

void print_summary(const RenderScene& scene, const RenderSettings& s, const RenderResult& result,
                   const std::optional<ImageDifference>& difference, const std::string& written) {
  const RenderStatistics& st = result.statistics;
  const std::string samples = s.samples_taken() == s.spp
                                  ? std::to_string(s.spp) + " spp"
                                  : "samples [" + std::to_string(s.sample_begin) + ", " +
                                        std::to_string(s.sample_begin + s.samples_taken()) + ") of " +
                                        std::to_string(s.spp) + " spp";
  std::printf("%s (%s, %zu triangles): %dx%d, %s, %d bounces, %s, %d threads\n", scene.name.c_str(),
              scene.source.c_str(), scene.mesh.triangle_count(), s.width, s.height, samples.c_str(), s.bounces,
              s.method.c_str(), s.threads);
  std::printf("  %s: total %s (trace %s, shade %s, build %s), %.2f M rays at %.2f M rays/s, peak %.0f MiB\n",
              s.method.c_str(), seconds(st.total_ms).c_str(), seconds(st.trace_ms).c_str(),
              seconds(st.shade_ms).c_str(), seconds(st.build_ms).c_str(), double(st.rays) / 1e6,
              st.rays_per_second / 1e6, double(st.peak_rss_bytes) / (1024.0 * 1024.0));
  if (difference) {
    std::printf("  vs reference: rmse %.6g, relative mse %.6g, psnr %.2f dB\n", difference->rmse,
                difference->relative_mse, difference->psnr_db);
  }
  if (!written.empty()) std::printf("  wrote %s\n", written.c_str());
  std::fflush(stdout);
}

}  // namespace

namespace {

/// --resume: whether `path` is an EXR this job already wrote for this frame: the same job hash (scene bytes
/// and every setting that changes the image), frame, animation and time, and every sample of it. Anything else
/// there (another job's frame, a part, an unreadable file) is rendered again and overwritten.
bool frame_is_done(const std::string& path, const std::string& job_hash, int frame, const std::string& animation,
                   double time) {
  if (!std::filesystem::exists(path)) return false;
  ImageMetadata metadata;
  try {
    metadata = read_image_metadata(path);
  } catch (const ImageError&) {
    return false;
  }
  // A file holding only some samples (dacrt/sampleBegin > 0 or fewer than spp) is not a finished frame.
  const std::optional<int> begin = metadata.find_int("dacrt/sampleBegin"), count = metadata.find_int("dacrt/sampleCount"),
                           spp = metadata.find_int("dacrt/spp");
  const bool whole = (!begin || *begin == 0) && (!count || !spp || *count == *spp);
  return whole && metadata.find_string("dacrt/jobHash") == job_hash && metadata.find_int("dacrt/frame") == frame &&
         metadata.find_string("dacrt/animation") == animation &&
         metadata.find_float("dacrt/animationTime") == float(time);
}

/// --frames: the file read once (AnimatedGltfScene), then each frame posed at its time and rendered as one
/// job, its outputs named by frame_path(). The range is checked against the animation before the first frame
/// is rendered. A --preview ending in .gif without #### is one animated GIF of the whole sequence.
int run_frames(const RenderOptions& options) {
  const FrameOptions& f = options.frames;
  if (!output::is_gltf_path(options.scene)) {
    throw std::invalid_argument("--frames: the built-in scene '" + (options.scene.empty() ? std::string("cornell") : options.scene) +
                                "' has no animation (frames need a .gltf or .glb file with one)");
  }
  AnimatedGltfScene animated(options.scene, f.animation);
  for (const std::string& warning : animated.scene().warnings) {
    std::fprintf(stderr, "dacrt-render: warning: %s\n", warning.c_str());
  }
  const std::string name = animated.animation_label();
  command_line::check_frames_within("--frames", f, f.fps, animated.animation().end, name);
  const bool sequence_gif = is_sequence_gif(options.preview_path);
  std::vector<ImageRGBA> gif_frames;
  // The file's bytes do not change between frames (it was read once), so neither does its hash.
  const std::string hash = output::scene_hash(options.scene, animated.scene());
  // Without a camera of the scene's or the user's, the camera that frames the first frame stays for all of
  // them: one framed anew per frame would follow the animation's bounds and shake. (Chosen before any frame is
  // skipped, so that a resumed sequence frames its frames as the first run did.)
  RenderSettings settings = options.settings;
  if (!settings.camera_pose && animated.scene().cameras.empty()) {
    const RenderScene& first = animated.pose(f.framing_frame.value_or(f.first) / f.fps);
    settings.camera_pose = choose_camera(first, settings);
    print_camera(first, settings);
  }
  const std::string job = output::job_hash(settings, hash);
  for (const int frame : f.frames()) {
    const double time = frame / f.fps;
    RenderOptions one = options;
    one.settings = settings;
    one.out_path = frame_path(options.out_path, frame);
    one.stats_path = frame_path(options.stats_path, frame);
    one.preview_path = sequence_gif ? std::string() : frame_path(options.preview_path, frame);
    if (f.resume && frame_is_done(one.out_path, job, frame, name, time)) {
      std::printf("frame %d: done already (%s), skipped\n", frame, one.out_path.c_str());
      std::fflush(stdout);
      if (sequence_gif) gif_frames.push_back(read_image(one.out_path));
      continue;
    }
    std::printf("frame %d (t = %.4g s of animation %s)\n", frame, time, name.c_str());
    std::fflush(stdout);
    const RenderScene& scene = animated.pose(time);
    RenderResult result = render_with_progress(scene, one.settings, options.progress, "dacrt-render:");
    const std::string written =
        write_outputs(one, scene, hash, one.settings, result, std::nullopt, output::frame_metadata(frame, time, name));
    if (sequence_gif) gif_frames.push_back(std::move(result.color));
    print_summary(scene, one.settings, result, std::nullopt, written);
  }
  if (sequence_gif) {
    // Shown at the rate the frames sample the animation, so the GIF plays in the animation's own time.
    write_animated_gif(options.preview_path, gif_frames, f.fps / f.step, options.preview_exposure, options.preview_view);
    std::printf("wrote %s (%zu frames at %.4g fps)\n", options.preview_path.c_str(), gif_frames.size(), f.fps / f.step);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int run_render(const RenderOptions& options) {
  if (options.frames.enabled) return run_frames(options);
  const RenderSettings& settings = options.settings;
  std::optional<ImageRGBA> reference;
  if (!options.reference_path.empty()) {
    reference = read_reference(options.reference_path, settings.width, settings.height);
  }
  const RenderScene scene = load_scene_with_warnings(options.scene);
  // Hashed right after loading, so the hash describes the bytes that were rendered even if the file changes later.
  const std::string hash = output::scene_hash(options.scene, scene);
  print_camera(scene, settings);
  print_estimate(scene, settings);
  const RenderResult result = render_with_progress(scene, settings, options.progress, "dacrt-render:");
  std::optional<ImageDifference> difference;
  if (reference) difference = compare_images(result.color, *reference);
  const std::string written = write_outputs(options, scene, hash, settings, result, difference);
  print_summary(scene, settings, result, difference, written);
  return 0;
}

int run_sweep_command(const RenderOptions& options) {
  const SweepOptions& sweep = options.sweep;
  ImageRGBA reference;
  SweepReference info;
  std::optional<RenderScene> scene;
  if (!options.reference_path.empty()) {
    reference = read_reference(options.reference_path, options.settings.width, options.settings.height);
    info.file = options.reference_path;
    scene = load_scene_with_warnings(options.scene);
  } else {
    scene = load_scene_with_warnings(options.scene);
    const std::string hash = output::scene_hash(options.scene, *scene);
    const RenderSettings reference_settings = sweep_reference_settings(options.settings, sweep);
    RenderResult result = render_with_progress(*scene, reference_settings, options.progress, "dacrt-render: reference");
    info.method = reference_settings.method;
    info.spp = reference_settings.spp;
    info.bounces = reference_settings.bounces;
    info.total_ms = result.statistics.total_ms;
    const std::string written = write_outputs(options, *scene, hash, reference_settings, result, std::nullopt);
    if (!written.empty()) std::fprintf(stderr, "dacrt-render: reference written to %s\n", written.c_str());
    reference = std::move(result.color);
  }
  const SweepResult table = run_sweep(
      *scene, options.settings, sweep, reference, info,
      [](const std::string& line) { std::fprintf(stderr, "dacrt-render: sweep %s\n", line.c_str()); },
      [] { return !interrupt_requested(); });
  for (const std::string& path : sweep.outputs) {
    output::write_text_file(path, ends_with_ignoring_case(path, ".json") ? sweep_json(table) : sweep_csv(table));
  }
  std::printf("%s: %zu renders (%zu spp values x %d bounce settings x %zu methods) against a %s reference\n",
              scene->name.c_str(), table.rows.size(), sweep_spp_series(sweep.spp_max).size(), sweep.bounces_max + 1,
              sweep.methods.size(),
              info.file.empty() ? (std::to_string(info.spp) + " spp " + info.method).c_str() : info.file.c_str());
  std::printf("%-7s %6s %8s %11s %11s %11s %12s %9s\n", "method", "spp", "bounces", "total_ms", "trace_ms",
              "shade_ms", "rmse", "psnr_db");
  for (const SweepRow& r : table.rows) {
    std::printf("%-7s %6d %8d %11.1f %11.1f %11.1f %12.6g %9.2f\n", r.method.c_str(), r.spp, r.bounces, r.total_ms,
                r.trace_ms, r.shade_ms, r.error.rmse, r.error.psnr_db);
  }
  for (const std::string& path : sweep.outputs) std::printf("wrote %s\n", path.c_str());
  std::fflush(stdout);
  return 0;
}

}  // namespace dacrt::cli
