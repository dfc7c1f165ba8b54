#include "scene/gltf_skins.h"

#include <cmath>
#include <optional>

#include "scene/gltf_accessor_reader.h"
#include "scene/triangle_mesh.h"

namespace dacrt::gltf {

std::vector<Skin> read_skins(const tinygltf::Model& model, const std::string& source) {
  std::vector<Skin> skins;
  for (size_t k = 0; k < model.skins.size(); ++k) {
    const tinygltf::Skin& in = model.skins[k];
    const std::string what = source + ": " + describe("skin", k, in.name);
    if (in.joints.empty()) throw SceneError(what + " has no joints");
    Skin skin;
    for (int joint : in.joints) {
      if (joint < 0 || size_t(joint) >= model.nodes.size()) {
        throw SceneError(what + " has joint node " + std::to_string(joint) + ", out of range (the file has " +
                         std::to_string(model.nodes.size()) + " nodes)");
      }
      skin.joints.push_back(size_t(joint));
    }
    skin.inverse_bind.resize(skin.joints.size());
    if (in.inverseBindMatrices >= 0) {
      const std::vector<float> m =
          read_animation_values(model, in.inverseBindMatrices, what + ", inverseBindMatrices", 16, false,
                                "inverse bind matrices");
      if (m.size() != 16 * skin.joints.size()) {
        throw SceneError(what + ": " + std::to_string(m.size() / 16) + " inverse bind matrices for " +
                         std::to_string(skin.joints.size()) + " joints");
      }
      for (size_t j = 0; j < skin.joints.size(); ++j) {
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c) {
            const float v = m[16 * j + size_t(c) * 4 + size_t(r)];  // column-major, as every glTF matrix
            if (!std::isfinite(v)) {
              throw SceneError(what + ": inverse bind matrix " + std::to_string(j) + " has a non-finite number");
            }
            skin.inverse_bind[j].m[r][c] = v;
          }
      }
    }
    skins.push_back(std::move(skin));
  }
  return skins;
}

std::vector<Mat4d> joint_matrices(const Skin& skin, const std::vector<Mat4d>& node_world) {
  std::vector<Mat4d> out;
  out.reserve(skin.joints.size());
  for (size_t j = 0; j < skin.joints.size(); ++j) out.push_back(node_world[skin.joints[j]] * skin.inverse_bind[j]);
  return out;
}

void add_mesh_instances(const tinygltf::Model& model, const std::string& source, const SceneInstances& instances,
                        MeshInstancer& instancer, const std::vector<std::optional<std::vector<float>>>* animated_weights) {
  const std::vector<Skin> skins = model.skins.empty() ? std::vector<Skin>{} : read_skins(model, source);
  std::vector<std::vector<Mat4d>> joints(skins.size());
  for (size_t k = 0; k < skins.size(); ++k) joints[k] = joint_matrices(skins[k], instances.node_world);
  for (const MeshInstance& instance : instances.meshes) {
    // Morph weights: the animation's, else the node's own, else the mesh's defaults (glTF 2.0 "Morph Targets").
    std::optional<std::vector<float>> weights;
    if (animated_weights && (*animated_weights)[instance.node]) {
      weights = *(*animated_weights)[instance.node];
    } else if (!model.nodes[instance.node].weights.empty()) {
      const std::vector<double>& w = model.nodes[instance.node].weights;
      weights = std::vector<float>(w.begin(), w.end());
    }
    instancer.add_instance(instance.mesh, instance.world, instance.skin >= 0 ? &joints[size_t(instance.skin)] : nullptr,
                           weights ? &*weights : nullptr);
  }
}

}  // namespace dacrt::gltf
