#pragma once
// Where a render looks from: a look-at pose plus the vertical field of view, from a glTF camera node or framed.

#include <optional>
#include <string>

#include "math/bbox.h"
#include "math/vec3.h"

namespace dacrt {

struct CameraPose {
  Vec3f eye, target;
  Vec3f up{0.f, 1.f, 0.f};  ///< need not be orthogonal to (target - eye), only not parallel to it
  float vertical_fov_degrees = 45.f;
};

/// What the caller calls each part of a pose in its messages: "--eye" on the command line, "camera.pose.eye" in
/// the service's JSON.
struct CameraPoseNames {
  std::string eye = "eye", target = "target", up = "up", fov = "vertical field of view";
};

/// The first part of a pose that the camera cannot use, and why ("must not be parallel to the viewing direction").
struct CameraPoseProblem {
  std::string field;    ///< one of the CameraPoseNames
  std::string message;  ///< without the field's name
};

/// Checks a pose as PinholeCamera computes its frame, in float: every vector finite, eye != target, up neither
/// zero nor parallel to target - eye, and 0 < vertical field of view < 180 degrees. The one check of a pose, for
/// the renderer, the service and the command line alike. std::nullopt when the pose is usable.
std::optional<CameraPoseProblem> find_camera_pose_problem(const CameraPose& pose, const CameraPoseNames& names = {});

/// A default camera for `box`: looks at its centre from the +z side, 30 degrees round towards +x and 20 degrees
/// up, far enough back that the box's bounding sphere fits the vertical field of view (so the whole box is
/// visible at any aspect ratio >= 1). A flat or point-like box still gets a usable distance.
/// Throws std::invalid_argument for an empty or non-finite box or a field of view outside (0, 180) degrees.
CameraPose frame_bounds(const BBox3f& box, float vertical_fov_degrees = 45.f);

}  // namespace dacrt
