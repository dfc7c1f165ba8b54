#include "server/core/frame_poser.h"

#include "scene/animated_gltf_scene.h"
#include "server/core/message_text.h"

namespace dacrt::server {

struct FramePoser::State {
  State(const std::filesystem::path& path, size_t animation_index, const RenderSceneOptions& options)
      : animated(path.string(), std::to_string(animation_index), options) {}
  AnimatedGltfScene animated;
  std::string source;
  std::filesystem::path folder;
  RenderScene posed;
};

FramePoser::FramePoser(const std::filesystem::path& path, size_t animation_index, const RenderSceneOptions& options,
                       std::string source, std::filesystem::path folder)
    : state_(std::make_unique<State>(path, animation_index, options)) {
  state_->source = std::move(source);
  state_->folder = std::move(folder);
}

FramePoser::~FramePoser() = default;

const RenderScene& FramePoser::pose(double seconds) {
  State& s = *state_;
  // A copy of the posed scene (milliseconds next to a frame's render), so that what the EXR's dacrt/scene and the
  // warnings say is the client's name for the file and never the server's path.
  s.posed = s.animated.pose(seconds);
  s.posed.source = s.source;
  for (std::string& warning : s.posed.warnings) warning = without_folder(warning, s.folder);
  return s.posed;
}

}  // namespace dacrt::server
