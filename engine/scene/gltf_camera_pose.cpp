#include "scene/gltf_camera_pose.h"

#include <algorithm>
#include <numbers>

#include "scene/triangle_mesh.h"

namespace dacrt::gltf {

/// A glTF camera looks down its local -z with +y up (glTF 2.0 specification, "Cameras"); yfov is in radians.
CameraPose camera_pose(const tinygltf::Model& model, const CameraNode& node, const BBox3f& bounds,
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

}  // namespace dacrt::gltf
