#pragma once
// Archives built in the tests with libarchive's writer (no checked-in binaries): what a user zips or tars, and
// what an attacker packs (links, "../" paths, bombs), byte for byte as the real tools would write them.

#include <string>
#include <utility>
#include <vector>

namespace dacrt::server::testing {

enum class ArchiveFormat { zip, tar, tar_gz };

struct ArchiveEntry {
  enum class Kind { file, folder, symlink, hardlink };
  ArchiveEntry(std::string path_in, std::string bytes_in, Kind kind_in = Kind::file, std::string target_in = {})
      : path(std::move(path_in)), bytes(std::move(bytes_in)), kind(kind_in), target(std::move(target_in)) {}
  std::string path;
  std::string bytes;   ///< a file's contents
  Kind kind = Kind::file;
  std::string target;  ///< a link's target
};

/// The archive's bytes. Throws std::runtime_error with libarchive's message when it cannot be written.
std::string make_archive(ArchiveFormat format, const std::vector<ArchiveEntry>& entries);

}  // namespace dacrt::server::testing
