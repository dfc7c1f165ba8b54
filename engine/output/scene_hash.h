#pragma once
// The dacrt/sceneHash attribute of an output EXR: which scene made this image, checkable by a user.

#include <string>

#include "scene/render_scene.h"

namespace dacrt::output {

/// "sha256:" + 64 hex digits.
/// - A .glb or .gltf file: SHA-256 of the file's bytes (so `sha256sum scene.glb` gives the same digits); for a
///   .gltf that names external buffers or images, their bytes follow the .gltf's in the order the file lists
///   them (buffers, then images), so editing a .bin changes the hash too. A missing external file adds nothing
///   (the loader has already warned about it or failed).
/// - A built-in scene: SHA-256 of the loaded content: positions, indices, normals, UVs, per-triangle materials,
///   every material factor, lights, cameras and texture pixels (floats as stored, little-endian).
/// Throws SceneError when a scene file cannot be read.
std::string scene_hash(const std::string& name_or_path, const RenderScene& scene);

/// Whether the scene argument names a glTF file (ends in .gltf or .glb, any case), the loader's own rule.
bool is_gltf_path(const std::string& name_or_path);

}  // namespace dacrt::output
