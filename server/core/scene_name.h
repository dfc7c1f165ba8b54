#pragma once
// The name of an uploaded scene: what GET /v1/scenes lists and what a user reads to tell scenes apart. Exporters
// call nearly every file "scene.gltf", so a name that says nothing is replaced by the folder it came in.

#include <string>

namespace dacrt::server {

/// Counted in characters (Unicode code points), as JSON Schema's maxLength counts them, so that openapi.yaml can
/// say exactly what is accepted; at most 4 bytes each.
inline constexpr size_t kMaxSceneNameCharacters = 128;
inline constexpr size_t kMaxSceneNameBytes = 4 * kMaxSceneNameCharacters;

/// Why `name` cannot be a scene's name (words that fit after it in a message), or empty: 1 to
/// kMaxSceneNameCharacters characters of UTF-8, no control characters (C0, DEL, C1), not starting or ending with
/// a space.
std::string scene_name_problem(const std::string& name);

/// The name of a scene whose client gave none: the archive's file name when it came in one that is not called
/// "scene.*", else the scene file's name without folders; where that is "scene.gltf" or "scene.glb" (any case)
/// and the file is in a folder of the upload, that folder's name. Cut to kMaxSceneNameCharacters. `archive_name`: empty when the files were not sent in an archive; both are upload paths.
std::string default_scene_name(const std::string& archive_name, const std::string& scene_path);

}  // namespace dacrt::server
