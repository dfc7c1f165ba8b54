#pragma once
// The scene of a frame job at each frame's time. A job holds one for its whole sequence, so that the file is read
// once and each frame only re-poses what moves (engine/scene/animated_gltf_scene.h), not a load per frame.

#include <filesystem>
#include <memory>
#include <string>

#include "scene/gltf_render_scene_loader.h"
#include "scene/render_scene.h"

namespace dacrt::server {

class FramePoser {
 public:
  /// Reads `path` and chooses animation `animation_index` (SceneError as the loader's). `source`: the name the
  /// posed scenes carry (RenderScene::source, the EXR's dacrt/scene); `folder`: the stored folder, taken out of
  /// the loader's warnings so that they never show the server's paths.
  FramePoser(const std::filesystem::path& path, size_t animation_index, const RenderSceneOptions& options,
             std::string source, std::filesystem::path folder);
  ~FramePoser();
  FramePoser(const FramePoser&) = delete;
  FramePoser& operator=(const FramePoser&) = delete;

  /// The scene at `seconds` into the animation; valid until the next call.
  const RenderScene& pose(double seconds);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace dacrt::server
