#include "report_profile.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace dacrt::bench {
namespace {

std::string band_label(int band) {
  const int lo = band * 4;
  return band + 1 == kDepthBands ? std::to_string(lo) + "+" : std::to_string(lo) + "-" + std::to_string(lo + 3);
}

std::string fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

nlohmann::json split_work_json(const TraceProfile& p, const SplitWork& w) {
  return {{"ms", p.ms(w.cycles)}, {"box_tests", w.box_tests}, {"swaps", w.swaps}, {"triangle_tests", w.triangle_tests}};
}

}  // namespace

nlohmann::json profile_json(const TraceProfile& p) {
  nlohmann::json phases = nlohmann::json::object();
  for (int ph = 0; ph < kTracePhases; ++ph) {
    const PhaseCounter total = p.total(TracePhase(ph));
    if (total.calls == 0) continue;
    nlohmann::json by_depth = nlohmann::json::array();
    for (int b = 0; b < kDepthBands; ++b) by_depth.push_back(p.ms(p.phases[ph][b].cycles));
    const double ms = p.ms(total.cycles);
    phases[std::string(trace_phase_name(TracePhase(ph)))] = {
        {"ms", ms}, {"calls", total.calls}, {"items", total.items}, {"swaps", total.swaps},
        {"ns_per_item", total.items ? ms * 1e6 / double(total.items) : 0.0}, {"by_depth_ms", by_depth}};
  }
  nlohmann::json bands = nlohmann::json::array();
  for (int b = 0; b < kDepthBands; ++b) bands.push_back(band_label(b));
  return {{"phases", phases},
          {"depth_bands", bands},
          {"alpha_histogram", p.alpha_histogram},
          {"sampled_splits", p.sampled_splits},
          {"splits_unlike_sah", p.splits_unlike_sah},
          {"predicted_triangle_tests_saved", p.predicted_tests_saved},
          {"sampled_orders", p.sampled_orders},
          {"orders_unlike_first_ray", p.orders_unlike_first_ray},
          {"skip_decisions", p.skip_decisions},
          {"skips", p.skips},
          {"split_choices",
           {{"nodes", p.split_choices.nodes},
            {"rays", p.split_choices.rays},
            {"chosen", split_work_json(p, p.split_choices.chosen)},
            {"sah", split_work_json(p, p.split_choices.sah)}}}};
}

void print_profiles(const std::vector<BenchResult>& results, std::ostream& out) {
  for (const BenchResult& r : results) {
    if (!r.stats.profile) continue;
    const TraceProfile& p = *r.stats.profile;
    out << "\nprofile " << r.scene << " " << r.size << "^2 " << r.kind << " " << r.method << ": traverse "
        << fixed(r.stats.traverse_ms, 1) << " ms, setup " << fixed(r.stats.setup_ms, 1) << " ms (one run)\n";
    std::string header = "  phase              ms      %       calls           items   ns/item  swaps";
    out << header << "  | ms by depth";
    for (int b = 0; b < kDepthBands; ++b) out << "  " << band_label(b);
    out << "\n";
    double total_ms = 0;
    for (int ph = 0; ph < kTracePhases; ++ph) total_ms += p.ms(p.total(TracePhase(ph)).cycles);
    for (int ph = 0; ph < kTracePhases; ++ph) {
      const PhaseCounter t = p.total(TracePhase(ph));
      if (t.calls == 0) continue;
      const double ms = p.ms(t.cycles);
      char line[256];
      std::snprintf(line, sizeof line, "  %-15s %8.1f %6.1f %11llu %15llu %9.2f %6s", trace_phase_name(TracePhase(ph)).data(),
                    ms, total_ms > 0 ? 100.0 * ms / total_ms : 0.0, (unsigned long long)t.calls,
                    (unsigned long long)t.items, t.items ? ms * 1e6 / double(t.items) : 0.0,
                    t.swaps ? (fixed(double(t.swaps) / 1e6, 1) + "M").c_str() : "-");
      out << line << "  |";
      for (int b = 0; b < kDepthBands; ++b) out << " " << fixed(p.ms(p.phases[ph][b].cycles), 0);
      out << "\n";
    }
    out << "  (timed phases sum to " << fixed(total_ms, 1) << " ms; the rest of the traversal is recursion overhead)\n";
    if (p.sampled_splits + p.sampled_orders + p.skip_decisions > 0) {
      out << "  sampled children alpha (0.1 bins):";
      for (uint64_t c : p.alpha_histogram) out << " " << c;
      out << "\n  split unlike SAH at " << p.splits_unlike_sah << " of " << p.sampled_splits
          << " sampled nodes (eq. 2's cost of the SAH's choice minus the chosen one's, times the node's rays, "
          << "summed: " << fixed(p.predicted_tests_saved / 1e6, 1)
          << "M, a model figure that prices each child as one leaf); order unlike the first ray's at " << p.orders_unlike_first_ray << " of "
          << p.sampled_orders << "; filters skipped " << p.skips << " of " << p.skip_decisions << "\n";
    }
    const SplitChoiceCosts& c = p.split_choices;
    if (c.nodes > 0) {
      const auto work = [&](const SplitWork& w) {
        return fixed(p.ms(w.cycles), 1) + " ms, " + fixed(double(w.box_tests) / 1e6, 2) + "M box tests, " +
               fixed(double(w.swaps) / 1e6, 2) + "M swaps, " + fixed(double(w.triangle_tests) / 1e6, 2) +
               "M triangle tests";
      };
      out << "  split choices (--profile-choices), at the " << c.nodes << " top-most nodes where the sampled split"
          << " differs (" << c.rays << " rays):\n    as chosen: " << work(c.chosen) << "\n    the SAH's:  "
          << work(c.sah) << "\n    the sampled choices " << (c.sah.cycles >= c.chosen.cycles ? "saved " : "cost ")
          << fixed(std::abs(p.ms(c.sah.cycles) - p.ms(c.chosen.cycles)), 1) << " ms below those nodes\n";
    }
  }
}

}  // namespace dacrt::bench
