#pragma once
// One method traced on one stream and measured (cold, then warm), and its hits compared with the reference
// method's: shared by the static benchmark (bench_runner.h) and the dynamic one (dynamic_bench.h).

#include <string>
#include <vector>

#include "bench_result.h"
#include "hit_comparison.h"
#include "rays/ray_stream.h"
#include "trace/tracer.h"

namespace dacrt::bench {

/// The hits of the first DACRT method are the reference: DACRT is exact (closest hit, ties to the lower
/// triangle), so every other DACRT variant must reproduce them ray for ray; Embree may differ on ties and edges.
std::string reference_method(const std::vector<std::string>& methods);

/// Traces `rays` once cold and `repeat` times warm on `tracer` and measures it (the times, the hits, the
/// memory; see the .cpp for what each measures). `hits` holds the last call's hits.
BenchResult measure(Tracer& tracer, const RayStream& rays, int repeat, HitStream& hits);

/// Whether comparing these hits needs the double-precision oracle: some ray hits different triangles on both sides.
bool triangles_differ(const HitStream& reference, const HitStream& hits);

/// Copies the five verdict counts into the result.
void store_counts(const HitCounts& c, BenchResult& r);

/// Every method's cold call must find the memory system in the same state: the first large allocation of a
/// stream's size cost the first method up to 3x the setup of the next (Sibenik 2048^2: 810 ms against 264 ms),
/// as the kernel assembled fresh huge pages. So a buffer of the records' size is touched and freed first, untimed.
void prime_memory_for(const RayStream& rays);

}  // namespace dacrt::bench
