#pragma once
// The dynamic benchmark (dacrt-bench --frames, issue 15): one animated glTF scene posed frame after frame, and
// per frame each method's build (DACRT: none to speak of; embree: a new BVH; embree-refit: the first frame's
// BVH refitted) and trace of the same ray streams, with every method's hits checked against the reference's.
// DACRT keeps no acceleration structure, so a moving scene costs it nothing extra (Mora 2011; Áfra 2012).

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_result.h"

namespace dacrt::bench {

/// One frame: its pose (the update, shared by every method) and each (size, kind, method)'s measurement.
/// A result's build_ms is this frame's set_scene on the method's tracer, which lives from frame to frame as a
/// renderer's would; its cold time is the first trace of the stream after that build, warm the median of the
/// --repeat traces after it.
struct FrameMeasurement {
  int frame = 0;
  double time_s = 0;     ///< frame / fps
  double update_ms = 0;  ///< posing the scene at time_s: node transforms, skins, morph targets
  std::vector<BenchResult> results;
};

struct DynamicRun {
  std::string scene;                 ///< as scene_naming.h names it
  std::string scene_file;            ///< the path as given
  std::string animation;             ///< "0 'Walk'"
  double fps = 24;
  uint64_t triangles = 0;
  std::vector<FrameMeasurement> frames;
  size_t dacrt_disagreements = 0;    ///< DACRT results not identical to the reference's (expected: none)
  size_t embree_mismatches = 0;      ///< Embree results with mismatches (hit_comparison.h), reported, not failed
};

/// Runs options.frames (which must be set) on options.scenes[0]. Progress and warnings go to `log`. Throws
/// std::invalid_argument for frames past the animation's end, SceneError for a bad file.
DynamicRun run_dynamic_benchmark(const BenchOptions& options, std::ostream& log);

/// A result's frame time for a method: its build plus its trace (the update is the same for every method).
double frame_ms(const BenchResult& r, bool warm);

}  // namespace dacrt::bench
