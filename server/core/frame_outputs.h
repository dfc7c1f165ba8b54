#pragma once
// The files of a frame job (RenderJob.frames), in its folder: frames/<n>/ holds frame n's image.exr, preview.png and
// stats.json (job_outputs.h's three files, the EXR with dacrt/frame, dacrt/animationTime and dacrt/animation as
// dacrt-render --frames writes them), and preview.gif the sequence's animated preview once every frame is done.
// A frame's files are synced before the job's record lists it as finished (Job.finished_frames), so a frame the
// record lists is on disk whatever happened after; a folder the record does not list is a frame that was cut
// short, and is removed.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "dacrt/v1/render.pb.h"
#include "image/image_io.h"
#include "render/renderer.h"
#include "scene/render_scene.h"

namespace dacrt::server {

std::filesystem::path frame_folder(const std::filesystem::path& job_folder, int frame);
/// The sequence's animated preview (what the job's preview route serves for a frame job).
std::filesystem::path sequence_preview_path(const std::filesystem::path& job_folder);

/// Writes frame `frame`'s three files into frame_folder() durably (the folders too).
void write_frame_outputs(const std::filesystem::path& job_folder, int frame, const RenderScene& scene,
                         const std::string& scene_hash, const RenderSettings& settings, const RenderResult& result,
                         const ImageMetadata& frame_attributes);

/// The frames the record lists as finished.
std::set<int> finished_frame_numbers(const v1::Job& job);

/// Removes every frame folder whose frame is not in `finished` (all of them when it is empty).
void remove_unfinished_frames(const std::filesystem::path& job_folder, const std::set<int>& finished);

/// Writes the sequence's animated preview from the finished frames' previews (in frame order) at `fps`.
void write_sequence_preview(const std::filesystem::path& job_folder, const std::vector<int>& frames, double fps);

}  // namespace dacrt::server
