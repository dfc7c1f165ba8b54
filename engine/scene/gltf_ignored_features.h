#pragma once
// Internal to engine/scene: one warning per core glTF 2.0 feature that a file uses and the renderer does not
// show (the README's "glTF 2.0 support" table lists them), so that a render that differs from what the file's
// author saw says why.

#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace dacrt::gltf {

/// Animations (unless `animated`: the loader poses the nodes at a time; the static transforms are rendered),
/// orthographic
/// cameras (skipped), and COLOR_n beyond COLOR_0 (only COLOR_0 multiplies the base colour).
void warn_about_ignored_core_features(const tinygltf::Model& model, const std::string& path,
                                      std::vector<std::string>& warnings, bool animated = false);

}  // namespace dacrt::gltf
