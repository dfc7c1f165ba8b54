#pragma once
// Internal to engine/scene: reads glTF 2.0 accessors into plain arrays, checking every index and byte range
// against the model first, so that a malformed file gives a SceneError and never an out-of-bounds read.
// Covers the accessor features geometry needs (glTF 2.0 specification, "Binary Data Storage"): byteOffset,
// bufferView byteStride, accessors without a bufferView (all zeros), sparse substitution, and the quantized
// integer positions of KHR_mesh_quantization.

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "math/vec3.h"

namespace dacrt::gltf {

/// Reads accessor `accessor_index` as VEC3 positions: FLOAT, or BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT
/// (normalized or not, as KHR_mesh_quantization allows). `where` prefixes every error message ("file: mesh 0
/// primitive 1"). Non-finite values are returned as they are; validate_mesh reports them.
std::vector<Vec3f> read_positions(const tinygltf::Model& model, int accessor_index, const std::string& where);

/// Reads accessor `accessor_index` as SCALAR UNSIGNED_BYTE/UNSIGNED_SHORT/UNSIGNED_INT vertex indices. Range
/// checks against the vertex count are the caller's, who knows it.
std::vector<uint32_t> read_indices(const tinygltf::Model& model, int accessor_index, const std::string& where);

}  // namespace dacrt::gltf
