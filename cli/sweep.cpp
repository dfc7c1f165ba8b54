#include "cli/sweep.h"

#include <cstdio>

#include "output/sha256.h"

namespace dacrt::cli {
namespace {

std::string image_digest(const ImageRGBA& image) {
  return output::sha256_hex(image.pixels.data(), image.pixels.size() * sizeof(float));
}

std::string row_line(size_t index, size_t count, const SweepRow& row) {
  char line[256];
  std::snprintf(line, sizeof line, "[%zu/%zu] %-6s spp %-5d bounces %-2d %9.1f ms  rmse %.5g  psnr %.2f dB%s",
                index, count, row.method.c_str(), row.spp, row.bounces, row.total_ms, row.error.rmse,
                row.error.psnr_db, row.matches_first_method ? "" : "  (differs from the first method)");
  return line;
}

}  // namespace

RenderSettings sweep_reference_settings(const RenderSettings& job, const SweepOptions& sweep) {
  RenderSettings s = job;
  s.method = sweep.methods.front();
  s.spp = sweep.reference_spp;
  s.bounces = sweep.bounces_max;
  s.aovs = false;
  return s;
}

SweepResult run_sweep(const RenderScene& scene, const RenderSettings& job, const SweepOptions& sweep,
                      const ImageRGBA& reference, const SweepReference& reference_info,
                      const std::function<void(const std::string&)>& log, const std::function<bool()>& keep_going) {
  if (reference.width != job.width || reference.height != job.height) {
    throw ImageError("sweep reference is " + std::to_string(reference.width) + "x" + std::to_string(reference.height) +
                     ", the series renders " + std::to_string(job.width) + "x" + std::to_string(job.height));
  }
  SweepResult result;
  result.scene_name = scene.name;
  result.scene_source = scene.source;
  result.triangles = scene.mesh.triangle_count();
  result.job = job;
  result.job.aovs = false;
  result.reference = reference_info;
  result.repeat = sweep.repeat;

  const std::vector<int> spp_series = sweep_spp_series(sweep.spp_max);
  const size_t count = spp_series.size() * size_t(sweep.bounces_max + 1) * sweep.methods.size();
  const ProgressCallback cancel_check = [&](const RenderProgress&) { return keep_going(); };
  for (int bounces = 0; bounces <= sweep.bounces_max; ++bounces) {
    for (const int spp : spp_series) {
      std::string first_digest;
      for (const std::string& method : sweep.methods) {
        if (!keep_going()) throw RenderCancelled();
        RenderSettings s = result.job;
        s.method = method;
        s.spp = spp;
        s.bounces = bounces;
        RenderResult r = render(scene, s, cancel_check);
        // Repeats change only the times (the image is the same bit for bit); the fastest run is the one least
        // disturbed by other work on the machine, as dacrt-bench --repeat reports too.
        for (int run = 1; run < sweep.repeat; ++run) {
          RenderResult again = render(scene, s, cancel_check);
          if (again.statistics.total_ms < r.statistics.total_ms) r.statistics = std::move(again.statistics);
        }
        SweepRow row;
        row.method = method;
        row.spp = spp;
        row.bounces = bounces;
        row.total_ms = r.statistics.total_ms;
        row.trace_ms = r.statistics.trace_ms;
        row.shade_ms = r.statistics.shade_ms;
        row.build_ms = r.statistics.build_ms;
        row.rays = r.statistics.rays;
        row.rays_per_second = r.statistics.rays_per_second;
        row.error = compare_images(r.color, reference);
        row.nonfinite_pixels = r.statistics.nonfinite_pixels;
        const std::string digest = image_digest(r.color);
        if (first_digest.empty()) first_digest = digest;
        row.matches_first_method = digest == first_digest;
        result.rows.push_back(row);
        if (log) log(row_line(result.rows.size(), count, row));
      }
    }
  }
  return result;
}

}  // namespace dacrt::cli
