#include "server/core/scene_archive.h"

#include <archive.h>
#include <archive_entry.h>
#include <sys/types.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <string_view>

#include "server/core/api_error.h"
#include "server/core/message_text.h"
#include "server/core/upload_path.h"

namespace dacrt::server {
namespace {

bool ends_with_ignoring_case(const std::string& text, const std::string& suffix) {
  if (text.size() < suffix.size()) return false;
  return std::equal(suffix.begin(), suffix.end(), text.end() - long(suffix.size()),
                    [](char a, char b) { return std::tolower(uint8_t(a)) == std::tolower(uint8_t(b)); });
}

struct ArchiveCloser {
  void operator()(archive* a) const { archive_read_free(a); }
};
using ArchiveReader = std::unique_ptr<archive, ArchiveCloser>;

std::string libarchive_reason(archive* a) {
  const char* text = archive_error_string(a);
  return as_valid_utf8(text != nullptr && *text != '\0' ? text : "libarchive gave no reason");
}

/// The entry's path as written in the archive, in UTF-8 where libarchive can give it so.
std::string entry_path(archive_entry* entry) {
  if (const char* utf8 = archive_entry_pathname_utf8(entry)) return utf8;
  if (const char* raw = archive_entry_pathname(entry)) return raw;
  return {};
}

/// tar writes "./a.gltf" for `tar -C folder -c .`; that "./" names the archive's top, not a folder.
std::string without_leading_dot_slash(std::string path) {
  while (path.starts_with("./")) path.erase(0, 2);
  return path;
}

/// A component that starts with '.' (other than "." and "..", which the path rule refuses), or a top-level
/// __MACOSX folder: what archivers and file managers add beside a user's files.
bool is_left_out(const std::string& path) {
  if (path == "__MACOSX" || path.starts_with("__MACOSX/")) return true;
  size_t start = 0;
  while (start <= path.size()) {
    const size_t end = std::min(path.find('/', start), path.size());
    const std::string_view component(path.data() + start, end - start);
    if (component.size() > 1 && component.front() == '.' && component != "..") return true;
    start = end + 1;
  }
  return false;
}

/// The path rule for an entry that is left out: the same, a leading dot of a component aside, so that a hidden
/// entry cannot carry "..", an absolute path or a drive letter either.
std::string left_out_path_problem(std::string path) {
  for (size_t i = 0; i < path.size(); ++i) {
    const bool starts_component = i == 0 || path[i - 1] == '/';
    const bool dot_dot = path.compare(i, 2, "..") == 0 && (i + 2 == path.size() || path[i + 2] == '/');
    if (starts_component && path[i] == '.' && !dot_dot && !(i + 1 == path.size() || path[i + 1] == '/')) {
      path[i] = '_';
    }
  }
  return upload_path_problem(path);
}

}  // namespace

bool is_scene_archive_name(const std::string& name) {
  for (const char* suffix : {".zip", ".tar", ".tar.gz", ".tgz"}) {
    if (ends_with_ignoring_case(name, suffix)) return true;
  }
  return false;
}

UnpackedArchive unpack_scene_archive(const UploadedFile& archive_file, const ArchiveLimits& limits) {
  const std::string& name = archive_file.name;
  const auto refuse = [&](const std::string& message) {
    throw ApiError(ErrorCode::invalid_argument, name + ": " + message, name);
  };
  ArchiveReader reader(archive_read_new());
  if (!reader) throw ApiError(ErrorCode::internal, "libarchive could not allocate a reader");
  // Only what exporters and model sites produce; bzip2, xz, 7z, rar... are refused as "not a zip or tar".
  archive_read_support_filter_gzip(reader.get());
  archive_read_support_format_zip(reader.get());
  archive_read_support_format_tar(reader.get());
  if (archive_read_open_memory(reader.get(), archive_file.bytes.data(), archive_file.bytes.size()) != ARCHIVE_OK) {
    refuse("not a zip or tar archive (.zip, .tar, .tar.gz): " + libarchive_reason(reader.get()));
  }

  UnpackedArchive out;
  uint64_t entries = 0, total = 0;
  archive_entry* entry = nullptr;
  while (true) {
    const int status = archive_read_next_header(reader.get(), &entry);
    if (status == ARCHIVE_EOF) break;
    if (status != ARCHIVE_OK && status != ARCHIVE_WARN) {
      refuse("cannot read the archive: " + libarchive_reason(reader.get()));
    }
    if (++entries > limits.max_entries) {
      throw ApiError(ErrorCode::payload_too_large, name + ": the archive has more than " +
                                                       std::to_string(limits.max_entries) +
                                                       " entries, this server's limit (--max-upload-files)");
    }
    const std::string raw_path = entry_path(entry);
    const std::string quoted = quoted_for_message(raw_path);
    const mode_t type = archive_entry_filetype(entry);
    if (type == AE_IFLNK || archive_entry_symlink(entry) != nullptr) {
      refuse("the entry " + quoted + " is a symbolic link; an upload holds only plain files and folders");
    }
    if (archive_entry_hardlink(entry) != nullptr) {
      refuse("the entry " + quoted + " is a hard link; an upload holds only plain files and folders");
    }
    if (type != AE_IFREG && type != AE_IFDIR) {
      refuse("the entry " + quoted + " is a device, pipe or other special file; an upload holds only plain files " +
             "and folders");
    }
    std::string path = without_leading_dot_slash(raw_path);
    if (type == AE_IFDIR) {
      while (!path.empty() && path.back() == '/') path.pop_back();
      if (path.empty() || path == ".") continue;  // the archive's top folder
    }
    const bool left_out = is_left_out(path);
    if (const std::string problem = left_out ? left_out_path_problem(path) : upload_path_problem(path);
        !problem.empty()) {
      refuse("the entry " + quoted + " " + problem);
    }
    if (type == AE_IFDIR) continue;  // folders are made for the files in them

    // Every file's bytes are read, left out or not, so the decompressed total is what the limit bounds: skipping
    // a compressed tar entry would still inflate it.
    std::string bytes;
    char block[64 * 1024];
    while (true) {
      const la_ssize_t n = archive_read_data(reader.get(), block, sizeof block);
      if (n == 0) break;
      if (n < 0) refuse("cannot read the entry " + quoted + ": " + libarchive_reason(reader.get()));
      total += uint64_t(n);
      if (total > limits.max_bytes) {
        throw ApiError(ErrorCode::payload_too_large,
                       name + ": the archive's files are more than " + std::to_string(limits.max_bytes) +
                           " bytes once decompressed, this server's upload limit (--max-upload-mb)");
      }
      if (!left_out) bytes.append(block, size_t(n));
    }
    if (left_out) {
      out.left_out.push_back(path);
    } else {
      out.files.push_back({path, std::move(bytes)});
    }
  }
  return out;
}

}  // namespace dacrt::server
