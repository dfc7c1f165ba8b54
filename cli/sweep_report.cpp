#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "output/render_output.h"
#include "cli/sweep_report.h"

namespace dacrt::cli {
namespace {

using Json = nlohmann::ordered_json;

Json finite_or_null(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

/// %.9g keeps float-precision errors exact enough to rank; "inf"/"nan" are what spreadsheets accept.
std::string number(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (std::isnan(value)) return "nan";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

}  // namespace

std::string sweep_csv(const SweepResult& result) {
  std::string csv =
      "method,spp,bounces,total_ms,trace_ms,shade_ms,build_ms,rays,rays_per_second,rmse,relative_mse,psnr_db,"
      "nonfinite_pixels,matches_first_method\n";
  for (const SweepRow& r : result.rows) {
    csv += r.method + "," + std::to_string(r.spp) + "," + std::to_string(r.bounces) + "," + number(r.total_ms) + "," +
           number(r.trace_ms) + "," + number(r.shade_ms) + "," + number(r.build_ms) + "," + std::to_string(r.rays) +
           "," + number(r.rays_per_second) + "," + number(r.error.rmse) + "," + number(r.error.relative_mse) + "," +
           number(r.error.psnr_db) + "," + std::to_string(r.nonfinite_pixels) + "," +
           (r.matches_first_method ? "1" : "0") + "\n";
  }
  return csv;
}

std::string sweep_json(const SweepResult& result) {
  const RenderSettings& job = result.job;
  Json doc{
      {"format", "dacrt-render-sweep"},
      {"dacrt_version", output::dacrt_version()},
      {"scene", Json{{"name", result.scene_name}, {"source", result.scene_source}, {"triangles", result.triangles}}},
      {"job", Json{{"width", job.width},
                   {"height", job.height},
                   {"seed", job.seed},
                   {"threads", job.threads},
                   {"camera", job.camera},
                   {"environment", Json::array({job.environment.x, job.environment.y, job.environment.z})},
                   {"environment_map", job.environment_map},
                   {"repeat", result.repeat}}},
      {"reference", Json{{"file", result.reference.file},
                         {"method", result.reference.method},
                         {"spp", result.reference.spp},
                         {"bounces", result.reference.bounces},
                         {"total_ms", result.reference.total_ms}}},
  };
  Json rows = Json::array();
  for (const SweepRow& r : result.rows) {
    rows.push_back(Json{
        {"method", r.method},
        {"spp", r.spp},
        {"bounces", r.bounces},
        {"total_ms", r.total_ms},
        {"trace_ms", r.trace_ms},
        {"shade_ms", r.shade_ms},
        {"build_ms", r.build_ms},
        {"rays", r.rays},
        {"rays_per_second", finite_or_null(r.rays_per_second)},
        {"rmse", finite_or_null(r.error.rmse)},
        {"relative_mse", finite_or_null(r.error.relative_mse)},
        {"psnr_db", finite_or_null(r.error.psnr_db)},
        {"nonfinite_pixels", r.nonfinite_pixels},
        {"matches_first_method", r.matches_first_method},
    });
  }
  doc["rows"] = rows;
  return doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace dacrt::cli
