#include "server/core/frame_outputs.h"

#include <algorithm>

#include "server/core/durable_file.h"
#include "server/core/job_outputs.h"

namespace dacrt::server {
namespace {

std::filesystem::path frames_root(const std::filesystem::path& job_folder) { return job_folder / "frames"; }

}  // namespace

std::filesystem::path frame_folder(const std::filesystem::path& job_folder, int frame) {
  return frames_root(job_folder) / std::to_string(frame);
}

std::filesystem::path sequence_preview_path(const std::filesystem::path& job_folder) {
  return job_folder / "preview.gif";
}

void write_frame_outputs(const std::filesystem::path& job_folder, int frame, const RenderScene& scene,
                         const std::string& scene_hash, const RenderSettings& settings, const RenderResult& result,
                         const ImageMetadata& frame_attributes) {
  const std::filesystem::path folder = frame_folder(job_folder, frame);
  if (!std::filesystem::is_directory(frames_root(job_folder))) create_directory_durably(frames_root(job_folder));
  // A folder left by a run that was cut short is written over: its files are replaced atomically.
  if (!std::filesystem::is_directory(folder)) create_directory_durably(folder);
  write_job_outputs(folder, scene, scene_hash, settings, result, std::nullopt, frame_attributes);
}

std::set<int> finished_frame_numbers(const v1::Job& job) {
  std::set<int> finished;
  for (const v1::FinishedFrame& f : job.finished_frames()) finished.insert(f.frame());
  return finished;
}

void remove_unfinished_frames(const std::filesystem::path& job_folder, const std::set<int>& finished) {
  std::error_code error;
  for (const auto& item : std::filesystem::directory_iterator(frames_root(job_folder), error)) {
    const std::string name = item.path().filename().string();
    const bool numeric = !name.empty() && name.size() <= 9 && name.find_first_not_of("0123456789") == std::string::npos;
    if (numeric && finished.contains(std::stoi(name))) continue;
    std::error_code ignored;
    std::filesystem::remove_all(item.path(), ignored);
  }
  if (finished.empty()) {
    std::error_code ignored;
    std::filesystem::remove(frames_root(job_folder), ignored);
  }
}

void write_sequence_preview(const std::filesystem::path& job_folder, const std::vector<int>& frames, double fps) {
  // Read back from the frames' EXRs (a resumed sequence rendered some of them in an earlier process). At most
  // kMaxGifFrames of them, evenly spaced, so that a long sequence's preview stays small in memory and on disk.
  constexpr size_t kMaxGifFrames = 240;
  const size_t stride = (frames.size() + kMaxGifFrames - 1) / kMaxGifFrames;
  std::vector<ImageRGBA> images;
  for (size_t i = 0; i < frames.size(); i += stride) {
    images.push_back(read_image(output_path(frame_folder(job_folder, frames[i]), v1::OUTPUT_KIND_EXR).string()));
  }
  // Frames are 1 / fps s apart in the animation, step frames apart in the range; GIF plays at most 100 a second.
  const int step = frames.size() > 1 ? frames[1] - frames[0] : 1;
  const double gif_fps = std::min(100.0, fps / double(step * int(stride)));
  const std::filesystem::path gif = sequence_preview_path(job_folder);
  write_animated_gif(gif.string(), images, gif_fps);
  sync_file(gif);
  sync_directory(job_folder);
}

}  // namespace dacrt::server
