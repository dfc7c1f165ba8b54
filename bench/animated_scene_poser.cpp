#include "animated_scene_poser.h"

#include <optional>
#include <stdexcept>

#include "render/renderer.h"
#include "scene/animated_gltf_scene.h"

namespace dacrt::bench {

struct AnimatedScenePoser::State {
  AnimatedGltfScene scene;
  std::optional<CameraPose> camera;
};

namespace {

/// An animation the file lacks is a bad --animation (exit status 2), not a bad file: checked on the file's list
/// before the scene is read for posing (whose SceneError would not tell the two apart).
void check_animation_exists(const std::string& path, const std::string& animation) {
  const std::vector<AnimationSummary> animations = list_animations(path);  // SceneError: the file itself is bad
  try {
    choose_animation(animations, animation, path);
  } catch (const SceneError& e) {
    throw std::invalid_argument(std::string("--animation: ") + e.what());
  }
}

}  // namespace

AnimatedScenePoser::AnimatedScenePoser(const std::string& path, const std::string& animation,
                                       const command_line::FrameRange& range, double fps)
    : state_((check_animation_exists(path, animation),
              std::make_unique<State>(State{AnimatedGltfScene(path, animation), std::nullopt}))) {
  command_line::check_frames_within("--frames", range, fps, this->animation().end, animation_label());
}

AnimatedScenePoser::~AnimatedScenePoser() = default;

const AnimationSummary& AnimatedScenePoser::animation() const { return state_->scene.animation(); }

std::string AnimatedScenePoser::animation_label() const { return state_->scene.animation_label(); }

const TriangleMesh& AnimatedScenePoser::pose(double seconds) {
  const RenderScene& posed = state_->scene.pose(seconds);
  if (!state_->camera) state_->camera = choose_camera(posed, RenderSettings{});
  return posed.mesh;
}

const CameraPose& AnimatedScenePoser::camera() const {
  if (!state_->camera) throw std::logic_error("AnimatedScenePoser::camera before the first pose");
  return *state_->camera;
}

}  // namespace dacrt::bench
