#include "scene/gltf_render_scene_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "scene/default_material.h"
#include "scene/gltf_animation.h"
#include "scene/gltf_camera_pose.h"
#include "scene/gltf_ignored_features.h"
#include "scene/gltf_lights.h"
#include "scene/gltf_materials.h"
#include "scene/gltf_mesh_instancer.h"
#include "scene/gltf_model_file.h"
#include "scene/gltf_scene_graph.h"
#include "scene/gltf_scene_assembly.h"
#include "scene/gltf_skins.h"
#include "scene/gltf_textures.h"

namespace dacrt {
namespace {

/// Extensions whose data this loader reads (the README's table of glTF features lists them, and what happens
/// to the others).
const std::set<std::string>& supported_extensions() {
  static const std::set<std::string> names = {
      "KHR_materials_emissive_strength", "KHR_materials_transmission", "KHR_materials_ior",
      "KHR_lights_punctual",             "KHR_mesh_quantization",      "EXT_texture_webp",
      "KHR_texture_transform",           "KHR_materials_unlit"};
  return names;
}

/// One warning per extension the file uses that is not read: the render will differ from what its author saw.
void warn_about_extensions(const tinygltf::Model& model, const std::string& path, std::vector<std::string>& warnings) {
  std::set<std::string> used(model.extensionsUsed.begin(), model.extensionsUsed.end());
  used.insert(model.extensionsRequired.begin(), model.extensionsRequired.end());
  for (const std::string& name : used) {
    if (supported_extensions().count(name)) continue;
    const bool required = std::find(model.extensionsRequired.begin(), model.extensionsRequired.end(), name) !=
                          model.extensionsRequired.end();
    warnings.push_back(path + ": " + (required ? "requires" : "uses") + " the extension " + name +
                       ", which is not supported; the scene is rendered without it");
  }
}

/// A texture that reads a TEXCOORD_n no primitive has reads UV (0, 0) everywhere (as a primitive without the
/// attribute does); say so once per slot.
void warn_about_missing_uv_sets(RenderScene& scene, const std::string& path) {
  for (const Material& m : scene.materials) {
    const std::pair<const TextureSlot*, const char*> slots[] = {
        {&m.base_color_texture, "baseColorTexture"}, {&m.metallic_roughness_texture, "metallicRoughnessTexture"},
        {&m.normal_texture, "normalTexture"},        {&m.emissive_texture, "emissiveTexture"},
        {&m.transmission_texture, "KHR_materials_transmission.transmissionTexture"}};
    for (const auto& [slot, name] : slots) {
      if (slot->present() && scene.uv_set(slot->tex_coord) == nullptr) {
        scene.warnings.push_back(path + ": material '" + m.name + "' " + name + " uses TEXCOORD_" +
                                 std::to_string(slot->tex_coord) +
                                 ", which no primitive has; the texture is read at UV (0, 0)");
      }
    }
  }
}

}  // namespace

namespace gltf {

AnimationPose animation_pose(const tinygltf::Model& model, const Animation& animation, double seconds,
                             const std::string& source) {
  if (!std::isfinite(seconds)) throw SceneError(source + ": the animation time is not finite");
  return {animated_local_transforms(model, animation, seconds), animated_morph_weights(model, animation, seconds)};
}

std::vector<int> place_posed_parts(const tinygltf::Model& model, const std::string& source, MeshInstancer& instancer,
                                   const AnimationPose* pose, RenderScene& scene, std::vector<std::string>& warnings) {
  const SceneInstances instances = collect_scene_instances(model, source, pose ? &pose->transforms : nullptr);
  instancer.clear_output();
  add_mesh_instances(model, source, instances, instancer, pose ? &pose->weights : nullptr);
  scene.mesh = instancer.take();
  check_scene_mesh(scene.mesh, source);
  MeshInstancer::Shading shading = instancer.take_shading();
  scene.normals = std::move(shading.normals);
  scene.uvs = std::move(shading.uvs);
  scene.extra_uvs = std::move(shading.extra_uvs);
  scene.colors = std::move(shading.colors);
  scene.tangents = std::move(shading.tangents);
  scene.cull_back_faces = true;  // glTF 2.0 "Double Sided": counter-clockwise winding is the front
  warnings.insert(warnings.end(), shading.warnings.begin(), shading.warnings.end());

  scene.lights.clear();
  for (const LightNode& node : instances.lights) {
    if (auto light = read_light(model, node, source, warnings)) scene.lights.push_back(std::move(*light));
  }
  scene.cameras.clear();
  const BBox3f bounds = scene.mesh.bounds();
  for (const CameraNode& node : instances.cameras) scene.cameras.push_back(camera_pose(model, node, bounds, source));
  return std::move(shading.triangle_material);
}

void add_materials(const tinygltf::Model& model, const std::string& source, const TextureLimits& limits,
                   const std::vector<int>& file_material, RenderScene& scene) {
  TextureTable textures(model, source, scene.warnings, limits);
  for (size_t m = 0; m < model.materials.size(); ++m) {
    scene.materials.push_back(read_material(model, m, textures, source, scene.warnings));
  }
  scene.textures = textures.decode(scene.materials);
  warn_about_missing_uv_sets(scene, source);

  // Primitives without a material share one default, appended after the file's so that indices match the file.
  const auto default_index = static_cast<uint32_t>(scene.materials.size());
  bool default_used = false;
  scene.triangle_material.clear();
  scene.triangle_material.reserve(file_material.size());
  for (int material : file_material) {
    default_used |= material < 0;
    scene.triangle_material.push_back(material < 0 ? default_index : uint32_t(material));
  }
  if (default_used) scene.materials.push_back(default_material());
}

void warn_about_file(const tinygltf::Model& model, const std::string& source, bool animated, RenderScene& scene) {
  warn_about_extensions(model, source, scene.warnings);
  warn_about_ignored_core_features(model, source, scene.warnings, animated);
}

}  // namespace gltf

RenderScene load_render_scene(const std::string& path, const RenderSceneOptions& options) {
  const tinygltf::Model model = gltf::read_gltf_model(path, gltf::ImageBytes::keep_encoded);
  std::optional<gltf::AnimationPose> pose;
  if (options.animation_time) {
    const std::vector<gltf::Animation> animations = gltf::read_animations(model, path);
    std::vector<std::string> names;
    for (const gltf::Animation& a : animations) names.push_back(a.name);
    const size_t chosen = gltf::find_animation(names, options.animation.empty() ? "0" : options.animation, path);
    pose = gltf::animation_pose(model, animations[chosen], *options.animation_time, path);
  }
  RenderScene scene;
  scene.name = std::filesystem::path(path).stem().string();
  scene.source = path;
  gltf::warn_about_file(model, path, options.animation_time.has_value(), scene);
  gltf::MeshInstancer instancer(model, path, gltf::MeshInstancer::Attributes::shading,
                                options.smooth_missing_normals ? gltf::MeshInstancer::MissingNormals::smooth
                                                               : gltf::MeshInstancer::MissingNormals::flat);
  std::vector<std::string> placement_warnings;
  const std::vector<int> file_material =
      gltf::place_posed_parts(model, path, instancer, pose ? &*pose : nullptr, scene, placement_warnings);
  scene.warnings.insert(scene.warnings.end(), placement_warnings.begin(), placement_warnings.end());
  gltf::add_materials(model, path, options.textures, file_material, scene);
  return scene;
}

std::vector<AnimationSummary> list_animations(const std::string& path) {
  const tinygltf::Model model = gltf::read_gltf_model(path, gltf::ImageBytes::keep_encoded);
  std::vector<AnimationSummary> out;
  for (const gltf::Animation& a : gltf::read_animations(model, path)) out.push_back({a.name, a.start, a.end});
  return out;
}

std::string animation_label(size_t index, const std::string& name) {
  return std::to_string(index) + (name.empty() ? "" : " '" + name + "'");
}

int last_frame_within(double end, double fps) {
  // 1e-6: a frame that lands on the last keyframe but for rounding (24 fps, 1/24 s keys) is still within it.
  return int(std::floor(end * fps + 1e-6));
}

size_t choose_animation(const std::vector<AnimationSummary>& animations, const std::string& name_or_index,
                        const std::string& path) {
  std::vector<std::string> names;
  for (const AnimationSummary& a : animations) names.push_back(a.name);
  return gltf::find_animation(names, name_or_index.empty() ? "0" : name_or_index, path);
}

}  // namespace dacrt
