#pragma once
// The ids of the service and the checks that every id from a request passes before it is looked up or becomes
// part of a path: job ids are 32 lowercase hex digits (128 random bits), uploaded scene ids 64 (SHA-256), built-in
// scenes have a name.

#include <string>
#include <string_view>

namespace dacrt::server {

/// The built-in scene every server has (the renderer's default scene, make_cornell_box()).
inline constexpr const char* kBuiltinSceneId = "cornell";

/// `digits` lowercase hex digits from the system's random source (std::random_device seeds a per-thread
/// generator), for job ids and temporary file names.
std::string random_hex(size_t digits);
std::string new_job_id();

bool is_lower_hex(std::string_view text, size_t length);
bool is_job_id(std::string_view text);
/// A well-formed scene id: 64 lowercase hex digits, or the name of a built-in scene.
bool is_scene_id(std::string_view text);
bool is_builtin_scene_id(std::string_view text);

}  // namespace dacrt::server
