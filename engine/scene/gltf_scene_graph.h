#pragma once
// Internal to engine/scene: the glTF node hierarchy of one scene, flattened into world-space mesh instances,
// camera nodes and KHR_lights_punctual light nodes. Checks what the hierarchy can get wrong (indices out of range, a node with two parents or in a
// cycle, malformed transforms) and names the file and node in each SceneError.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "math/vec3.h"

namespace dacrt::gltf {

/// Affine 4x4 in double (rows, column vectors): node hierarchies compose many transforms, and double keeps the
/// composed world matrices exact to float precision at the end.
struct Mat4d {
  double m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};

  Mat4d operator*(const Mat4d& b) const {
    Mat4d r;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        double s = 0;
        for (int k = 0; k < 4; ++k) s += m[i][k] * b.m[k][j];
        r.m[i][j] = s;
      }
    return r;
  }
  void apply(const Vec3f& p, double w, double out[3]) const {
    for (int i = 0; i < 3; ++i) out[i] = m[i][0] * p.x + m[i][1] * p.y + m[i][2] * p.z + m[i][3] * w;
  }
  Vec3f point(const Vec3f& p) const {
    double o[3];
    apply(p, 1.0, o);
    return {float(o[0]), float(o[1]), float(o[2])};
  }
  Vec3f vector(const Vec3f& v) const {
    double o[3];
    apply(v, 0.0, o);
    return {float(o[0]), float(o[1]), float(o[2])};
  }
  double determinant3() const {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
};

/// "mesh 3" or "mesh 3 ('name')": how messages refer to a glTF object.
std::string describe(const char* kind, size_t index, const std::string& name);

struct MeshInstance {
  size_t mesh;  ///< index into model.meshes, checked
  Mat4d world;
  int skin = -1;  ///< the node's skin (index into model.skins, checked), -1 for none
  size_t node = 0;  ///< the node that instances the mesh
};

struct CameraNode {
  size_t node;
  size_t camera;  ///< index into model.cameras, checked; only perspective cameras are collected
  Mat4d world;
};

/// A node carrying a KHR_lights_punctual light ("extensions": {"KHR_lights_punctual": {"light": index}}).
struct LightNode {
  size_t node;
  int light;  ///< as the file says: range checks against model.lights are the caller's (geometry needs none)
  Mat4d world;
};

struct SceneInstances {
  std::vector<MeshInstance> meshes;
  std::vector<CameraNode> cameras;
  std::vector<LightNode> lights;
  /// Every node's world matrix, by node index, for skins' joints (identity for nodes outside the scene's
  /// trees: their parents are unknown to it, so only their own transform applies).
  std::vector<Mat4d> node_world;
};

/// Walks the scene to render: the default scene, else scene 0, else every parentless node when the file has no
/// scenes. Depth-first, roots and children in file order (the order of every list in SceneInstances); a node's world matrix is its parents' times its own
/// (matrix, or T * R * S with a unit quaternion; glTF 2.0 specification, "Transformations").
/// `local_overrides` (one entry per node, or null): a node's entry, when set, replaces its own transform (an
/// animation's pose at some time, gltf_animation.h).
SceneInstances collect_scene_instances(const tinygltf::Model& model, const std::string& source,
                                       const std::vector<std::optional<Mat4d>>* local_overrides = nullptr);

/// T * R * S (glTF 2.0 specification, "Transformations") from a translation, a quaternion (x, y, z, w;
/// normalised here, the identity if zero) and a scale.
Mat4d trs_matrix(const double translation[3], const double rotation[4], const double scale[3]);

}  // namespace dacrt::gltf
