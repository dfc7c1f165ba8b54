#pragma once
// The ray workloads of one scene at one image size: the camera rays, and the secondary streams derived from
// where they hit (the seed paper's columns are primary, secondary and path-tracing rays).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rays/ray_stream.h"
#include "scene/loaded_scene.h"
#include "trace/tracer.h"

namespace dacrt::bench {

class BenchStreams {
 public:
  /// Generates size x size x spp camera rays from the scene's camera.
  BenchStreams(const LoadedScene& scene, int size, int spp, uint64_t seed);

  /// The stream for `kind` ("primary", "secondary" = mirror, "diffuse"). A secondary kind first traces the
  /// camera rays once with `primary_tracer` (kept for every later kind at this size), then derives one ray per
  /// hit. The reference stays valid until the next call.
  const RayStream& stream(const std::string& kind, Tracer& primary_tracer);

  /// Camera rays that hit something, once a secondary kind has been asked for.
  std::optional<size_t> primary_hit_count() const;

  /// For each ray of the last stream: the triangle it starts from (the primary hit it continues), or
  /// HitStream::kNoHit for camera rays. Lets --explain-mismatches tell a self-hit from another hit.
  std::vector<uint32_t> origin_triangles(const std::string& kind) const;

 private:
  const LoadedScene& scene_;
  uint64_t seed_;
  RayStream primary_;
  std::optional<HitStream> primary_hits_;
  RayStream derived_;
  std::vector<uint32_t> derived_parent_;  // primary ray index of each derived ray
};

}  // namespace dacrt::bench
