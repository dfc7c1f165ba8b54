#include "tests/server/support/test_archive.h"

#include <archive.h>
#include <archive_entry.h>

#include <memory>
#include <stdexcept>

namespace dacrt::server::testing {
namespace {

struct WriterCloser {
  void operator()(archive* a) const { archive_write_free(a); }
};
struct EntryCloser {
  void operator()(archive_entry* e) const { archive_entry_free(e); }
};

void check(archive* a, int status, const char* what) {
  if (status < ARCHIVE_WARN) {
    const char* reason = archive_error_string(a);
    throw std::runtime_error(std::string("libarchive: ") + what + ": " + (reason ? reason : "no reason"));
  }
}

/// libarchive writes through callbacks; this one appends to a string.
la_ssize_t append_to_string(archive*, void* user, const void* data, size_t size) {
  static_cast<std::string*>(user)->append(static_cast<const char*>(data), size);
  return la_ssize_t(size);
}

}  // namespace

std::string make_archive(ArchiveFormat format, const std::vector<ArchiveEntry>& entries) {
  std::unique_ptr<archive, WriterCloser> writer(archive_write_new());
  archive* a = writer.get();
  if (format == ArchiveFormat::zip) {
    check(a, archive_write_set_format_zip(a), "zip format");
  } else {
    check(a, archive_write_set_format_pax_restricted(a), "tar format");
    if (format == ArchiveFormat::tar_gz) check(a, archive_write_add_filter_gzip(a), "gzip filter");
  }
  std::string out;
  check(a, archive_write_open(a, &out, nullptr, &append_to_string, nullptr), "open");
  for (const ArchiveEntry& item : entries) {
    std::unique_ptr<archive_entry, EntryCloser> entry(archive_entry_new());
    archive_entry_set_pathname(entry.get(), item.path.c_str());
    archive_entry_set_mtime(entry.get(), 1700000000, 0);  // fixed, so the bytes are the same on every run
    switch (item.kind) {
      case ArchiveEntry::Kind::file:
        archive_entry_set_filetype(entry.get(), AE_IFREG);
        archive_entry_set_perm(entry.get(), 0644);
        archive_entry_set_size(entry.get(), la_int64_t(item.bytes.size()));
        break;
      case ArchiveEntry::Kind::folder:
        archive_entry_set_filetype(entry.get(), AE_IFDIR);
        archive_entry_set_perm(entry.get(), 0755);
        break;
      case ArchiveEntry::Kind::symlink:
        archive_entry_set_filetype(entry.get(), AE_IFLNK);
        archive_entry_set_perm(entry.get(), 0777);
        archive_entry_set_symlink(entry.get(), item.target.c_str());
        break;
      case ArchiveEntry::Kind::hardlink:
        archive_entry_set_filetype(entry.get(), AE_IFREG);
        archive_entry_set_perm(entry.get(), 0644);
        archive_entry_set_hardlink(entry.get(), item.target.c_str());
        break;
    }
    check(a, archive_write_header(a, entry.get()), "header");
    if (item.kind == ArchiveEntry::Kind::file && !item.bytes.empty()) {
      const la_ssize_t written = archive_write_data(a, item.bytes.data(), item.bytes.size());
      if (written < 0 || size_t(written) != item.bytes.size()) check(a, ARCHIVE_FATAL, "data");
    }
  }
  check(a, archive_write_close(a), "close");
  return out;
}

}  // namespace dacrt::server::testing
