#pragma once
// The sandbox of a scene upload, checked before any file is written or the loader runs: upload paths
// (upload_path.h: plain names, in sub-folders as exporters write them), one scene file, and every URI inside the
// glTF either a data: URI or an upload path below the scene file's folder. A buffer must be one of the uploaded
// files; an image that was not uploaded is left to the loader, which warns and renders without it (as
// dacrt-render does) and reads external files only below the scene's folder (gltf_model_file.h). So no URI can
// make the loader read a file of the server's. Refusals are ApiError(invalid_argument) naming the file or the URI.

#include <string>
#include <vector>

#include "server/core/backend.h"

namespace dacrt::server {

/// What becomes of uploaded files that the scene file does not name.
enum class UnusedFiles {
  refuse,     ///< a file sent one by one that the scene does not use is a client's mistake
  leave_out,  ///< an archive's other files (a license, a preview image) are listed in UploadPlan::unused
};

struct UploadPlan {
  size_t scene_file = 0;                ///< index of the .glb or .gltf among the uploaded files
  std::vector<std::string> referenced;  ///< the uploaded files the scene file names (once each, in its order)
  std::vector<std::string> unused;      ///< UnusedFiles::leave_out: the files it does not name, in upload order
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
/// (no scene file, two of them, a file the scene does not use unless `unused` leaves it out), the file's name
/// for a bad name, one sent twice or one where another file needs a folder of that name, and "buffers[i].uri" /
/// "images[i].uri" for a URI.
UploadPlan check_upload(const std::vector<UploadedFile>& files, UnusedFiles unused = UnusedFiles::refuse);

}  // namespace dacrt::server
