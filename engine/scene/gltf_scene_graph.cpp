#include "scene/gltf_scene_graph.h"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <sstream>
#include <utility>

#include "scene/triangle_mesh.h"

namespace dacrt::gltf {
namespace {

Mat4d local_transform(const tinygltf::Node& node, size_t index, const std::string& source) {
  const std::string what = source + ": " + describe("node", index, node.name);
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
  Mat4d local;
  if (!node.matrix.empty()) {
    // glTF stores matrices column-major (glTF 2.0 specification, "Transformations").
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) local.m[r][c] = node.matrix[size_t(c) * 4 + size_t(r)];
    return local;
  }
  if (!node.rotation.empty()) {
    const double norm2 = node.rotation[0] * node.rotation[0] + node.rotation[1] * node.rotation[1] +
                         node.rotation[2] * node.rotation[2] + node.rotation[3] * node.rotation[3];
    if (!(std::sqrt(norm2) > 1e-12)) throw SceneError(what + ": rotation is a zero quaternion");
  }
  const double t[3] = {node.translation.empty() ? 0.0 : node.translation[0],
                       node.translation.empty() ? 0.0 : node.translation[1],
                       node.translation.empty() ? 0.0 : node.translation[2]};
  const double r[4] = {node.rotation.empty() ? 0.0 : node.rotation[0], node.rotation.empty() ? 0.0 : node.rotation[1],
                       node.rotation.empty() ? 0.0 : node.rotation[2], node.rotation.empty() ? 1.0 : node.rotation[3]};
  const double sc[3] = {node.scale.empty() ? 1.0 : node.scale[0], node.scale.empty() ? 1.0 : node.scale[1],
                        node.scale.empty() ? 1.0 : node.scale[2]};
  return trs_matrix(t, r, sc);
}

/// Checks that the nodes form a forest (glTF 2.0 specification, "Nodes and Hierarchy": each node has at most
/// one parent) and returns each node's parent, -1 for roots.
std::vector<long> node_parents(const tinygltf::Model& model, const std::string& source) {
  std::vector<long> parent(model.nodes.size(), -1);
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    for (int child : model.nodes[n].children) {
      if (child < 0 || static_cast<size_t>(child) >= model.nodes.size()) {
        std::ostringstream msg;
        msg << source << ": " << describe("node", n, model.nodes[n].name) << " has child " << child
            << ", out of range (the file has " << model.nodes.size() << " nodes)";
        throw SceneError(msg.str());
      }
      if (size_t(child) == n) {
        throw SceneError(source + ": " + describe("node", n, model.nodes[n].name) +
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

/// The light index of a node's KHR_lights_punctual object; -1 (out of range for every file) unless it is an
/// integer that fits an int.
int light_reference(const tinygltf::Value& value) {
  if (value.IsInt()) return value.Get<int>();
  if (value.IsReal()) {
    const double v = value.Get<double>();
    if (v >= 0.0 && v <= 2147483647.0 && v == std::floor(v)) return int(v);
  }
  return -1;
}

/// Depth-first over the scene's trees (children in file order), collecting mesh instances, camera and light
/// nodes.
/// Iterative, so a deep hierarchy cannot overflow the stack; a node reached twice means the file's hierarchy is
/// not a forest (a root that is also a child, or a cycle through a root) and is refused. Returns which nodes it
/// reached.
std::vector<char> walk_scene(const tinygltf::Model& model, const std::vector<size_t>& roots, const std::string& source,
                             const std::vector<std::optional<Mat4d>>* locals, SceneInstances& out) {
  std::vector<char> visited(model.nodes.size(), 0);
  std::vector<std::pair<size_t, Mat4d>> stack;
  for (auto root = roots.rbegin(); root != roots.rend(); ++root) stack.emplace_back(*root, Mat4d{});
  while (!stack.empty()) {
    const auto [index, parent_world] = stack.back();
    stack.pop_back();
    const tinygltf::Node& node = model.nodes[index];
    if (visited[index]) {
      throw SceneError(source + ": " + describe("node", index, node.name) +
                       " is reached twice from the scene's roots: glTF nodes must form disjoint trees");
    }
    visited[index] = 1;
    const Mat4d world =
        parent_world * (locals && (*locals)[index] ? *(*locals)[index] : local_transform(node, index, source));
    out.node_world[index] = world;
    if (node.mesh >= 0) {
      if (static_cast<size_t>(node.mesh) >= model.meshes.size()) {
        std::ostringstream msg;
        msg << source << ": " << describe("node", index, node.name) << " uses mesh " << node.mesh
            << ", out of range (the file has " << model.meshes.size() << " meshes)";
        throw SceneError(msg.str());
      }
      if (node.skin >= 0 && size_t(node.skin) >= model.skins.size()) {
        throw SceneError(source + ": " + describe("node", index, node.name) + " uses skin " +
                         std::to_string(node.skin) + ", out of range (the file has " +
                         std::to_string(model.skins.size()) + " skins)");
      }
      out.meshes.push_back({size_t(node.mesh), world, node.skin, index});
    }
    if (node.camera >= 0) {
      if (static_cast<size_t>(node.camera) >= model.cameras.size()) {
        std::ostringstream msg;
        msg << source << ": " << describe("node", index, node.name) << " uses camera " << node.camera
            << ", out of range (the file has " << model.cameras.size() << " cameras)";
        throw SceneError(msg.str());
      }
      if (model.cameras[size_t(node.camera)].type == "perspective") {
        out.cameras.push_back({index, size_t(node.camera), world});
      }
    }
    const auto lights = node.extensions.find("KHR_lights_punctual");
    if (lights != node.extensions.end() && lights->second.IsObject() && lights->second.Has("light")) {
      out.lights.push_back({index, light_reference(lights->second.Get("light")), world});
    }
    for (auto child = node.children.rbegin(); child != node.children.rend(); ++child) {
      stack.emplace_back(size_t(*child), world);
    }
  }
  return visited;
}

}  // namespace

Mat4d trs_matrix(const double translation[3], const double rotation[4], const double scale[3]) {
  // R from the unit quaternion (x, y, z, w), normalised here, as writers (and interpolation) round it.
  double x = rotation[0], y = rotation[1], z = rotation[2], w = rotation[3];
  const double norm = std::sqrt(x * x + y * y + z * z + w * w);
  if (norm > 1e-12) x /= norm, y /= norm, z /= norm, w /= norm;
  else x = y = z = 0, w = 1;
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  Mat4d local;
  for (int row = 0; row < 3; ++row) {
    for (int c = 0; c < 3; ++c) local.m[row][c] = r[row][c] * scale[c];
    local.m[row][3] = translation[row];
  }
  return local;
}

std::string describe(const char* kind, size_t index, const std::string& name) {
  std::string s = std::string(kind) + " " + std::to_string(index);
  if (!name.empty()) s += " ('" + name + "')";
  return s;
}

SceneInstances collect_scene_instances(const tinygltf::Model& model, const std::string& source,
                                       const std::vector<std::optional<Mat4d>>* local_overrides) {
  if (local_overrides && local_overrides->size() != model.nodes.size()) {
    throw std::invalid_argument("collect_scene_instances: " + std::to_string(local_overrides->size()) +
                                " local transforms for " + std::to_string(model.nodes.size()) + " nodes");
  }
  SceneInstances instances;
  instances.node_world.resize(model.nodes.size());
  const std::vector<long> parents = node_parents(model, source);
  std::vector<char> reached = walk_scene(model, scene_roots(model, parents, source), source, local_overrides, instances);
  // Nodes outside the scene's trees (a skin's joints may be): their world matrix through their own parents.
  const auto local = [&](size_t n) {
    return local_overrides && (*local_overrides)[n] ? *(*local_overrides)[n] : local_transform(model.nodes[n], n, source);
  };
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    if (reached[n]) continue;
    std::vector<size_t> chain;  // n, its parent, ... up to a root or a node already known
    for (long at = long(n); at >= 0 && !reached[size_t(at)]; at = parents[size_t(at)]) {
      if (chain.size() > model.nodes.size()) {
        throw SceneError(source + ": " + describe("node", n, model.nodes[n].name) +
                         " is in a cycle of parents: glTF nodes must form trees");
      }
      chain.push_back(size_t(at));
    }
    const long top = parents[chain.back()];
    Mat4d world = top >= 0 ? instances.node_world[size_t(top)] : Mat4d{};
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      world = world * local(*it);
      instances.node_world[*it] = world;
      reached[*it] = 1;
    }
  }
  return instances;
}

}  // namespace dacrt::gltf
