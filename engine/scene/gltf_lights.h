#pragma once
// Internal to engine/scene: KHR_lights_punctual lights placed by their nodes. A light sits at its node's
// origin and shines down the node's local -z (the extension's specification, "Adding Light Instances to
// Nodes"); the node's scale moves it but changes none of its properties.

#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_scene_graph.h"
#include "scene/render_scene.h"

namespace dacrt::gltf {

/// The world-space light of a light node. Values outside the extension's ranges are repaired with a warning;
/// an unknown light type is skipped with a warning (nullopt). Throws SceneError naming `source` and the node
/// for a light index out of range or a transform that gives no finite position or direction.
std::optional<PunctualLight> read_light(const tinygltf::Model& model, const LightNode& node, const std::string& source,
                                        std::vector<std::string>& warnings);

}  // namespace dacrt::gltf
