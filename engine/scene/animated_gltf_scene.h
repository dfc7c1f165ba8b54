#pragma once
// A glTF file read once and posed at any time of one of its animations: what a frame sequence renders.
// load_render_scene(path, {animation_time}) reads and decodes the whole file for one frame; this keeps the
// parsed model, the materials and the decoded textures, and each pose() re-evaluates only what moves (node
// transforms, skins, morph weights) into the world-space triangles, normals, tangents, lights and cameras.

#include <memory>
#include <string>
#include <vector>

#include "scene/gltf_render_scene_loader.h"
#include "scene/render_scene.h"

namespace dacrt {

class AnimatedGltfScene {
 public:
  /// Reads `path` (SceneError as load_render_scene) and chooses `animation` (a decimal index or a name; empty:
  /// the first; SceneError listing the file's animations when none matches, or when the file has none).
  /// options.animation_time and options.animation are ignored: pose() sets the time.
  AnimatedGltfScene(const std::string& path, const std::string& animation, const RenderSceneOptions& options = {});
  ~AnimatedGltfScene();
  AnimatedGltfScene(AnimatedGltfScene&&) noexcept;
  AnimatedGltfScene& operator=(AnimatedGltfScene&&) noexcept;

  const std::vector<AnimationSummary>& animations() const;
  size_t animation_index() const;
  const AnimationSummary& animation() const { return animations()[animation_index()]; }
  /// "0 'Walk'": how messages and EXR metadata name the chosen animation.
  std::string animation_label() const;

  /// The scene at `seconds` into the animation (held before its first keyframe and after its last): the same
  /// triangles, in the same order and count, as load_render_scene(path, {seconds, animation}) gives, with the
  /// warnings of the first pose only. Updates the held scene in place and returns it (valid until the next
  /// pose or the object's end). Throws SceneError for a time that is not finite, or data that only this pose
  /// makes bad (a vertex whose skin weights sum to zero moves nothing, so that is found at construction).
  const RenderScene& pose(double seconds);
  /// The scene as the last pose() left it (the first keyframe's pose after construction).
  const RenderScene& scene() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace dacrt
