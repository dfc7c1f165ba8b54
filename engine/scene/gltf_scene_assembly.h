#pragma once
// Internal to engine/scene: the steps that turn a parsed glTF model into a RenderScene, split by what an
// animation changes. load_render_scene runs them once; AnimatedGltfScene runs place_posed_parts per frame and
// add_materials once.

#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_animation.h"
#include "scene/gltf_mesh_instancer.h"
#include "scene/gltf_render_scene_loader.h"
#include "scene/render_scene.h"

namespace dacrt::gltf {

/// What an animation sets at one time: node local transforms and morph weights (nullopt: the file's own).
struct AnimationPose {
  std::vector<std::optional<Mat4d>> transforms;
  std::vector<std::optional<std::vector<float>>> weights;
};
/// Throws SceneError naming `source` for a time that is not finite.
AnimationPose animation_pose(const tinygltf::Model& model, const Animation& animation, double seconds,
                             const std::string& source);

/// Replaces what moves: scene.mesh, normals, uvs, extra_uvs, colors, tangents, lights and cameras, for `pose`
/// (null: the nodes' static transforms), through `instancer` (whose cached meshes are reused; it must have
/// Attributes::shading). Sets cull_back_faces, appends warnings to `warnings`, and returns each triangle's
/// material index in the file (-1: none).
std::vector<int> place_posed_parts(const tinygltf::Model& model, const std::string& source, MeshInstancer& instancer,
                                   const AnimationPose* pose, RenderScene& scene, std::vector<std::string>& warnings);

/// Materials (the file's, then the default for triangles without one), decoded textures and
/// scene.triangle_material from place_posed_parts' per-triangle indices; warnings into scene.warnings.
void add_materials(const tinygltf::Model& model, const std::string& source, const TextureLimits& limits,
                   const std::vector<int>& file_material, RenderScene& scene);

/// scene.warnings for the file as a whole: unsupported extensions and ignored core features.
void warn_about_file(const tinygltf::Model& model, const std::string& source, bool animated, RenderScene& scene);

}  // namespace dacrt::gltf
