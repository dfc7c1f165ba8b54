#pragma once
// The one entry point that turns a user's scene string into geometry: a glTF file path or a procedural name.

#include <string>

#include "scene/loaded_scene.h"

namespace dacrt {

/// A string ending in .gltf or .glb (any case) is loaded as a glTF file (load_gltf_geometry, with
/// `camera_index`); anything else must be a procedural scene name (procedural_scene_names()), which has a
/// single camera, so camera_index must then be -1 or 0.
/// Throws SceneError for a file that cannot be opened ("cannot open ...") or loaded, and std::invalid_argument
/// for an unknown name or a bad camera_index.
LoadedScene load_scene(const std::string& name_or_path, int camera_index = -1);

}  // namespace dacrt
