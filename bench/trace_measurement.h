#pragma once
// One method traced on one stream and measured (cold, then warm), and its hits compared with the reference
// method's: shared by the static benchmark (bench_runner.h) and the dynamic one (dynamic_bench.h).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bench_options.h"
#include "bench_result.h"
#include "double_oracle.h"
#include "hit_comparison.h"
#include "rays/ray_stream.h"
#include "trace/tracer.h"

namespace dacrt::bench {

/// The hits of the first DACRT method are the reference: DACRT is exact (closest hit, ties to the lower
/// triangle), so every other DACRT variant must reproduce them ray for ray; Embree may differ on ties and edges.
std::string reference_method(const std::vector<std::string>& methods);

/// The methods in the order they run on every stream: the reference first, so that every other method is
/// compared as soon as it finishes, then the others as given.
std::vector<std::string> reference_first(const std::vector<std::string>& methods);

/// The tracers' options from the command line: threads, ISA, DACRT parameters, chunks, profiling.
TracerOptions tracer_options_for(const BenchOptions& options);

/// Traces `rays` once cold and `repeat` times warm on `tracer` and measures it (the times, the hits, the
/// memory; see the .cpp for what each measures). `hits` holds the last call's hits.
BenchResult measure(Tracer& tracer, const RayStream& rays, int repeat, HitStream& hits);

/// Whether comparing these hits needs the double-precision oracle: some ray hits different triangles on both sides.
bool triangles_differ(const HitStream& reference, const HitStream& hits);

/// Copies the five verdict counts into the result.
void store_counts(const HitCounts& c, BenchResult& r);

/// Fills in what `r` measured: the scene (its name, file and triangle count), the stream (size, options.spp,
/// kind), the method, options.threads, and the build time of the method's tracer for this scene.
void label_result(BenchResult& r, const std::string& scene, const std::optional<std::string>& scene_file,
                  uint64_t triangles, int size, const std::string& kind, const std::string& method,
                  const BenchOptions& options, double build_ms);

/// Compares `hits` with the reference method's and stores the verdict counts in `r` (with r.reference). The
/// oracle is asked for only where some ray hits different triangles on both sides (it costs 120 bytes per
/// triangle to build).
void compare_with_reference(const RayStream& rays, const HitStream& reference_hits, const HitStream& hits,
                            const std::string& reference, const std::function<const DoubleOracle&()>& oracle,
                            const HitTolerance& tolerance, BenchResult& r);

/// Every method's cold call must find the memory system in the same state: the first large allocation of a
/// stream's size cost the first method up to 3x the setup of the next (Sibenik 2048^2: 810 ms against 264 ms),
/// as the kernel assembled fresh huge pages. So a buffer of the records' size is touched and freed first, untimed.
void prime_memory_for(const RayStream& rays);

}  // namespace dacrt::bench
