#pragma once
// One .zip or .tar (.tar.gz, .tgz) holding a scene and its files, as exporters and model sites hand them out,
// unpacked in memory with libarchive into the files of an ordinary upload (scene_upload_check.h then checks them
// like any other). Unpacking is where an archive can hurt a server, so it is bounded here: the decompressed
// bytes of every entry count against the upload limit as they are read (a zip bomb stops at the limit, whatever
// its entries declare), the number of entries is capped, every entry's path must be an upload path
// (upload_path.h), and links and devices are refused, so nothing an archive holds can point outside the upload.

#include <cstdint>
#include <string>
#include <vector>

#include "server/core/backend.h"

namespace dacrt::server {

/// Whether a file name is an archive that the upload unpacks: it ends in .zip, .tar, .tar.gz or .tgz (any case).
bool is_scene_archive_name(const std::string& name);

struct ArchiveLimits {
  uint64_t max_bytes = 0;    ///< the decompressed bytes of all entries together (ServiceLimits::max_upload_bytes)
  uint64_t max_entries = 0;  ///< entries of any kind, folders included (ServiceLimits::max_upload_files)
};

struct UnpackedArchive {
  std::vector<UploadedFile> files;  ///< the regular files, by their paths in the archive (a leading "./" dropped)
  /// Entries left out on purpose: hidden files and folders (a component starting with '.') and macOS's
  /// __MACOSX/ folder, which archivers add beside the files a user packed.
  std::vector<std::string> left_out;
};

/// Unpacks `archive` (named `archive.name`, which appears in every message). ApiError(payload_too_large) over
/// a limit; ApiError(invalid_argument, field archive.name) for bytes that are not a zip or tar archive, a damaged
/// or encrypted entry, a path that is not an upload path, and a symbolic link, hard link, device or other special
/// entry, each naming the entry.
UnpackedArchive unpack_scene_archive(const UploadedFile& archive, const ArchiveLimits& limits);

}  // namespace dacrt::server
