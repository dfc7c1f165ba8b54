#include "scene/gltf_geometry_loader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_accessor_reader.h"

namespace dacrt {
namespace {

// The mesh after instancing must stay far below 2^32 vertices (32-bit indices) and within memory; 2^28
// triangles (3 GiB of indices) is beyond any scene this service is meant for and refuses runaway instancing.
constexpr size_t kMaxTriangles = size_t{1} << 28;

/// Affine 4x4 in double (rows, column vectors): node hierarchies compose many transforms, and double keeps the
/// composed world matrices exact to float precision at the end.
struct Mat4 {
  double m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};

  Mat4 operator*(const Mat4& b) const {
    Mat4 r;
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

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

std::string named(const char* kind, size_t index, const std::string& name) {
  std::string s = std::string(kind) + " " + std::to_string(index);
  if (!name.empty()) s += " ('" + name + "')";
  return s;
}

std::vector<unsigned char> read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw SceneError("cannot open " + path + ": it is a directory");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw SceneError("cannot open " + path + ": " + std::strerror(errno));
  const std::streamoff size = in.tellg();
  if (size < 0) throw SceneError("cannot open " + path + ": cannot determine its size");
  // tinygltf takes the length as unsigned int.
  if (static_cast<unsigned long long>(size) > std::numeric_limits<unsigned int>::max()) {
    throw SceneError(path + ": files of 4 GiB or more are not supported");
  }
  std::vector<unsigned char> bytes(static_cast<size_t>(size));
  in.seekg(0);
  if (!bytes.empty() && !in.read(reinterpret_cast<char*>(bytes.data()), size)) {
    throw SceneError("cannot read " + path);
  }
  return bytes;
}

/// Geometry needs no pixels: accept every image without decoding it, so that missing or undecodable textures
/// do not fail the load (tinygltf already only warns about missing external image files).
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

tinygltf::Model parse(const std::string& path, bool binary_extension) {
  std::vector<unsigned char> bytes = read_file(path);
  if (bytes.empty()) throw SceneError(path + ": the file is empty");
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skip_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  // The content decides, not the extension: a GLB starts with the magic "glTF" (glTF 2.0 specification,
  // "GLB File Format Specification"), anything else is parsed as JSON.
  const bool glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  try {
    if (glb) {
      ok = loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                       base_dir);
    } else {
      if (binary_extension) {
        throw SceneError(path + ": not a GLB file (it does not start with the magic \"glTF\")");
      }
      ok = loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                      static_cast<unsigned int>(bytes.size()), base_dir);
    }
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    // tinygltf catches JSON syntax errors itself, but a wrongly typed member can still escape as an exception.
    throw SceneError(path + ": invalid glTF: " + e.what());
  }
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw SceneError(path + ": invalid glTF: " + (err.empty() ? "tinygltf gave no reason" : err));
  }
  for (const std::string& extension : model.extensionsRequired) {
    // These change how geometry is stored or instanced; without them the file's triangles cannot be read.
    if (extension == "KHR_draco_mesh_compression" || extension == "EXT_meshopt_compression" ||
        extension == "KHR_meshopt_compression" || extension == "EXT_mesh_gpu_instancing") {
      throw SceneError(path + ": requires the extension " + extension + ", which is not supported");
    }
  }
  return model;
}

Mat4 local_transform(const tinygltf::Node& node, size_t index, const std::string& source) {
  const std::string what = source + ": " + named("node", index, node.name);
  auto check = [&](const std::vector<double>& values, size_t expected, const char* property) {
    if (!values.empty() && values.size() != expected) {
      throw SceneError(what + ": " + property + " has " + std::to_string(values.size()) + " numbers, not " +
                       std::to_string(expected));
    }
    for (double v : values) {
      if (!std::isfinite(v)) throw SceneError(what + ": " + property + " has a non-finite number");
    }
  };
  check(node.matrix, 16, "matrix");
  check(node.translation, 3, "translation");
  check(node.rotation, 4, "rotation");
  check(node.scale, 3, "scale");
  Mat4 local;
  if (!node.matrix.empty()) {
    // glTF stores matrices column-major (glTF 2.0 specification, "Transformations").
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) local.m[r][c] = node.matrix[size_t(c) * 4 + size_t(r)];
    return local;
  }
  // T * R * S, with R from the unit quaternion (x, y, z, w); normalised here, as writers round it.
  double x = 0, y = 0, z = 0, w = 1;
  if (!node.rotation.empty()) {
    x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
    const double norm = std::sqrt(x * x + y * y + z * z + w * w);
    if (!(norm > 1e-12)) throw SceneError(what + ": rotation is a zero quaternion");
    x /= norm, y /= norm, z /= norm, w /= norm;
  }
  const double rotation[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                                 {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                                 {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  const double scale[3] = {node.scale.empty() ? 1.0 : node.scale[0], node.scale.empty() ? 1.0 : node.scale[1],
                           node.scale.empty() ? 1.0 : node.scale[2]};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) local.m[r][c] = rotation[r][c] * scale[c];
    local.m[r][3] = node.translation.empty() ? 0.0 : node.translation[size_t(r)];
  }
  return local;
}

/// One mesh's triangle primitives, gathered once in mesh space and copied out per instance.
struct LocalMesh {
  std::vector<Vec3f> positions;
  std::vector<uint32_t> indices;
};

class GeometryBuilder {
 public:
  GeometryBuilder(const tinygltf::Model& model, const std::string& source)
      : model_(model), source_(source), cache_(model.meshes.size()) {}

  void add_instance(size_t mesh_index, const Mat4& world) {
    const LocalMesh& local = local_mesh(mesh_index);
    if (local.indices.empty()) return;
    if (mesh_.triangle_count() + local.indices.size() / 3 > kMaxTriangles) {
      std::ostringstream msg;
      msg << source_ << ": more than " << kMaxTriangles << " triangles after instancing meshes in nodes";
      throw SceneError(msg.str());
    }
    const auto base = static_cast<uint32_t>(mesh_.positions.size());
    mesh_.positions.reserve(mesh_.positions.size() + local.positions.size());
    for (const Vec3f& p : local.positions) mesh_.positions.push_back(world.point(p));
    // A mirroring node transform reverses the winding (glTF 2.0 specification, "Transformations"); swap two
    // corners back so that front faces stay counter-clockwise in world space.
    const bool mirrored = world.determinant3() < 0.0;
    mesh_.indices.reserve(mesh_.indices.size() + local.indices.size());
    for (size_t i = 0; i < local.indices.size(); i += 3) {
      const uint32_t a = local.indices[i], b = local.indices[i + 1], c = local.indices[i + 2];
      if (mirrored) mesh_.indices.insert(mesh_.indices.end(), {base + a, base + c, base + b});
      else mesh_.indices.insert(mesh_.indices.end(), {base + a, base + b, base + c});
    }
  }

  TriangleMesh take() { return std::move(mesh_); }

 private:
  /// Where a POSITION accessor's vertices start in the LocalMesh being built, and how many there are.
  struct VertexRange {
    uint32_t base;
    size_t count;
  };

  const LocalMesh& local_mesh(size_t mesh_index) {
    if (!cache_[mesh_index]) {
      LocalMesh local;
      // Primitives of one mesh often share one POSITION accessor (one vertex buffer, several index ranges):
      // it is read once.
      std::unordered_map<int, VertexRange> ranges;
      const tinygltf::Mesh& mesh = model_.meshes[mesh_index];
      for (size_t p = 0; p < mesh.primitives.size(); ++p) {
        add_primitive(local, ranges, mesh.primitives[p],
                      source_ + ": " + named("mesh", mesh_index, mesh.name) + " primitive " + std::to_string(p));
      }
      keep_used_vertices(local);
      cache_[mesh_index] = std::move(local);
    }
    return *cache_[mesh_index];
  }

  /// Drops the vertices no triangle uses (those of skipped primitives, or the unused part of a shared
  /// accessor), so that instancing copies only what can be hit; vertices get renumbered in order of first use.
  static void keep_used_vertices(LocalMesh& local) {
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

  void add_primitive(LocalMesh& local, std::unordered_map<int, VertexRange>& ranges,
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
      const std::vector<Vec3f> positions = gltf::read_positions(model_, position->second, what + ", POSITION");
      if (local.positions.size() + positions.size() >= std::numeric_limits<uint32_t>::max()) {
        throw SceneError(what + ": the mesh has more vertices than 32-bit indices can address");
      }
      range->second = {static_cast<uint32_t>(local.positions.size()), positions.size()};
      local.positions.insert(local.positions.end(), positions.begin(), positions.end());
    }
    const VertexRange vertices = range->second;

    std::vector<uint32_t> indices;
    if (primitive.indices >= 0) {
      indices = gltf::read_indices(model_, primitive.indices, what + ", indices");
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
      local.indices.reserve(local.indices.size() + n);
      for (size_t i = 0; i < n; i += 3) emit(indices[i], indices[i + 1], indices[i + 2]);
      return;
    }
    // Strips and fans (glTF 2.0 specification, "Meshes": triangle i is {p_i, p_(i+1+i%2), p_(i+2-i%2)} for a
    // strip, {p_(i+1), p_(i+2), p_0} for a fan). Triangles with a repeated vertex only stitch strips together
    // and can never be hit, so they are dropped.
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

  const tinygltf::Model& model_;
  const std::string& source_;
  std::vector<std::optional<LocalMesh>> cache_;
  TriangleMesh mesh_;
};

struct CameraNode {
  size_t node;
  size_t camera;
  Mat4 world;
};

/// Checks that the nodes form a forest (glTF 2.0 specification, "Nodes and Hierarchy": each node has at most
/// one parent) and returns each node's parent, -1 for roots.
std::vector<long> node_parents(const tinygltf::Model& model, const std::string& source) {
  std::vector<long> parent(model.nodes.size(), -1);
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    for (int child : model.nodes[n].children) {
      if (child < 0 || static_cast<size_t>(child) >= model.nodes.size()) {
        std::ostringstream msg;
        msg << source << ": " << named("node", n, model.nodes[n].name) << " has child " << child
            << ", out of range (the file has " << model.nodes.size() << " nodes)";
        throw SceneError(msg.str());
      }
      if (size_t(child) == n) {
        throw SceneError(source + ": " + named("node", n, model.nodes[n].name) +
                         " is its own child: glTF nodes must form trees");
      }
      if (parent[size_t(child)] >= 0) {
        std::ostringstream msg;
        msg << source << ": node " << child << " has two parents, nodes " << parent[size_t(child)] << " and " << n
            << ": glTF nodes must form trees";
        throw SceneError(msg.str());
      }
      parent[size_t(child)] = long(n);
    }
  }
  return parent;
}

/// The scene's root nodes: those of the default scene, else of scene 0, else every parentless node.
std::vector<size_t> scene_roots(const tinygltf::Model& model, const std::vector<long>& parent,
                                const std::string& source) {
  std::vector<size_t> roots;
  if (model.scenes.empty()) {
    for (size_t n = 0; n < model.nodes.size(); ++n)
      if (parent[n] < 0) roots.push_back(n);
    return roots;
  }
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (static_cast<size_t>(scene) >= model.scenes.size()) {
    std::ostringstream msg;
    msg << source << ": the default scene " << scene << " is out of range (the file has " << model.scenes.size()
        << " scenes)";
    throw SceneError(msg.str());
  }
  for (int node : model.scenes[size_t(scene)].nodes) {
    if (node < 0 || static_cast<size_t>(node) >= model.nodes.size()) {
      std::ostringstream msg;
      msg << source << ": scene " << scene << " lists node " << node << ", out of range (the file has "
          << model.nodes.size() << " nodes)";
      throw SceneError(msg.str());
    }
    roots.push_back(size_t(node));
  }
  return roots;
}

/// Depth-first over the scene's trees (children in file order), instancing meshes and collecting camera nodes.
/// Iterative, so a deep hierarchy cannot overflow the stack; a node reached twice means the file's hierarchy is
/// not a forest (a root that is also a child, or a cycle through a root) and is refused.
void walk_scene(const tinygltf::Model& model, const std::vector<size_t>& roots, const std::string& source,
                GeometryBuilder& geometry, std::vector<CameraNode>& cameras) {
  std::vector<char> visited(model.nodes.size(), 0);
  std::vector<std::pair<size_t, Mat4>> stack;
  for (auto root = roots.rbegin(); root != roots.rend(); ++root) stack.emplace_back(*root, Mat4{});
  while (!stack.empty()) {
    const auto [index, parent_world] = stack.back();
    stack.pop_back();
    const tinygltf::Node& node = model.nodes[index];
    if (visited[index]) {
      throw SceneError(source + ": " + named("node", index, node.name) +
                       " is reached twice from the scene's roots: glTF nodes must form disjoint trees");
    }
    visited[index] = 1;
    const Mat4 world = parent_world * local_transform(node, index, source);
    if (node.mesh >= 0) {
      if (static_cast<size_t>(node.mesh) >= model.meshes.size()) {
        std::ostringstream msg;
        msg << source << ": " << named("node", index, node.name) << " uses mesh " << node.mesh
            << ", out of range (the file has " << model.meshes.size() << " meshes)";
        throw SceneError(msg.str());
      }
      geometry.add_instance(size_t(node.mesh), world);
    }
    if (node.camera >= 0) {
      if (static_cast<size_t>(node.camera) >= model.cameras.size()) {
        std::ostringstream msg;
        msg << source << ": " << named("node", index, node.name) << " uses camera " << node.camera
            << ", out of range (the file has " << model.cameras.size() << " cameras)";
        throw SceneError(msg.str());
      }
      if (model.cameras[size_t(node.camera)].type == "perspective") cameras.push_back({index, size_t(node.camera), world});
    }
    for (auto child = node.children.rbegin(); child != node.children.rend(); ++child) {
      stack.emplace_back(size_t(*child), world);
    }
  }
}

/// A glTF camera looks down its local -z with +y up (glTF 2.0 specification, "Cameras"); yfov is in radians.
CameraPose camera_pose(const tinygltf::Model& model, const CameraNode& node, const BBox3f& bounds,
                       const std::string& source) {
  const tinygltf::Camera& camera = model.cameras[node.camera];
  const std::string what = source + ": " + named("camera", node.camera, camera.name) + " on " +
                           named("node", node.node, model.nodes[node.node].name);
  const double yfov = camera.perspective.yfov;
  if (!(yfov > 0.0 && yfov < std::numbers::pi)) {
    throw SceneError(what + ": yfov " + std::to_string(yfov) + " is not in (0, pi) radians");
  }
  const Vec3f eye = node.world.point({0.f, 0.f, 0.f});
  const Vec3f forward = node.world.vector({0.f, 0.f, -1.f});
  const Vec3f up = node.world.vector({0.f, 1.f, 0.f});
  if (!is_finite(eye) || !is_finite(forward) || !is_finite(up) || !(length(forward) > 0.f) ||
      !(length(cross(forward, up)) > 1e-6f * length(forward) * length(up))) {
    throw SceneError(what + ": the node's transform gives no usable view direction (zero, non-finite or "
                            "degenerate scale)");
  }
  // Any point ahead defines the direction; one at the scene's scale keeps eye and target well apart in float.
  const float distance = std::max({length(bounds.center() - eye), 0.5f * length(bounds.extent()), 1e-3f});
  CameraPose pose;
  pose.eye = eye;
  pose.target = eye + normalize(forward) * distance;
  pose.up = normalize(up);
  pose.vertical_fov_degrees = float(yfov * 180.0 / std::numbers::pi);
  return pose;
}

}  // namespace

LoadedScene load_gltf_geometry(const std::string& path, int camera_index) {
  if (camera_index < -1) {
    throw std::invalid_argument("camera index " + std::to_string(camera_index) +
                                " is invalid: use -1 (the file's first camera, if any) or a camera node index >= 0");
  }
  const std::string extension = lower(std::filesystem::path(path).extension().string());
  if (extension != ".gltf" && extension != ".glb") {
    throw SceneError(path + ": unsupported file extension '" + extension + "' (expected .gltf or .glb)");
  }
  const tinygltf::Model model = parse(path, extension == ".glb");

  GeometryBuilder geometry(model, path);
  std::vector<CameraNode> cameras;
  walk_scene(model, scene_roots(model, node_parents(model, path), path), path, geometry, cameras);

  LoadedScene scene;
  scene.name = std::filesystem::path(path).stem().string();
  scene.mesh = geometry.take();
  if (scene.mesh.triangle_count() == 0) {
    throw SceneError(path + ": the scene has no triangles (no node of it uses a mesh with triangle primitives)");
  }
  validate_mesh(scene.mesh, path);

  const BBox3f bounds = scene.mesh.bounds();
  if (camera_index >= 0 && static_cast<size_t>(camera_index) >= cameras.size()) {
    throw std::invalid_argument("camera index " + std::to_string(camera_index) + " is out of range: " + path +
                                " has " + std::to_string(cameras.size()) + " perspective camera node(s)");
  }
  if (!cameras.empty()) {
    scene.camera = camera_pose(model, cameras[camera_index < 0 ? 0 : size_t(camera_index)], bounds, path);
    scene.camera_from_file = true;
  } else {
    scene.camera = frame_bounds(bounds);
  }
  return scene;
}

}  // namespace dacrt
