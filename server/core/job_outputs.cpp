#include "server/core/job_outputs.h"

#include "output/render_output.h"
#include "image/image_io.h"
#include "render/render_statistics_json.h"
#include "server/core/durable_file.h"
#include "server/core/frame_outputs.h"

namespace dacrt::server {

std::filesystem::path output_path(const std::filesystem::path& job_folder, v1::OutputKind kind) {
  switch (kind) {
    case v1::OUTPUT_KIND_PREVIEW_PNG: return job_folder / "preview.png";
    case v1::OUTPUT_KIND_STATS_JSON: return job_folder / "stats.json";
    default: return job_folder / "image.exr";
  }
}

const char* output_content_type(v1::OutputKind kind) {
  switch (kind) {
    case v1::OUTPUT_KIND_PREVIEW_PNG: return "image/png";
    case v1::OUTPUT_KIND_STATS_JSON: return "application/json";
    default: return "image/x-exr";
  }
}

void write_job_outputs(const std::filesystem::path& job_folder, const RenderScene& scene, const std::string& scene_hash,
                       const RenderSettings& settings, const RenderResult& result,
                       const std::optional<ImageDifference>& vs_reference, const ImageMetadata& extra) {
  const std::filesystem::path exr = output_path(job_folder, v1::OUTPUT_KIND_EXR);
  const std::filesystem::path png = output_path(job_folder, v1::OUTPUT_KIND_PREVIEW_PNG);
  const std::filesystem::path stats = output_path(job_folder, v1::OUTPUT_KIND_STATS_JSON);
  // As cli/render_command.cpp's write_outputs: the same metadata, exposure and report.
  ImageMetadata metadata =
      output::render_metadata(settings, scene.source, scene_hash, result.statistics.total_ms / 1000.0);
  metadata.append(extra);
  output::write_render_exr(exr.string(), result, metadata);
  write_png_preview(png.string(), result.color, 0.f);
  write_file_durably(stats, render_report_json(scene, settings, result, vs_reference));
  sync_file(exr);
  sync_file(png);
  sync_directory(job_folder);
}

void remove_job_outputs(const std::filesystem::path& job_folder) {
  for (const v1::OutputKind kind : {v1::OUTPUT_KIND_EXR, v1::OUTPUT_KIND_PREVIEW_PNG, v1::OUTPUT_KIND_STATS_JSON}) {
    std::error_code ignored;
    std::filesystem::remove(output_path(job_folder, kind), ignored);
  }
  std::error_code ignored;
  std::filesystem::remove(sequence_preview_path(job_folder), ignored);
}

}  // namespace dacrt::server
