#include "report_table.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <tuple>

#include "bench_methods.h"

namespace dacrt::bench {
namespace {

template <typename... Args>
std::string format(const char* pattern, Args... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, args...);
  return buffer;
}

/// The results of one stream, by method.
struct Row {
  const BenchResult* first = nullptr;
  std::map<std::string, const BenchResult*> by_method;
  const BenchResult* get(const std::string& m) const {
    const auto it = by_method.find(m);
    return it == by_method.end() ? nullptr : it->second;
  }
};

std::vector<Row> group_rows(const std::vector<BenchResult>& results) {
  std::vector<Row> rows;
  std::map<std::tuple<std::string, int, std::string>, size_t> index;
  for (const BenchResult& r : results) {
    const auto key = std::make_tuple(r.scene, r.size, r.kind);
    auto [it, inserted] = index.emplace(key, rows.size());
    if (inserted) rows.push_back(Row{&r, {}});
    rows[it->second].by_method[r.method] = &r;
  }
  return rows;
}

bool has(const std::vector<std::string>& methods, const std::string& m) {
  return std::find(methods.begin(), methods.end(), m) != methods.end();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Column {
  std::string header;
  bool left_aligned = false;
  std::vector<std::string> cells;
};

}  // namespace

void print_table(const std::vector<BenchResult>& results, const std::vector<std::string>& methods, std::ostream& out) {
  const std::vector<Row> rows = group_rows(results);
  const bool afra_and_ours = has(methods, "afra") && has(methods, "ours");
  std::vector<Column> columns{{"scene", true, {}}, {"triangles", false, {}}, {"size", false, {}},
                              {"kind", true, {}}, {"rays", false, {}}};
  for (const Row& row : rows) {
    columns[0].cells.push_back(row.first->scene);
    columns[1].cells.push_back(std::to_string(row.first->triangles));
    columns[2].cells.push_back(std::to_string(row.first->size) + "^2");
    columns[3].cells.push_back(row.first->kind);
    columns[4].cells.push_back(std::to_string(row.first->rays));
  }
  const auto add_column = [&](const std::string& header, auto cell) {
    Column c{header, false, {}};
    for (const Row& row : rows) c.cells.push_back(cell(row));
    columns.push_back(std::move(c));
  };
  if (afra_and_ours) {
    add_column("afra / ours ms (speed-up)", [](const Row& row) -> std::string {
      const BenchResult *a = row.get("afra"), *o = row.get("ours");
      if (!a || !o) return "-";
      return format("%.1f / %.1f (%.2f)", a->trace_ms, o->trace_ms, a->trace_ms / o->trace_ms);
    });
    add_column("cold afra / ours ms (speed-up)", [](const Row& row) -> std::string {
      const BenchResult *a = row.get("afra"), *o = row.get("ours");
      if (!a || !o) return "-";
      return format("%.1f / %.1f (%.2f)", a->cold_ms, o->cold_ms, a->cold_ms / o->cold_ms);
    });
    // The share of each call that is not the traversal (the same work for both methods), warm and cold.
    add_column("ours setup % warm / cold", [](const Row& row) -> std::string {
      const BenchResult* o = row.get("ours");
      if (!o || o->trace_ms <= 0 || o->cold_ms <= 0) return "-";
      return format("%.1f / %.1f", 100.0 * o->setup_ms / o->trace_ms, 100.0 * o->cold_setup_ms / o->cold_ms);
    });
  }
  for (const std::string& m : methods) {
    if (afra_and_ours && (m == "afra" || m == "ours")) continue;
    if (m == "embree") {
      add_column("embree build + trace ms", [](const Row& row) -> std::string {
        const BenchResult* e = row.get("embree");
        return e ? format("%.1f + %.1f", e->build_ms, e->trace_ms) : "-";
      });
    } else if (const std::string base = variant_base(m); !base.empty() && has(methods, base)) {
      // A variant's time relative to its base method: above 1 means what the variant switches off pays.
      add_column(m + " ms (/ " + base + ")", [m, base](const Row& row) -> std::string {
        const BenchResult *r = row.get(m), *o = row.get(base);
        return r && o ? format("%.1f (%.2f)", r->trace_ms, r->trace_ms / o->trace_ms) : "-";
      });
    } else {
      add_column(m + " ms", [m](const Row& row) -> std::string {
        const BenchResult* r = row.get(m);
        return r ? format("%.1f", r->trace_ms) : "-";
      });
    }
  }
  // Throughput of the main methods only; the ablations' columns above already relate their times to ours.
  std::vector<std::string> rate_methods;
  for (const std::string& m : methods) {
    if (variant_base(m).empty()) rate_methods.push_back(m);
  }
  std::string mrays_header = "Mrays/s";
  for (size_t i = 0; i < rate_methods.size(); ++i) mrays_header += (i ? " / " : " ") + rate_methods[i];
  add_column(mrays_header, [&rate_methods](const Row& row) {
    std::string cell;
    for (size_t i = 0; i < rate_methods.size(); ++i) {
      const BenchResult* r = row.get(rate_methods[i]);
      cell += (i ? " / " : "") + (r ? format("%.2f", r->mrays_per_s()) : std::string("-"));
    }
    return cell;
  });
  if (afra_and_ours) {
    // Nabata et al. Fig. 10 plots this reduction of ray/box tests.
    add_column("box tests ours/afra", [](const Row& row) -> std::string {
      const BenchResult *a = row.get("afra"), *o = row.get("ours");
      if (!a || !o || a->stats.ray_box_tests == 0) return "-";
      return format("%.1f %%", 100.0 * double(o->stats.ray_box_tests) / double(a->stats.ray_box_tests));
    });
  }
  std::string reference;
  for (const BenchResult& r : results) {
    if (!r.reference.empty()) reference = r.reference;
  }
  // Mismatches and, apart, ties (another triangle at the same distance, confirmed in double): nothing hidden.
  Column mismatch{"mismatches (ties) vs " + (reference.empty() ? std::string("-") : reference), true, {}};
  for (const Row& row : rows) {
    std::string cell;
    for (const std::string& m : methods) {
      const BenchResult* r = row.get(m);
      if (!r || r->reference.empty()) continue;
      const uint64_t different = r->mismatches + r->t_mismatches;
      const uint64_t not_identical = different + r->ties + r->t_ulp_differences;
      const bool bad = is_dacrt_method(m) && is_dacrt_method(r->reference) && not_identical > 0;
      if (different == 0 && r->ties == 0 && !bad) continue;
      cell += (cell.empty() ? "" : ", ") + m + " " + std::to_string(different) +
              (r->ties ? " (" + std::to_string(r->ties) + ")" : std::string()) + (bad ? " (!!)" : "");
    }
    mismatch.cells.push_back(cell.empty() ? "0" : cell);
  }
  columns.push_back(std::move(mismatch));

  std::vector<size_t> widths;
  for (const Column& c : columns) {
    size_t w = c.header.size();
    for (const std::string& cell : c.cells) w = std::max(w, cell.size());
    widths.push_back(w);
  }
  const auto print_cell = [&](const Column& c, size_t w, const std::string& text, bool last) {
    const std::string pad(w - text.size(), ' ');
    out << (c.left_aligned ? text + (last ? "" : pad) : pad + text) << (last ? "\n" : "  ");
  };
  const auto print_line = [&](auto text_of) {
    for (size_t i = 0; i < columns.size(); ++i) {
      print_cell(columns[i], widths[i], text_of(columns[i]), i + 1 == columns.size());
    }
  };
  print_line([](const Column& c) { return c.header; });
  size_t total = 0;
  for (size_t w : widths) total += w + 2;
  out << std::string(total - 2, '-') << "\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    print_line([r](const Column& c) { return c.cells[r]; });
  }
}

void print_summary(const std::vector<BenchResult>& results, const std::vector<std::string>& methods,
                   std::ostream& out) {
  const std::vector<Row> rows = group_rows(results);
  std::vector<double> speedups, box_ratios;
  for (const Row& row : rows) {
    const BenchResult *a = row.get("afra"), *o = row.get("ours");
    if (!a || !o || o->trace_ms <= 0) continue;
    speedups.push_back(a->trace_ms / o->trace_ms);
    if (a->stats.ray_box_tests > 0) {
      box_ratios.push_back(double(o->stats.ray_box_tests) / double(a->stats.ray_box_tests));
    }
  }
  if (speedups.empty()) {
    out << "summary: no row has both afra and ours, so there is no ours/afra speed-up\n";
  } else {
    out << format("summary: median ours/afra speed-up %.2f over %zu rows (min %.2f, max %.2f)", median(speedups),
                  speedups.size(), *std::min_element(speedups.begin(), speedups.end()),
                  *std::max_element(speedups.begin(), speedups.end()));
    if (!box_ratios.empty()) out << format("; median ray/box tests ours/afra %.1f %%", 100.0 * median(box_ratios));
    out << "\n";
  }
  for (const std::string& m : methods) {
    const std::string base = variant_base(m);
    if (base.empty()) continue;
    std::vector<double> ratios;
    for (const Row& row : rows) {
      const BenchResult *r = row.get(m), *o = row.get(base);
      if (r && o && o->trace_ms > 0) ratios.push_back(r->trace_ms / o->trace_ms);
    }
    if (!ratios.empty()) {
      out << format("ablation: median %s / %s time %.2f over %zu rows\n", m.c_str(), base.c_str(), median(ratios),
                    ratios.size());
    }
  }
}

}  // namespace dacrt::bench
