#pragma once
// Internal to engine/scene: glTF 2.0 skins ("Skins"): each joint's matrix is its node's world matrix times
// its inverse bind matrix, and a skinned vertex is the weighted sum of its joints' matrices applied to it
// (the skinned mesh node's own transform is ignored, as the specification requires).

#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_mesh_instancer.h"
#include "scene/gltf_scene_graph.h"

namespace dacrt::gltf {

struct Skin {
  std::vector<size_t> joints;        ///< node indices, checked
  std::vector<Mat4d> inverse_bind;   ///< one per joint (identity when the file gives none)
};

/// Every skin of the file, checked. Throws SceneError naming the file and skin for a joint out of range, an
/// inverseBindMatrices accessor that is not MAT4 FLOAT or whose count is not the joint count, non-finite
/// matrices, or a skin without joints.
std::vector<Skin> read_skins(const tinygltf::Model& model, const std::string& source);

/// world(joint) x inverse_bind(joint), per joint of the skin.
std::vector<Mat4d> joint_matrices(const Skin& skin, const std::vector<Mat4d>& node_world);

/// Adds every mesh instance of the scene to the instancer, skinned where the node has a skin (with the
/// joints' world matrices of `instances`) and morphed by the weights of `animated_weights` (per node, from
/// gltf_animation.h; null or nullopt: the node's own weights, else the mesh's). Throws SceneError for bad
/// skins (read_skins), skinning data or weight counts.
void add_mesh_instances(const tinygltf::Model& model, const std::string& source, const SceneInstances& instances,
                        MeshInstancer& instancer,
                        const std::vector<std::optional<std::vector<float>>>* animated_weights = nullptr);

}  // namespace dacrt::gltf
