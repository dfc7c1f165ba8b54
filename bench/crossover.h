#pragma once
// The crossover of a dynamic scene: the rays per frame, per triangle, below which a DACRT method's frame (build
// + trace) is cheaper than Embree's. DACRT keeps no acceleration structure, so its frame costs only the trace,
// which grows with the rays; Embree pays a build (or refit) per frame whatever the rays, then traces faster
// (Mora 2011 and Áfra 2012 argue the point; issue 15 measures it).
//
// From a sweep of ray counts: where the sign of the time difference changes between two neighbouring counts,
// the crossing is interpolated linearly in log space, log(t_dacrt / t_embree) against log(rays / triangles),
// since both times grow about as a power of the rays.

#include <string>
#include <vector>

namespace dacrt::bench {

/// One measured ray count: the frame's time for both methods (any unit, the same for both; > 0).
struct CrossoverPoint {
  double rays_per_triangle = 0;
  double dacrt_ms = 0;
  double embree_ms = 0;
};

struct Crossing {
  double rays_per_triangle = 0;  ///< where the interpolated times are equal
  bool dacrt_faster_below = true;  ///< DACRT is faster at the smaller counts of this crossing
};

struct Crossover {
  std::vector<Crossing> crossings;  ///< in increasing ray count; empty: one method is faster throughout
  bool dacrt_faster_everywhere = false;  ///< only meaningful when crossings is empty
  bool dacrt_faster_nowhere = false;     ///< only meaningful when crossings is empty
  double min_rays_per_triangle = 0, max_rays_per_triangle = 0;  ///< the range measured
};

/// Throws std::invalid_argument for no points, a count or a time that is not finite and positive, or two
/// points at the same count. The points may come in any order. Equal times count as "DACRT not faster".
Crossover find_crossover(std::vector<CrossoverPoint> points);

/// "DACRT faster below 2.31 rays per triangle", "DACRT faster at every size measured (0.27-68 rays per
/// triangle)", "DACRT faster at none ..."; several crossings are joined with "; ".
std::string crossover_statement(const Crossover& crossover);

}  // namespace dacrt::bench
