#pragma once
// The scene side of the dynamic benchmark: one animated glTF file posed at each frame's time (the update the
// benchmark times), and the camera that stays the first frame's, so that the rays do not follow the animation.

#include <memory>
#include <string>
#include <vector>

#include "command_line/frame_range.h"
#include "scene/camera_pose.h"
#include "scene/gltf_render_scene_loader.h"
#include "scene/triangle_mesh.h"

namespace dacrt::bench {

class AnimatedScenePoser {
 public:
  /// Reads `path` and chooses `animation` (a name or an index; empty: the first). Throws SceneError for a bad
  /// file, std::invalid_argument for an animation the file lacks (naming --animation and listing the file's) and
  /// when `range` lies past the animation's end at `fps` (naming --frames).
  AnimatedScenePoser(const std::string& path, const std::string& animation, const command_line::FrameRange& range,
                     double fps);
  ~AnimatedScenePoser();

  /// "0 'Walk'": the chosen animation's index and name.
  std::string animation_label() const;
  const AnimationSummary& animation() const;

  /// The world-space triangles at `seconds` into the animation; valid until the next pose().
  const TriangleMesh& pose(double seconds);

  /// The file's first camera, else one framing the first pose's bounds (what dacrt-render --frames looks
  /// through), decided at the first pose() and kept.
  const CameraPose& camera() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace dacrt::bench
