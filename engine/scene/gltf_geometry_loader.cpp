#include "scene/gltf_geometry_loader.h"

#include <filesystem>
#include <stdexcept>
#include <vector>

#include <tiny_gltf.h>

#include "scene/gltf_camera_pose.h"
#include "scene/gltf_mesh_instancer.h"
#include "scene/gltf_skins.h"
#include "scene/gltf_model_file.h"
#include "scene/gltf_scene_graph.h"

namespace dacrt {

LoadedScene load_gltf_geometry(const std::string& path, int camera_index) {
  if (camera_index < -1) {
    throw std::invalid_argument("camera index " + std::to_string(camera_index) +
                                " is invalid: use -1 (the file's first camera, if any) or a camera node index >= 0");
  }
  const tinygltf::Model model = gltf::read_gltf_model(path, gltf::ImageBytes::skip);

  const gltf::SceneInstances instances = gltf::collect_scene_instances(model, path);
  const std::vector<gltf::CameraNode>& cameras = instances.cameras;
  if (camera_index >= 0 && static_cast<size_t>(camera_index) >= cameras.size()) {
    throw std::invalid_argument("camera index " + std::to_string(camera_index) + " is out of range: " + path +
                                " has " + std::to_string(cameras.size()) + " perspective camera node(s)");
  }
  gltf::MeshInstancer geometry(model, path);
  gltf::add_mesh_instances(model, path, instances, geometry);

  LoadedScene scene;
  scene.name = std::filesystem::path(path).stem().string();
  scene.mesh = geometry.take();
  gltf::check_scene_mesh(scene.mesh, path);

  const BBox3f bounds = scene.mesh.bounds();
  if (!cameras.empty()) {
    scene.camera = gltf::camera_pose(model, cameras[camera_index < 0 ? 0 : size_t(camera_index)], bounds, path);
    scene.camera_from_file = true;
  } else {
    scene.camera = frame_bounds(bounds);
  }
  return scene;
}

}  // namespace dacrt
