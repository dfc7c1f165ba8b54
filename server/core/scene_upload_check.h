#pragma once
// The sandbox of a scene upload, checked before any file is written or the loader runs: plain file names, one
// scene file, and every URI inside the glTF either a data: URI or exactly one of the uploaded files. The loader
// (tinygltf) resolves a URI against the scene's folder and, failing that, against the process's working folder,
// so a URI that names anything but an uploaded file could read a file of the server's; none gets through.
// Refusals are ApiError(invalid_argument) naming the file or the URI.

#include <string>
#include <vector>

#include "server/core/backend.h"

namespace dacrt::server {

struct UploadPlan {
  size_t scene_file = 0;                ///< index of the .glb or .gltf among the uploaded files
  std::vector<std::string> referenced;  ///< the uploaded files the scene file names (once each, in its order)
  /// false: the scene file is too broken to read its JSON (a truncated .glb, a .gltf that is not JSON). The
  /// loader then fails too and its message is the one to give; the caller must not accept the scene even if it
  /// does not.
  bool json_readable = true;
};

/// A plain file name: 1..255 bytes of UTF-8, no '/' or '\\', no control characters, not "." or "..", not
/// starting with '.' (hidden files and the server's temporaries).
bool is_plain_file_name(const std::string& name);

/// Whether a glTF URI is a data: URI that glTF loaders decode (base64 of a buffer or image media type).
bool is_supported_data_uri(const std::string& uri);

/// Checks `files` as described above. ApiError(invalid_argument) with field "scene" for the set as a whole
/// (no scene file, two of them, a file named twice, a file the scene does not use), the file's name for a bad
/// name, and "buffers[i].uri" / "images[i].uri" for a URI.
UploadPlan check_upload(const std::vector<UploadedFile>& files);

}  // namespace dacrt::server
