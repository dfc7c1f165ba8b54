#pragma once
// glTF 2.0 geometry: every triangle of a .gltf (external or data-URI buffers) or .glb file in world space, and
// a camera. Materials and textures are not read (images are skipped without decoding, so missing textures do
// not stop geometry loading; load_render_scene reads them); skins and morph targets are ignored (the bind pose
// is used).

#include <string>

#include "scene/loaded_scene.h"

namespace dacrt {

/// Loads `path` (extension .gltf or .glb, any case). The scene is the file's default scene, else scene 0, else
/// every root node when the file has no scenes; node transforms (matrix or TRS) are applied and a mesh used by
/// several nodes is instanced once per node. Primitives in TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN mode are
/// kept (strips and fans become triangles); points and lines are skipped.
///
/// Camera: camera_index = -1 takes the first perspective camera node in the scene (depth-first, in file order)
/// if there is one; camera_index = k >= 0 takes the k-th such node and throws std::invalid_argument when there
/// are not that many. Without a camera node the camera frames the mesh (frame_bounds).
///
/// Throws SceneError, naming the file and the mesh/primitive/node/accessor at fault, for an unreadable file,
/// malformed JSON or GLB, a missing buffer file, out-of-range indices or byte ranges, unsupported data (e.g.
/// Draco-compressed geometry, non-VEC3 positions), non-finite positions or transforms, or a scene with no
/// triangles. Throws std::invalid_argument for camera_index < -1.
LoadedScene load_gltf_geometry(const std::string& path, int camera_index = -1);

}  // namespace dacrt
