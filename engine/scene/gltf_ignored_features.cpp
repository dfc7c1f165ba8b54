#include "scene/gltf_ignored_features.h"

#include <cstddef>

namespace dacrt::gltf {
namespace {

std::string count_of(size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

}  // namespace

void warn_about_ignored_core_features(const tinygltf::Model& model, const std::string& path,
                                      std::vector<std::string>& warnings, bool animated) {
  auto warn = [&](const std::string& text) { warnings.push_back(path + ": " + text); };
  if (!model.animations.empty() && !animated) {
    warn("has " + count_of(model.animations.size(), "animation") +
         ": a single frame shows the nodes at their static transforms (a frame range plays them: dacrt-render "
         "--frames, a job's frames)");
  }
  size_t extra_colors = 0;
  for (const tinygltf::Mesh& mesh : model.meshes) {
    for (const tinygltf::Primitive& primitive : mesh.primitives) {
      for (const auto& [name, accessor] : primitive.attributes) {
        extra_colors += name.rfind("COLOR_", 0) == 0 && name != "COLOR_0";
      }
    }
  }

  if (extra_colors > 0) {
    warn(count_of(extra_colors, "attribute") + " COLOR_1 or above: only COLOR_0 multiplies the base colour");
  }
  size_t orthographic = 0;
  for (const tinygltf::Camera& camera : model.cameras) orthographic += camera.type == "orthographic";
  if (orthographic > 0) {
    warn(count_of(orthographic, "orthographic camera") + ": not supported, skipped (cameras are perspective)");
  }
}

}  // namespace dacrt::gltf
