#pragma once
// Internal to engine/scene: turns glTF mesh instances into one world-space TriangleMesh. Each mesh's triangle
// primitives are read once (TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN; points and lines skipped), checked
// (indices in range, used vertices finite), reduced to the vertices they use, then copied out per instance.
// With Attributes::shading it also carries what the renderer shades with: normals (transformed by the inverse
// transpose of the node's matrix, or computed in world space), TANGENT (transformed by the matrix), every
// TEXCOORD_n, COLOR_0 and each triangle's material.

#include <cstdint>
#include <functional>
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
  enum class Attributes {
    positions,  ///< only what tracers need
    shading,    ///< also NORMAL, TANGENT, TEXCOORD_n, COLOR_0 and materials (see Shading)
  };

  /// Per vertex of take()'s mesh and per triangle, with Attributes::shading (empty otherwise).
  struct Shading {
    std::vector<Vec3f> normals;          ///< world space, unit length; zero: flat (the primitive has no NORMAL)
    std::vector<float> uvs;              ///< 2 per vertex, 0 where the primitive has no TEXCOORD_0
    std::vector<std::vector<float>> extra_uvs;  ///< [k]: TEXCOORD_(k+1), 2 per vertex (0 where absent); one
                                                ///< set per index some primitive of the file has
    std::vector<float> colors;           ///< COLOR_0, 4 per vertex (1 where absent); empty if no primitive has it
    std::vector<float> tangents;         ///< TANGENT, world space: unit xyz and w = +-1 per vertex, all 0 where
                                         ///< absent or unusable; empty if no primitive has it
    std::vector<int> triangle_material;  ///< the primitive's material index (checked), -1 for none
    std::vector<std::string> warnings;   ///< data that was replaced (unusable normals, non-finite uvs)
  };

  /// What a primitive without NORMAL is shaded with. glTF 2.0 §3.7.2.1: "When normals are not specified, client
  /// implementations MUST calculate flat normals"; smooth (area-weighted vertex normals) is what older exports
  /// relied on some renderers to do.
  enum class MissingNormals { flat, smooth };

  /// `source` names the file in error messages; both references must outlive the instancer.
  MeshInstancer(const tinygltf::Model& model, const std::string& source, Attributes attributes = Attributes::positions,
                MissingNormals missing_normals = MissingNormals::flat);

  /// Appends mesh `mesh_index` (in range) transformed by `world`, or, with `joint_matrices` (a skin's, see
  /// gltf_skins.h) and a mesh with JOINTS_n/WEIGHTS_n, skinned: each vertex by the weighted sum of its joints'
  /// matrices (glTF 2.0 "Skins"; `world` is then ignored; weights renormalised, with a warning when a sum is
  /// off by more than 1%), normals by its inverse transpose. Throws SceneError for bad primitive data, a vertex
  /// whose weights sum to zero, joints outside the skin, or when the total would pass kMaxTriangles.
  /// With `morph_weights` (one per morph target of the mesh), the targets' POSITION and NORMAL displacements
  /// are added first, each times its weight (glTF 2.0 "Morph Targets"); null: the mesh's default weights.
  void add_instance(size_t mesh_index, const Mat4d& world, const std::vector<Mat4d>* joint_matrices = nullptr,
                    const std::vector<float>* morph_weights = nullptr);
  TriangleMesh take() { return std::move(mesh_); }
  /// Starts the next pose of the same file (AnimatedGltfScene): the output is emptied, the meshes already read
  /// and checked stay cached, so a frame re-evaluates transforms, skins and morphs without decoding accessors.
  void clear_output() {
    mesh_ = {};
    shading_ = {};
  }
  Shading take_shading() { return std::move(shading_); }

  /// 2^28 triangles (3 GiB of indices): far beyond the scenes this service is for, and far below 2^32
  /// vertices, so it refuses runaway instancing before memory runs out.
  static constexpr size_t kMaxTriangles = size_t{1} << 28;

 private:
  /// Where a vertex's shading normal comes from.
  enum NormalSource : char {
    computed_normal = 0,  ///< zero or non-finite in the file (or absent, MissingNormals::smooth): area-weighted, per instance
    from_file = 1,        ///< the file's NORMAL, transformed
    flat = 2,             ///< absent, MissingNormals::flat: stored as zero, so the renderer shades with the face normal
  };
  /// One mesh's triangle primitives in mesh space.
  struct LocalMesh {
    std::vector<Vec3f> positions;
    std::vector<uint32_t> indices;
    // Attributes::shading only, per vertex and per triangle:
    std::vector<Vec3f> normals;      ///< as the file stores them
    std::vector<char> has_normal;    ///< a NormalSource per vertex
    std::vector<float> uvs;          ///< 2 per vertex
    std::vector<std::vector<float>> extra_uvs;  ///< TEXCOORD_1.., 2 per vertex each
    std::vector<float> colors;       ///< COLOR_0, 4 per vertex (when the file has any)
    std::vector<float> tangents;     ///< TANGENT as stored, 4 per vertex (when the file has any; 0 where absent)
    // Morph targets: per target, a displacement per vertex (zero where a primitive's target lacks it).
    std::vector<std::vector<Vec3f>> target_positions, target_normals;
    // With skins, for geometry and shading alike: 4 x skin_sets_ per vertex (JOINTS_0..., 0 where absent).
    std::vector<uint32_t> joints;
    std::vector<float> weights;
    std::vector<int> triangle_material;
  };
  /// Primitives share vertices only when they read the same accessors and use the same material (positions
  /// only: the same POSITION accessor), so a vertex never mixes attributes of two materials.
  struct VertexKey {
    int position, normal, tangent, color, material;
    std::vector<int> texcoords;  ///< TEXCOORD_0.. accessors (-1: absent)
    std::vector<int> skinning;   ///< JOINTS_k, WEIGHTS_k accessors in pairs (-1: absent)
    bool operator==(const VertexKey&) const = default;
  };
  struct VertexKeyHash {
    size_t operator()(const VertexKey& k) const {
      size_t h = std::hash<int>()(k.position);
      for (int v : {k.normal, k.tangent, k.color, k.material}) h = h * 1000003u ^ std::hash<int>()(v);
      for (int v : k.texcoords) h = h * 1000003u ^ std::hash<int>()(v);
      for (int v : k.skinning) h = h * 1000003u ^ std::hash<int>()(v);
      return h;
    }
  };
  /// Where a primitive's vertices start in the LocalMesh being built, and how many there are.
  struct VertexRange {
    uint32_t base;
    size_t count;
  };
  using VertexRanges = std::unordered_map<VertexKey, VertexRange, VertexKeyHash>;

  const LocalMesh& local_mesh(size_t mesh_index);
  static void keep_used_vertices(LocalMesh& local);
  void add_primitive(LocalMesh& local, VertexRanges& ranges, const tinygltf::Primitive& primitive, size_t mesh_index,
                     const std::string& what);
  void read_shading_attributes(LocalMesh& local, const tinygltf::Primitive& primitive, size_t vertex_count,
                               const std::string& what);
  void read_skinning_attributes(LocalMesh& local, const tinygltf::Primitive& primitive, size_t vertex_count,
                                const std::string& what);
  std::vector<Mat4d> vertex_skin_matrices(const LocalMesh& local, const std::vector<Mat4d>& joints,
                                          size_t mesh_index);
  void add_tangents(const LocalMesh& local, const Mat4d& world, const std::vector<Mat4d>* skinned);
  void read_morph_targets(LocalMesh& local, const tinygltf::Primitive& primitive, size_t vertex_count,
                          size_t mesh_index, const std::string& what);
  void add_shading(const LocalMesh& local, const std::vector<Vec3f>& local_normals, const Mat4d& world,
                   const std::vector<Mat4d>* skinned, const std::vector<Vec3f>& world_positions,
                   const std::vector<uint32_t>& world_indices);

  const tinygltf::Model& model_;
  const std::string& source_;
  Attributes attributes_;
  MissingNormals missing_normals_;
  size_t uv_sets_ = 1;       ///< TEXCOORD_0 .. TEXCOORD_(uv_sets_ - 1): the highest index any primitive has
  bool has_colors_ = false;    ///< some primitive has COLOR_0
  bool has_tangents_ = false;  ///< some primitive has TANGENT
  size_t skin_sets_ = 0;       ///< JOINTS_0 .. JOINTS_(skin_sets_ - 1) read, when the file has skins
  std::vector<std::optional<LocalMesh>> cache_;
  TriangleMesh mesh_;
  Shading shading_;
};

}  // namespace dacrt::gltf
