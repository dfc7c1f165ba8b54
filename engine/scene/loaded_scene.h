#pragma once
// What every scene source hands to the renderer: world-space triangles, a camera, and where the camera came from.

#include <string>

#include "scene/camera_pose.h"
#include "scene/triangle_mesh.h"

namespace dacrt {

struct LoadedScene {
  std::string name;               ///< procedural scene name, or the file's stem ("bunny" for .../bunny.glb)
  TriangleMesh mesh;              ///< validated: finite positions, indices in range, at least one triangle
  CameraPose camera;              ///< from the file's camera node, or a default that frames the mesh
  bool camera_from_file = false;  ///< true only when `camera` is a glTF camera node's pose
};

}  // namespace dacrt
