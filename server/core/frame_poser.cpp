#include "server/core/frame_poser.h"

#include "server/core/message_text.h"

namespace dacrt::server {

struct FramePoser::State {
  std::filesystem::path path;
  RenderSceneOptions options;
  std::string source;
  std::filesystem::path folder;
  RenderScene posed;
};

FramePoser::FramePoser(const std::filesystem::path& path, size_t animation_index, const RenderSceneOptions& options,
                       std::string source, std::filesystem::path folder)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.path = path;
  s.options = options;
  s.options.animation = std::to_string(animation_index);
  s.source = std::move(source);
  s.folder = std::move(folder);
}

FramePoser::~FramePoser() = default;

const RenderScene& FramePoser::pose(double seconds) {
  State& s = *state_;
  s.options.animation_time = seconds;
  s.posed = load_render_scene(s.path.string(), s.options);
  s.posed.source = s.source;
  for (std::string& warning : s.posed.warnings) warning = without_folder(warning, s.folder);
  return s.posed;
}

}  // namespace dacrt::server
