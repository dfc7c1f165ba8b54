#include "dynamic_bench.h"

#include <chrono>
#include <iomanip>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "animated_scene_poser.h"
#include "bench_methods.h"
#include "bench_streams.h"
#include "double_oracle.h"
#include "hit_comparison.h"
#include "scene/loaded_scene.h"
#include "scene_naming.h"
#include "trace_measurement.h"

namespace dacrt::bench {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

/// Checks one result against the reference and says so in the log when it differs: DACRT methods must be
/// identical, Embree's may differ on ties and rounding but not by mismatches.
void check_agreement(const BenchResult& r, const std::string& reference, int frame, DynamicRun& run,
                     std::ostream& log) {
  if (r.reference.empty()) return;
  const uint64_t not_identical = r.t_ulp_differences + r.t_mismatches + r.ties + r.mismatches;
  const std::string where = "frame " + std::to_string(frame) + " " + std::to_string(r.size) + " " + r.kind;
  if (is_dacrt_method(r.method) && is_dacrt_method(reference) && not_identical > 0) {
    ++run.dacrt_disagreements;
    log << "!!!!!!!! WARNING: " << r.method << " and " << reference << " disagree on " << where << ": "
        << not_identical << " of " << r.rays << " rays. DACRT methods must agree exactly. !!!!!!!!\n";
  } else if (!is_dacrt_method(r.method) && r.mismatches + r.t_mismatches > 0) {
    ++run.embree_mismatches;
    log << "WARNING: " << r.method << " and " << reference << " disagree on " << where << ": " << r.mismatches
        << " mismatches, " << r.t_mismatches << " t mismatches of " << r.rays << " rays\n";
  }
}

}  // namespace

double frame_ms(const BenchResult& r, bool warm) { return r.build_ms + (warm ? r.trace_ms : r.cold_ms); }

DynamicRun run_dynamic_benchmark(const BenchOptions& options, std::ostream& log) {
  if (!options.frames) throw std::invalid_argument("run_dynamic_benchmark: no --frames");
  const std::string& path = options.scenes.at(0);
  AnimatedScenePoser poser(path, options.animation, *options.frames, options.fps);
  DynamicRun run;
  run.scene = label_scenes({path}).front().name;
  run.scene_file = path;
  run.animation = poser.animation_label();
  run.fps = options.fps;

  const TracerOptions tracer_options = tracer_options_for(options);
  const std::string reference = reference_method(options.methods);
  const std::vector<std::string> order = reference_first(options.methods);
  // One tracer per method for the whole sequence, as a renderer holds one: embree-refit can only refit a scene
  // it still has, and the others get the same chance to reuse what they keep.
  std::map<std::string, std::unique_ptr<Tracer>> tracers;
  for (const std::string& m : order) tracers[m] = make_bench_tracer(m, tracer_options);
  const HitTolerance tolerance;

  log << "dynamic benchmark: " << path << ", animation " << run.animation << " (" << poser.animation().start
      << "-" << poser.animation().end << " s), frames " << options.frames->first << "-" << options.frames->last
      << ":" << options.frames->step << " at " << options.fps << " fps\n";
  for (const int frame : options.frames->frames()) {
    FrameMeasurement f;
    f.frame = frame;
    f.time_s = frame / options.fps;
    const auto pose_start = std::chrono::steady_clock::now();
    const TriangleMesh& posed = poser.pose(f.time_s);
    f.update_ms = ms_since(pose_start);
    // BenchStreams derives secondary rays from a LoadedScene: the posed mesh seen through the first frame's camera.
    LoadedScene scene{run.scene, posed, poser.camera(), false};
    run.triangles = scene.mesh.triangle_count();
    std::map<std::string, double> build_ms;
    for (const std::string& m : order) {
      tracers[m]->set_scene(scene.mesh);
      build_ms[m] = tracers[m]->build_ms();
    }
    log << "frame " << frame << " (t = " << f.time_s << " s): " << run.triangles << " triangles, update "
        << std::fixed << std::setprecision(1) << f.update_ms << " ms, build";
    for (const std::string& m : order) log << " " << m << " " << build_ms[m];
    log << " ms\n" << std::defaultfloat;
    // Secondary rays start where the camera rays hit this frame's mesh; an Embree of its own finds them, untimed,
    // so that no measured tracer traces anything before its cold call.
    std::unique_ptr<Tracer> primary_tracer = make_bench_tracer("embree", tracer_options);
    primary_tracer->set_scene(scene.mesh);
    std::optional<DoubleOracle> oracle;  // built on first need, for this frame's triangles
    const auto get_oracle = [&]() -> const DoubleOracle& {
      if (!oracle) oracle.emplace(scene.mesh);
      return *oracle;
    };
    for (const int size : options.sizes) {
      BenchStreams streams(scene, size, options.spp, options.seed);
      for (const std::string& kind : options.kinds) {
        const RayStream& rays = streams.stream(kind, *primary_tracer);
        prime_memory_for(rays);
        HitStream reference_hits, hits;
        for (const std::string& method : order) {
          BenchResult r = measure(*tracers[method], rays, options.repeat, hits);
          label_result(r, run.scene, path, run.triangles, size, kind, method, options, build_ms[method]);
          if (method == reference) {
            reference_hits = std::move(hits);
          } else {
            compare_with_reference(rays, reference_hits, hits, reference, get_oracle, tolerance, r);
          }
          log << "  frame " << frame << " " << size << " " << std::left << std::setw(8) << kind << " "
              << std::setw(13) << method << std::right << std::fixed << std::setprecision(1) << " build "
              << r.build_ms << " + trace " << r.trace_ms << " ms warm (cold " << r.cold_ms << "), " << r.rays
              << " rays, " << r.hits << " hits";
          if (!r.reference.empty()) log << "; vs " << reference << ": " << r.mismatches << " mismatches";
          log << "\n" << std::defaultfloat;
          check_agreement(r, reference, frame, run, log);
          log.flush();
          f.results.push_back(std::move(r));
        }
      }
    }
    run.frames.push_back(std::move(f));
  }
  return run;
}

}  // namespace dacrt::bench
