#include "crossover.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dacrt::bench {
namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0; }

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

}  // namespace

Crossover find_crossover(std::vector<CrossoverPoint> points) {
  if (points.empty()) throw std::invalid_argument("crossover: no points");
  for (const CrossoverPoint& p : points) {
    if (!positive_finite(p.rays_per_triangle) || !positive_finite(p.dacrt_ms) || !positive_finite(p.embree_ms)) {
      throw std::invalid_argument("crossover: rays per triangle and times must be finite and positive");
    }
  }
  std::sort(points.begin(), points.end(),
            [](const CrossoverPoint& a, const CrossoverPoint& b) { return a.rays_per_triangle < b.rays_per_triangle; });
  Crossover c;
  c.min_rays_per_triangle = points.front().rays_per_triangle;
  c.max_rays_per_triangle = points.back().rays_per_triangle;
  // y = log(t_dacrt / t_embree): negative where DACRT is faster.
  const auto y = [](const CrossoverPoint& p) { return std::log(p.dacrt_ms / p.embree_ms); };
  const auto faster = [&](const CrossoverPoint& p) { return y(p) < 0; };
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const CrossoverPoint& a = points[i];
    const CrossoverPoint& b = points[i + 1];
    if (a.rays_per_triangle == b.rays_per_triangle) throw std::invalid_argument("crossover: two points at one count");
    if (faster(a) == faster(b)) continue;
    const double xa = std::log(a.rays_per_triangle), xb = std::log(b.rays_per_triangle);
    const double ya = y(a), yb = y(b);
    // ya != yb: they lie on either side of 0 (or one is 0 exactly).
    const double x = xa + (0 - ya) * (xb - xa) / (yb - ya);
    c.crossings.push_back({std::exp(x), faster(a)});
  }
  if (c.crossings.empty()) {
    c.dacrt_faster_everywhere = faster(points.front());
    c.dacrt_faster_nowhere = !c.dacrt_faster_everywhere;
  }
  return c;
}

std::string crossover_statement(const Crossover& c) {
  const std::string range =
      " (" + number(c.min_rays_per_triangle) + "-" + number(c.max_rays_per_triangle) + " rays per triangle)";
  if (c.crossings.empty()) {
    return std::string(c.dacrt_faster_everywhere ? "DACRT faster at every size measured" : "DACRT faster at none") +
           range;
  }
  std::string text;
  for (const Crossing& x : c.crossings) {
    text += (text.empty() ? "" : "; ") + std::string("DACRT faster ") + (x.dacrt_faster_below ? "below " : "above ") +
            number(x.rays_per_triangle) + " rays per triangle";
  }
  return text;
}

}  // namespace dacrt::bench
