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
#include <sstream>
#include <stdexcept>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_mesh_instancer.h"
#include "scene/gltf_scene_graph.h"

namespace dacrt {
namespace {

using gltf::describe;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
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

/// A glTF camera looks down its local -z with +y up (glTF 2.0 specification, "Cameras"); yfov is in radians.
CameraPose camera_pose(const tinygltf::Model& model, const gltf::CameraNode& node, const BBox3f& bounds,
                       const std::string& source) {
  const tinygltf::Camera& camera = model.cameras[node.camera];
  const std::string what = source + ": " + describe("camera", node.camera, camera.name) + " on " +
                           describe("node", node.node, model.nodes[node.node].name);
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

  const gltf::SceneInstances instances = gltf::collect_scene_instances(model, path);
  const std::vector<gltf::CameraNode>& cameras = instances.cameras;
  if (camera_index >= 0 && static_cast<size_t>(camera_index) >= cameras.size()) {
    throw std::invalid_argument("camera index " + std::to_string(camera_index) + " is out of range: " + path +
                                " has " + std::to_string(cameras.size()) + " perspective camera node(s)");
  }
  gltf::MeshInstancer geometry(model, path);
  for (const gltf::MeshInstance& instance : instances.meshes) geometry.add_instance(instance.mesh, instance.world);

  LoadedScene scene;
  scene.name = std::filesystem::path(path).stem().string();
  scene.mesh = geometry.take();
  if (scene.mesh.triangle_count() == 0) {
    throw SceneError(path + ": the scene has no triangles (no node of it uses a mesh with triangle primitives)");
  }
  validate_mesh(scene.mesh, path);

  const BBox3f bounds = scene.mesh.bounds();
  if (!cameras.empty()) {
    scene.camera = camera_pose(model, cameras[camera_index < 0 ? 0 : size_t(camera_index)], bounds, path);
    scene.camera_from_file = true;
  } else {
    scene.camera = frame_bounds(bounds);
  }
  return scene;
}

}  // namespace dacrt
