#include "scene/animated_gltf_scene.h"

#include <filesystem>
#include <optional>

#include "scene/gltf_model_file.h"
#include "scene/gltf_scene_assembly.h"

namespace dacrt {

struct AnimatedGltfScene::State {
  std::string path;
  // The instancer keeps references to the model and the path: State lives on the heap and never moves.
  tinygltf::Model model;
  std::vector<gltf::Animation> animations;
  std::vector<AnimationSummary> summaries;
  size_t chosen = 0;
  std::optional<gltf::MeshInstancer> instancer;
  RenderScene scene;

  State(const std::string& file, const std::string& animation, const RenderSceneOptions& options)
      : path(file), model(gltf::read_gltf_model(file, gltf::ImageBytes::keep_encoded)),
        animations(gltf::read_animations(model, file)) {
    std::vector<std::string> names;
    for (const gltf::Animation& a : animations) {
      names.push_back(a.name);
      summaries.push_back({a.name, a.start, a.end});
    }
    chosen = gltf::find_animation(names, animation.empty() ? "0" : animation, path);
    instancer.emplace(model, path, gltf::MeshInstancer::Attributes::shading,
                      options.smooth_missing_normals ? gltf::MeshInstancer::MissingNormals::smooth
                                                     : gltf::MeshInstancer::MissingNormals::flat);
    scene.name = std::filesystem::path(path).stem().string();
    scene.source = path;
    gltf::warn_about_file(model, path, true, scene);
    // The first pose is the first keyframe's; its per-triangle materials hold for every later pose, because
    // posing moves vertices and never changes which primitives are drawn.
    const gltf::AnimationPose first = gltf::animation_pose(model, animations[chosen], animations[chosen].start, path);
    std::vector<std::string> warnings;
    const std::vector<int> file_material = gltf::place_posed_parts(model, path, *instancer, &first, scene, warnings);
    scene.warnings.insert(scene.warnings.end(), warnings.begin(), warnings.end());
    gltf::add_materials(model, path, options.textures, file_material, scene);
  }
};

AnimatedGltfScene::AnimatedGltfScene(const std::string& path, const std::string& animation,
                                     const RenderSceneOptions& options)
    : state_(std::make_unique<State>(path, animation, options)) {}
AnimatedGltfScene::~AnimatedGltfScene() = default;
AnimatedGltfScene::AnimatedGltfScene(AnimatedGltfScene&&) noexcept = default;
AnimatedGltfScene& AnimatedGltfScene::operator=(AnimatedGltfScene&&) noexcept = default;

const std::vector<AnimationSummary>& AnimatedGltfScene::animations() const { return state_->summaries; }
size_t AnimatedGltfScene::animation_index() const { return state_->chosen; }

std::string AnimatedGltfScene::animation_label() const {
  return dacrt::animation_label(state_->chosen, animation().name);
}

const RenderScene& AnimatedGltfScene::pose(double seconds) {
  State& s = *state_;
  const gltf::AnimationPose pose = gltf::animation_pose(s.model, s.animations[s.chosen], seconds, s.path);
  // Repairs and notes were reported by the first pose; the same data gives the same ones every frame.
  std::vector<std::string> repeated_warnings;
  gltf::place_posed_parts(s.model, s.path, *s.instancer, &pose, s.scene, repeated_warnings);
  return s.scene;
}

const RenderScene& AnimatedGltfScene::scene() const { return state_->scene; }

}  // namespace dacrt
