#pragma once
// Internal to engine/scene: the CameraPose of a glTF perspective camera node.

#include <string>

#include <tiny_gltf.h>

#include "math/bbox.h"
#include "scene/camera_pose.h"
#include "scene/gltf_scene_graph.h"

namespace dacrt::gltf {

/// The pose of `node` (a perspective camera node from collect_scene_instances); `bounds` only sets how far
/// ahead the target is put. Throws SceneError naming `source`, the camera and the node for a yfov outside
/// (0, pi) or a transform with no usable view direction.
CameraPose camera_pose(const tinygltf::Model& model, const CameraNode& node, const BBox3f& bounds,
                       const std::string& source);

}  // namespace dacrt::gltf
