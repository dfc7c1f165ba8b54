#include "scene/gltf_mesh_instancer.h"

#include <limits>
#include <sstream>

#include "scene/gltf_accessor_reader.h"

namespace dacrt::gltf {

void MeshInstancer::add_instance(size_t mesh_index, const Mat4d& world) {
  const LocalMesh& local = local_mesh(mesh_index);
  if (local.indices.empty()) return;
  if (mesh_.triangle_count() + local.indices.size() / 3 > kMaxTriangles) {
    std::ostringstream msg;
    msg << source_ << ": more than " << kMaxTriangles << " triangles after instancing meshes in nodes";
    throw SceneError(msg.str());
  }
  const auto base = static_cast<uint32_t>(mesh_.positions.size());
  for (const Vec3f& p : local.positions) mesh_.positions.push_back(world.point(p));
  // A mirroring node transform reverses the winding (glTF 2.0 specification, "Transformations"); swap two
  // corners back so that front faces stay counter-clockwise in world space.
  const bool mirrored = world.determinant3() < 0.0;
  for (size_t i = 0; i < local.indices.size(); i += 3) {
    const uint32_t a = local.indices[i], b = local.indices[i + 1], c = local.indices[i + 2];
    if (mirrored) mesh_.indices.insert(mesh_.indices.end(), {base + a, base + c, base + b});
    else mesh_.indices.insert(mesh_.indices.end(), {base + a, base + b, base + c});
  }
}

const MeshInstancer::LocalMesh& MeshInstancer::local_mesh(size_t mesh_index) {
  if (!cache_[mesh_index]) {
    LocalMesh local;
    // Primitives of one mesh often share one POSITION accessor (one vertex buffer, several index ranges): it
    // is read once.
    std::unordered_map<int, VertexRange> ranges;
    const tinygltf::Mesh& mesh = model_.meshes[mesh_index];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      add_primitive(local, ranges, mesh.primitives[p],
                    source_ + ": " + describe("mesh", mesh_index, mesh.name) + " primitive " + std::to_string(p));
    }
    keep_used_vertices(local);
    cache_[mesh_index] = std::move(local);
  }
  return *cache_[mesh_index];
}

/// Drops the vertices no triangle uses (those of skipped primitives, or the unused part of a shared accessor),
/// so that instancing copies only what can be hit; vertices are renumbered in order of first use.
void MeshInstancer::keep_used_vertices(LocalMesh& local) {
  constexpr uint32_t kUnused = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> remap(local.positions.size(), kUnused);
  std::vector<Vec3f> used;
  for (uint32_t& index : local.indices) {
    if (remap[index] == kUnused) {
      remap[index] = static_cast<uint32_t>(used.size());
      used.push_back(local.positions[index]);
    }
    index = remap[index];
  }
  local.positions = std::move(used);
}

void MeshInstancer::add_primitive(LocalMesh& local, std::unordered_map<int, VertexRange>& ranges,
                                  const tinygltf::Primitive& primitive, const std::string& what) {
  const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;  // absent mode means 4
  if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
      mode == TINYGLTF_MODE_LINE_STRIP) {
    return;  // not surfaces: nothing a ray can hit
  }
  if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    throw SceneError(what + ": unknown primitive mode " + std::to_string(mode));
  }
  const auto position = primitive.attributes.find("POSITION");
  // Without positions there is nothing to draw, and the specification asks clients to skip such primitives.
  if (position == primitive.attributes.end()) return;
  auto [range, inserted] = ranges.try_emplace(position->second, VertexRange{0, 0});
  if (inserted) {
    const std::vector<Vec3f> positions = read_positions(model_, position->second, what + ", POSITION");
    if (local.positions.size() + positions.size() >= std::numeric_limits<uint32_t>::max()) {
      throw SceneError(what + ": the mesh has more vertices than 32-bit indices can address");
    }
    range->second = {static_cast<uint32_t>(local.positions.size()), positions.size()};
    local.positions.insert(local.positions.end(), positions.begin(), positions.end());
  }
  const VertexRange vertices = range->second;

  std::vector<uint32_t> indices;
  if (primitive.indices >= 0) {
    indices = read_indices(model_, primitive.indices, what + ", indices");
  } else {
    indices.resize(vertices.count);
    for (size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<uint32_t>(i);
  }
  // Every vertex the primitive uses must exist and be finite; unused ones may hold anything.
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= vertices.count) {
      std::ostringstream msg;
      msg << what << ": index " << indices[i] << " (element " << i << " of accessor " << primitive.indices
          << ") is out of range for " << vertices.count << " vertices";
      throw SceneError(msg.str());
    }
    const Vec3f& p = local.positions[vertices.base + indices[i]];
    if (!is_finite(p)) {
      std::ostringstream msg;
      msg << what << ": vertex " << indices[i] << " of POSITION accessor " << position->second
          << " has a non-finite coordinate (" << p.x << ", " << p.y << ", " << p.z << ")";
      throw SceneError(msg.str());
    }
  }

  auto emit = [&](uint32_t a, uint32_t b, uint32_t c) {
    local.indices.insert(local.indices.end(), {vertices.base + a, vertices.base + b, vertices.base + c});
  };
  const size_t n = indices.size();
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (n % 3 != 0) {
      throw SceneError(what + ": TRIANGLES with " + std::to_string(n) + " vertices, not a multiple of 3");
    }
    for (size_t i = 0; i < n; i += 3) emit(indices[i], indices[i + 1], indices[i + 2]);
    return;
  }
  // Strips and fans (glTF 2.0 specification, "Meshes": triangle i is {p_i, p_(i+1+i%2), p_(i+2-i%2)} for a
  // strip, {p_(i+1), p_(i+2), p_0} for a fan). Triangles with a repeated vertex only stitch strips together and
  // can never be hit, so they are dropped.
  for (size_t i = 0; i + 2 < n; ++i) {
    uint32_t a, b, c;
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      a = indices[i], b = indices[i + 1 + i % 2], c = indices[i + 2 - i % 2];
    } else {
      a = indices[i + 1], b = indices[i + 2], c = indices[0];
    }
    if (a != b && b != c && a != c) emit(a, b, c);
  }
}

}  // namespace dacrt::gltf
