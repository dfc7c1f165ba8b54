#pragma once
// The files of a succeeded job, exactly what dacrt-render writes for the same job (output/render_output.h): the EXR
// with the dacrt/* metadata, the PNG preview at exposure 0 and the statistics report, in <data>/jobs/<id>/.

#include <filesystem>
#include <optional>
#include <string>

#include "dacrt/v1/render.pb.h"
#include "image/image_io.h"
#include "render/renderer.h"
#include "scene/render_scene.h"

namespace dacrt::server {

/// image.exr, preview.png or stats.json in the job's folder (UNSPECIFIED: the EXR).
std::filesystem::path output_path(const std::filesystem::path& job_folder, v1::OutputKind kind);
const char* output_content_type(v1::OutputKind kind);

/// Writes the three files (each atomically) and syncs them and the folder, so that a record saying SUCCEEDED is
/// never on disk before its files. `scene_hash` is the EXR's dacrt/sceneHash ("sha256:...").
/// `vs_reference`: the error against the job's reference image, written into stats.json as dacrt-render
/// --reference writes it. `extra`: more EXR attributes (a frame's dacrt/frame, ...).
void write_job_outputs(const std::filesystem::path& job_folder, const RenderScene& scene, const std::string& scene_hash,
                       const RenderSettings& settings, const RenderResult& result,
                       const std::optional<ImageDifference>& vs_reference = std::nullopt,
                       const ImageMetadata& extra = {});

/// Removes whatever outputs a failed or cancelled attempt left in the job's folder itself (a frame job's
/// sequence preview included; its frames are frame_outputs.h's).
void remove_job_outputs(const std::filesystem::path& job_folder);

}  // namespace dacrt::server
