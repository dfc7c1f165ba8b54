#pragma once
// Files that survive a crash: what the service writes reaches the disk before it is acknowledged, and a reader
// (or the next start after `kill -9` or a power cut) sees the old content or the new, never a part. The recipe:
// a temporary file in the same folder, fsync, rename over the target, fsync the folder (rename(2) is atomic
// within a file system; the folder's fsync makes the rename itself durable).
// Every failure throws ApiError(internal) naming the file.

#include <filesystem>
#include <string>
#include <string_view>

namespace dacrt::server {

/// Writes `bytes` to `path` as described above.
void write_file_durably(const std::filesystem::path& path, std::string_view bytes);

/// fsync of a file written by someone else (OpenImageIO's EXR and PNG writers rename atomically, but do not sync).
void sync_file(const std::filesystem::path& path);
/// fsync of a folder, after files were created, renamed or removed in it.
void sync_directory(const std::filesystem::path& folder);
/// create_directories, then a sync of the new folder's parent so the folder's entry is on disk.
void create_directory_durably(const std::filesystem::path& folder);

/// Whether a file name is a temporary of an interrupted write (this file's, or OpenImageIO's through
/// dacrt::write_file_atomically): it contains ".tmp-".
bool is_temporary_name(const std::string& file_name);
/// Removes every temporary file directly inside `folder`; returns how many.
int remove_temporary_files(const std::filesystem::path& folder);

/// The whole file; ApiError(internal) when it cannot be read.
std::string read_whole_file(const std::filesystem::path& path);

}  // namespace dacrt::server
