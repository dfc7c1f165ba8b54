// render(): validation, the effect analysis, the tracer, waves of paths through the wavefront integrator, the
// film and the statistics.
//
// The film: colour is the mean over the spp samples of each pixel (alpha: the fraction of samples whose camera
// ray hit geometry that was not cut away). AOVs: albedo and normal are means over all samples (misses count as
// zero, consistent with the colour's edges); depth is the mean first-hit distance over the samples that hit,
// +inf where none did.

#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "image/image_io.h"
#include "render/camera.h"
#include "render/effects.h"
#include "render/environment.h"
#include "render/lights.h"
#include "render/memory_usage.h"
#include "render/parallel.h"
#include "render/progress_tracker.h"
#include "render/render_with_effects.h"
#include "render/surface.h"
#include "render/wavefront.h"
#include "trace/tracer.h"

namespace dacrt {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void check_range(const char* field, long long value, long long lo, long long hi) {
  if (value < lo || value > hi) {
    throw std::invalid_argument(std::string(field) + ": " + std::to_string(value) + " is outside " +
                                std::to_string(lo) + ".." + std::to_string(hi));
  }
}

void validate_settings(const RenderSettings& s) {
  check_range("width", s.width, 1, 16384);
  check_range("height", s.height, 1, 16384);
  check_range("spp", s.spp, 1, 65536);
  check_range("sample_begin", s.sample_begin, 0, s.spp - 1);
  check_range("sample_count", s.sample_count, 0, s.spp - s.sample_begin);
  check_range("bounces", s.bounces, 0, 64);
  check_range("threads", s.threads, 1, 4096);
  check_range("camera", s.camera, -1, std::numeric_limits<int>::max());
  const std::vector<std::string> methods = tracer_names();
  if (std::find(methods.begin(), methods.end(), s.method) == methods.end()) {
    std::string list;
    for (const std::string& m : methods) list += (list.empty() ? "" : ", ") + m;
    throw std::invalid_argument("method: unknown tracing method '" + s.method + "' (expected one of: " + list + ")");
  }
  if (!is_finite(s.environment) || s.environment.x < 0.f || s.environment.y < 0.f || s.environment.z < 0.f) {
    throw std::invalid_argument("environment: the radiance must be finite and non-negative");
  }
  if (s.max_paths_per_wave < 1) throw std::invalid_argument("max_paths_per_wave: must be at least 1");
  try {
    validate_config(s.dacrt);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("dacrt: ") + e.what());
  }
}

}  // namespace

CameraPose choose_camera(const RenderScene& scene, const RenderSettings& settings) {
  if (settings.camera_pose) {
    if (settings.camera >= 0) throw std::invalid_argument("camera: give an index or a pose, not both");
    return *settings.camera_pose;  // PinholeCamera checks it
  }
  if (settings.camera >= 0) {
    if (size_t(settings.camera) >= scene.cameras.size()) {
      throw std::invalid_argument("camera: index " + std::to_string(settings.camera) + " but the scene has " +
                                  std::to_string(scene.cameras.size()) + " camera(s)");
    }
    return scene.cameras[size_t(settings.camera)];
  }
  if (!scene.cameras.empty()) return scene.cameras.front();
  return frame_bounds(scene.mesh.bounds());
}

namespace {

std::optional<ImageRGBA> load_environment_map(const std::string& path) {
  if (path.empty()) return std::nullopt;
  ImageRGBA map;
  try {
    map = read_image(path);
  } catch (const ImageError& e) {
    throw std::invalid_argument(std::string("environment_map: ") + e.what());
  }
  if (map.width <= 0 || map.height <= 0) throw std::invalid_argument("environment_map: '" + path + "' is empty");
  if (count_nonfinite_pixels(map) != 0) {
    throw std::invalid_argument("environment_map: '" + path + "' has NaN or infinite texels");
  }
  return map;
}

/// Sums of one pixel's samples over all waves, in sample order (so the sums do not depend on the wave size).
struct FilmAccumulator {
  std::vector<double> color;     ///< 3 per pixel
  std::vector<uint32_t> covered;
  std::vector<double> albedo, normal, depth;  ///< with AOVs: 3, 3 and 1 per pixel
  std::vector<uint32_t> depth_count;

  FilmAccumulator(size_t pixels, bool aovs) : color(3 * pixels, 0.0), covered(pixels, 0) {
    if (aovs) {
      albedo.assign(3 * pixels, 0.0);
      normal.assign(3 * pixels, 0.0);
      depth.assign(pixels, 0.0);
      depth_count.assign(pixels, 0);
    }
  }

  void add_wave(const WaveFilm& film, uint64_t first, size_t count, uint64_t pixels, ParallelRunner& parallel) {
    const uint64_t s_first = first / pixels, s_last = (first + count - 1) / pixels;
    const bool aovs = !albedo.empty();
    parallel.for_blocks(pixels, [&](size_t begin, size_t end) {
      // Sample passes outside, pixels inside: the wave's paths are read in order (ids are sample-major), and
      // each pixel still receives its samples in sample order.
      for (uint64_t s = s_first; s <= s_last; ++s) {
        for (size_t p = begin; p < end; ++p) {
          const uint64_t id = s * pixels + p;
          if (id < first || id >= first + count) continue;
          const size_t k = size_t(id - first);
          color[3 * p] += film.radiance[k].x;
          color[3 * p + 1] += film.radiance[k].y;
          color[3 * p + 2] += film.radiance[k].z;
          covered[p] += film.covered[k];
          if (aovs && film.covered[k]) {
            for (int c = 0; c < 3; ++c) {
              albedo[3 * p + c] += film.albedo[k][c];
              normal[3 * p + c] += film.normal[k][c];
            }
            depth[p] += film.depth[k];
            ++depth_count[p];
          }
        }
      }
    });
  }
};

RenderResult run(const RenderScene& scene, const RenderSettings& settings, const EffectSet* given_effects,
                 const ProgressCallback& progress) {
  const auto render_start = Clock::now();
  validate_settings(settings);
  validate_render_scene(scene);
  const std::optional<ImageRGBA> map = load_environment_map(settings.environment_map);
  const Environment given_environment(settings.environment, map ? &*map : nullptr);
  const bool scene_emits = scene_emits_light(scene);
  const bool auto_lit = settings.environment_auto && !scene_emits && given_environment.black();
  const Environment environment = auto_lit ? Environment(Vec3f{1.f, 1.f, 1.f}, nullptr) : given_environment;
  const EffectSet effects = given_effects ? *given_effects : analyze_effects(scene, settings, !environment.black());
  const PinholeCamera camera(choose_camera(scene, settings), settings.width, settings.height);

  RenderResult result;
  RenderStatistics& stats = result.statistics;
  stats.effects = effects.decisions;
  stats.max_depth = effects.max_depth;
  stats.lit_by_auto_environment = auto_lit;
  if (auto_lit) {
    stats.warnings.push_back("nothing in the scene emits light: lit by a constant white environment of radiance 1 "
                             "(environment auto)");
  } else if (!scene_emits && environment.black()) {
    stats.warnings.push_back("nothing in the scene emits light and the environment is black: the image is black "
                             "(set an environment radiance, or environment auto for a white sky)");
  }
  const uint64_t pixels = uint64_t(settings.width) * uint64_t(settings.height);
  // The paths of samples [sample_begin, sample_begin + samples): ids are sample-major, so a range of samples is
  // a range of path ids.
  const int samples = settings.samples_taken();
  const uint64_t first_path = pixels * uint64_t(settings.sample_begin);
  const uint64_t paths = pixels * uint64_t(samples);
  // Ray streams index rays with 32 bits; keep a wave below that whatever max_paths_per_wave says.
  const uint64_t wave_paths = std::min<uint64_t>(settings.max_paths_per_wave, uint64_t(1) << 31);
  const uint64_t waves = (paths + wave_paths - 1) / wave_paths;
  stats.waves = waves;
  ProgressTracker tracker(progress, effects.max_depth, waves, settings.cancel);
  tracker.build();

  TracerOptions options;
  options.dacrt = settings.dacrt;
  options.threads = settings.threads;
  const std::unique_ptr<Tracer> tracer = make_tracer(settings.method, options);
  tracer->set_cancel_flag(settings.cancel);
  tracer->set_scene(scene.mesh);
  throw_if_cancelled(settings.cancel);  // the build may have stopped early: its scene is not to be traced
  stats.build_ms = tracer->build_ms();

  const SurfaceShader shader(scene, SurfaceFeatures{effects.textures, effects.normal_mapping});
  const LightSampler lights(shader, scene.mesh.bounds(), effects.direct_lighting && effects.punctual_lights,
                            effects.direct_lighting && effects.emissive_lights);
  ParallelRunner parallel(settings.threads, settings.cancel);
  const RenderContext context{settings, effects, shader, lights, environment, camera, *tracer, parallel};
  WavefrontIntegrator integrator(context, stats, tracker);

  FilmAccumulator accumulator(size_t(pixels), settings.aovs);
  WaveFilm film;
  for (uint64_t w = 0; w < waves; ++w) {
    const uint64_t first = first_path + w * wave_paths;
    const size_t count = size_t(std::min(wave_paths, first_path + paths - first));
    integrator.render_wave(first, count, w, film);
    const auto start = Clock::now();
    accumulator.add_wave(film, first, count, pixels, parallel);
    stats.shade_ms += ms_since(start);
  }

  const auto start = Clock::now();
  result.color = ImageRGBA(settings.width, settings.height);
  if (settings.aovs) {
    result.albedo = ImageRGBA(settings.width, settings.height);
    result.normal = ImageRGBA(settings.width, settings.height);
    result.depth = ImageRGBA(settings.width, settings.height);
  }
  const double inv_spp = 1.0 / double(samples);
  parallel.for_blocks(size_t(pixels), [&](size_t begin, size_t end) {
    for (size_t p = begin; p < end; ++p) {
      float* c = result.color.pixels.data() + 4 * p;
      for (int k = 0; k < 3; ++k) c[k] = float(accumulator.color[3 * p + k] * inv_spp);
      c[3] = float(double(accumulator.covered[p]) * inv_spp);
      if (!settings.aovs) continue;
      float* a = result.albedo.pixels.data() + 4 * p;
      float* n = result.normal.pixels.data() + 4 * p;
      float* z = result.depth.pixels.data() + 4 * p;
      for (int k = 0; k < 3; ++k) {
        a[k] = float(accumulator.albedo[3 * p + k] * inv_spp);
        n[k] = float(accumulator.normal[3 * p + k] * inv_spp);
      }
      a[3] = n[3] = z[3] = c[3];
      const uint32_t hits = accumulator.depth_count[p];
      z[0] = hits ? float(accumulator.depth[p] / double(hits)) : std::numeric_limits<float>::infinity();
    }
  });
  stats.shade_ms += ms_since(start);

  for (const BounceStatistics& b : stats.bounces) {
    stats.trace_ms += b.trace_ms;
    stats.shade_ms += b.shade_ms;
    stats.rays += b.primary_rays + b.secondary_rays + b.shadow_rays;
  }
  stats.rays_per_second = stats.trace_ms > 0.0 ? double(stats.rays) / (stats.trace_ms * 1e-3) : 0.0;
  stats.nonfinite_pixels = count_nonfinite_pixels(result.color);
  stats.peak_rss_bytes = peak_rss_bytes();
  stats.total_ms = ms_since(render_start);
  tracker.done();
  return result;
}

}  // namespace

RenderResult render(const RenderScene& scene, const RenderSettings& settings, const ProgressCallback& progress) {
  return run(scene, settings, nullptr, progress);
}

RenderResult render_with_effects(const RenderScene& scene, const RenderSettings& settings, const EffectSet& effects,
                                 const ProgressCallback& progress) {
  return run(scene, settings, &effects, progress);
}

}  // namespace dacrt
