#pragma once
// Internal to engine/scene: turns glTF mesh instances into one world-space TriangleMesh. Each mesh's triangle
// primitives are read once (TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN; points and lines skipped), checked
// (indices in range, used vertices finite), reduced to the vertices they use, then copied out per instance.

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_scene_graph.h"
#include "scene/triangle_mesh.h"

namespace dacrt::gltf {

class MeshInstancer {
 public:
  /// `source` names the file in error messages; both references must outlive the instancer.
  MeshInstancer(const tinygltf::Model& model, const std::string& source)
      : model_(model), source_(source), cache_(model.meshes.size()) {}

  /// Appends mesh `mesh_index` (in range) transformed by `world`. Throws SceneError for bad primitive data or
  /// when the total would pass kMaxTriangles.
  void add_instance(size_t mesh_index, const Mat4d& world);
  TriangleMesh take() { return std::move(mesh_); }

  /// 2^28 triangles (3 GiB of indices): far beyond the scenes this service is for, and far below 2^32
  /// vertices, so it refuses runaway instancing before memory runs out.
  static constexpr size_t kMaxTriangles = size_t{1} << 28;

 private:
  /// One mesh's triangle primitives in mesh space.
  struct LocalMesh {
    std::vector<Vec3f> positions;
    std::vector<uint32_t> indices;
  };
  /// Where a POSITION accessor's vertices start in the LocalMesh being built, and how many there are.
  struct VertexRange {
    uint32_t base;
    size_t count;
  };

  const LocalMesh& local_mesh(size_t mesh_index);
  static void keep_used_vertices(LocalMesh& local);
  void add_primitive(LocalMesh& local, std::unordered_map<int, VertexRange>& ranges,
                     const tinygltf::Primitive& primitive, const std::string& what);

  const tinygltf::Model& model_;
  const std::string& source_;
  std::vector<std::optional<LocalMesh>> cache_;
  TriangleMesh mesh_;
};

}  // namespace dacrt::gltf
