#pragma once
// Internal to engine/scene: reads glTF 2.0 accessors into plain arrays, checking every index and byte range
// against the model first, so that a malformed file gives a SceneError and never an out-of-bounds read.
// Covers the accessor features meshes need (glTF 2.0 specification, "Binary Data Storage"): byteOffset,
// bufferView byteStride, accessors without a bufferView (all zeros), sparse substitution, normalized integer
// texture coordinates, and the quantized attributes of KHR_mesh_quantization.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <tiny_gltf.h>

#include "math/vec3.h"

namespace dacrt::gltf {

/// Reads accessor `accessor_index` as VEC3 positions: FLOAT, or BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT
/// (normalized or not, as KHR_mesh_quantization allows). `where` prefixes every error message ("file: mesh 0
/// primitive 1"). Non-finite values are returned as they are; validate_mesh reports them.
std::vector<Vec3f> read_positions(const tinygltf::Model& model, int accessor_index, const std::string& where);

/// Reads accessor `accessor_index` as VEC3 normals: FLOAT, or normalized BYTE/SHORT (KHR_mesh_quantization).
/// Returned as stored (not renormalised, non-finite values kept).
std::vector<Vec3f> read_normals(const tinygltf::Model& model, int accessor_index, const std::string& where);

/// Reads an animation sampler's input or output: `components` floats per element (1 = SCALAR, 3 = VEC3,
/// 4 = VEC4, checked), FLOAT, or with `normalized_integers` also normalized BYTE/UNSIGNED_BYTE/SHORT/
/// UNSIGNED_SHORT (what glTF allows for rotations and morph weights). `what_values` names them in errors.
std::vector<float> read_animation_values(const tinygltf::Model& model, int accessor_index, const std::string& where,
                                         int components, bool normalized_integers, const char* what_values);

/// Reads JOINTS_n: VEC4 UNSIGNED_BYTE or UNSIGNED_SHORT joint indices, 4 per vertex (range checks against the
/// skin are the caller's).
std::vector<uint32_t> read_joints(const tinygltf::Model& model, int accessor_index, const std::string& where);

/// Reads WEIGHTS_n: VEC4 FLOAT or normalized UNSIGNED_BYTE / UNSIGNED_SHORT, 4 per vertex, as stored.
std::vector<float> read_weights(const tinygltf::Model& model, int accessor_index, const std::string& where);

/// Reads accessor `accessor_index` as VEC4 tangents, four floats per element (x, y, z, w; w = +-1 is the
/// bitangent's handedness): FLOAT, or normalized BYTE/SHORT (KHR_mesh_quantization). Returned as stored.
std::vector<float> read_tangents(const tinygltf::Model& model, int accessor_index, const std::string& where);

/// Reads accessor `accessor_index` as VEC2 texture coordinates, two floats per element (u, v): FLOAT,
/// UNSIGNED_BYTE/UNSIGNED_SHORT (normalized to [0, 1] in core glTF), or BYTE/SHORT and unnormalized integers
/// (KHR_mesh_quantization).
std::vector<float> read_texcoords(const tinygltf::Model& model, int accessor_index, const std::string& where);

/// Reads accessor `accessor_index` as COLOR_n, four floats per element (r, g, b, a): VEC3 (alpha 1) or VEC4
/// of FLOAT or normalized UNSIGNED_BYTE / UNSIGNED_SHORT (c / 255, c / 65535).
std::vector<float> read_colors(const tinygltf::Model& model, int accessor_index, const std::string& where);

/// The bytes of bufferView `view_index` (an embedded image), after checking the view and its buffer range.
std::pair<const unsigned char*, size_t> buffer_view_bytes(const tinygltf::Model& model, int view_index,
                                                          const std::string& what);

/// Reads accessor `accessor_index` as SCALAR UNSIGNED_BYTE/UNSIGNED_SHORT/UNSIGNED_INT vertex indices. Range
/// checks against the vertex count are the caller's, who knows it.
std::vector<uint32_t> read_indices(const tinygltf::Model& model, int accessor_index, const std::string& where);

}  // namespace dacrt::gltf
