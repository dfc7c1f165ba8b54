#include "dynamic_summary.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "bench_methods.h"

namespace dacrt::bench {
namespace {

/// The lower median, as the warm times are: a value that was measured.
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[(v.size() - 1) / 2];
}

template <typename T>
void add_unique(std::vector<T>& list, const T& item) {
  if (std::find(list.begin(), list.end(), item) == list.end()) list.push_back(item);
}

}  // namespace

std::vector<DynamicMedian> dynamic_medians(const DynamicRun& run) {
  using Key = std::tuple<std::string, int, std::string>;
  std::vector<Key> order;
  std::map<Key, std::vector<const BenchResult*>> by_key;
  std::vector<double> updates;
  for (const FrameMeasurement& f : run.frames) {
    updates.push_back(f.update_ms);
    for (const BenchResult& r : f.results) {
      const Key key{r.kind, r.size, r.method};
      add_unique(order, key);
      by_key[key].push_back(&r);
    }
  }
  std::stable_sort(order.begin(), order.end(), [](const Key& a, const Key& b) {
    return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
  });
  std::vector<DynamicMedian> out;
  for (const Key& key : order) {
    DynamicMedian m;
    std::tie(m.kind, m.size, m.method) = key;
    std::vector<double> rays, build, trace, cold, frame, cold_frame;
    for (const BenchResult* r : by_key[key]) {
      rays.push_back(double(r->rays));
      build.push_back(r->build_ms);
      trace.push_back(r->trace_ms);
      cold.push_back(r->cold_ms);
      frame.push_back(frame_ms(*r, true));
      cold_frame.push_back(frame_ms(*r, false));
      m.mismatches += r->mismatches;
    }
    m.rays = median(rays);
    m.rays_per_triangle = run.triangles > 0 ? m.rays / double(run.triangles) : 0;
    m.update_ms = median(updates);
    m.build_ms = median(build);
    m.trace_ms = median(trace);
    m.cold_trace_ms = median(cold);
    m.frame_ms = median(frame);
    m.cold_frame_ms = median(cold_frame);
    out.push_back(m);
  }
  return out;
}

std::vector<DynamicCrossover> dynamic_crossovers(const std::vector<DynamicMedian>& medians) {
  std::vector<std::string> kinds, dacrt, embree;
  for (const DynamicMedian& m : medians) {
    add_unique(kinds, m.kind);
    add_unique(is_dacrt_method(m.method) ? dacrt : embree, m.method);
  }
  std::vector<DynamicCrossover> out;
  for (const std::string& kind : kinds) {
    for (const std::string& d : dacrt) {
      for (const std::string& e : embree) {
        for (const bool warm : {true, false}) {
          std::vector<CrossoverPoint> points;
          for (const DynamicMedian& a : medians) {
            if (a.kind != kind || a.method != d || a.rays <= 0) continue;
            for (const DynamicMedian& b : medians) {
              if (b.kind == kind && b.size == a.size && b.method == e) {
                points.push_back({a.rays_per_triangle, warm ? a.frame_ms : a.cold_frame_ms,
                                  warm ? b.frame_ms : b.cold_frame_ms});
              }
            }
          }
          if (points.empty()) continue;
          DynamicCrossover c{kind, d, e, warm, find_crossover(points), ""};
          c.statement = crossover_statement(c.crossover);
          out.push_back(c);
        }
      }
    }
  }
  return out;
}

}  // namespace dacrt::bench
