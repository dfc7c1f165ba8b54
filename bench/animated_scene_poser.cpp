#include "animated_scene_poser.h"

#include <optional>
#include <stdexcept>

#include "render/renderer.h"
#include "scene/builtin_scenes.h"

namespace dacrt::bench {

struct AnimatedScenePoser::State {
  std::string path;
  std::vector<AnimationSummary> animations;
  size_t chosen = 0;
  RenderScene scene;
  std::optional<CameraPose> camera;
};

AnimatedScenePoser::AnimatedScenePoser(const std::string& path, const std::string& animation,
                                       const command_line::FrameRange& range, double fps)
    : state_(std::make_unique<State>()) {
  state_->path = path;
  state_->animations = list_animations(path);
  state_->chosen = choose_animation(state_->animations, animation, path);
  command_line::check_frames_within("--frames", range, fps, this->animation().end, animation_label());
}

AnimatedScenePoser::~AnimatedScenePoser() = default;

const AnimationSummary& AnimatedScenePoser::animation() const { return state_->animations[state_->chosen]; }

std::string AnimatedScenePoser::animation_label() const {
  const std::string& name = animation().name;
  return std::to_string(state_->chosen) + (name.empty() ? "" : " '" + name + "'");
}

const TriangleMesh& AnimatedScenePoser::pose(double seconds) {
  RenderSceneOptions options;
  options.animation_time = seconds;
  options.animation = std::to_string(state_->chosen);
  state_->scene = load_render_scene_any(state_->path, options);
  if (!state_->camera) state_->camera = choose_camera(state_->scene, RenderSettings{});
  return state_->scene.mesh;
}

const CameraPose& AnimatedScenePoser::camera() const {
  if (!state_->camera) throw std::logic_error("AnimatedScenePoser::camera before the first pose");
  return *state_->camera;
}

}  // namespace dacrt::bench
