#pragma once
// Internal to engine/scene: glTF 2.0 materials (core pbrMetallicRoughness, normal and emissive textures, alpha
// modes, doubleSided) with KHR_materials_emissive_strength, KHR_materials_transmission and KHR_materials_ior.
// Values outside the range the specification allows are clamped into it, and an unreadable value takes its
// default, each with a warning: a material never fails a load.

#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_textures.h"
#include "scene/render_scene.h"

namespace dacrt::gltf {

/// Reads model.materials[index] (in range); its textures are requested from `textures` (decoded later).
Material read_material(const tinygltf::Model& model, size_t index, TextureTable& textures, const std::string& source,
                       std::vector<std::string>& warnings);

}  // namespace dacrt::gltf
