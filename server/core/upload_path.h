#pragma once
// The one rule for every path that names a file inside a scene upload: a multipart part's filename, a gRPC
// SceneChunk's file_name, an archive entry, and a glTF URI once percent-decoded. Exporters write relative paths
// into sub-folders (Blender and Sketchfab: "textures/x.png"), so folders are allowed, but only as plain names
// below the upload's own folder: nothing can name a file outside it, and the path means the same on every
// system the files may be unpacked on.

#include <string>

namespace dacrt::server {

/// The most folders above a file in an upload, and the longest path (bytes), so a path is bounded like a name.
inline constexpr int kMaxUploadPathDepth = 32;
inline constexpr size_t kMaxUploadPathBytes = 1024;

/// Why `path` is not an upload path, in words that fit after the path in a message ("is an absolute path"), or
/// empty when it is one: '/'-separated components, each a plain file name (scene_upload_check.h:
/// is_plain_file_name, so no "." or "..", no leading dot, no control characters, valid UTF-8), no backslash
/// (a Windows separator, which would mean a folder there and a name here), no ':' in the first component (a URL's
/// scheme or a drive letter: "http:", "C:"), at most kMaxUploadPathDepth folders and kMaxUploadPathBytes bytes.
std::string upload_path_problem(const std::string& path);

inline bool is_upload_path(const std::string& path) { return upload_path_problem(path).empty(); }

/// The folder part of an upload path ("textures/a.png" -> "textures", "a.png" -> "").
std::string upload_path_folder(const std::string& path);

/// `relative` (an upload path) seen from the folder `folder` ("" is the upload's top): "model" + "t/a.png" ->
/// "model/t/a.png".
std::string join_upload_path(const std::string& folder, const std::string& relative);

}  // namespace dacrt::server
