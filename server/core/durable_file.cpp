#include "server/core/durable_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "server/core/api_error.h"
#include "server/core/ids.h"

namespace dacrt::server {
namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path, int error_number) {
  throw ApiError(ErrorCode::internal, what + " '" + path.string() + "': " + std::strerror(error_number));
}

/// Closes a descriptor on every path out of a function.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }
  /// Closes now, reporting the error that a deferred write may only show here.
  int close() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result;
  }

 private:
  int fd_;
};

void write_all(int fd, std::string_view bytes, const std::filesystem::path& path) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", path, errno);
    }
    done += size_t(n);
  }
}

void sync_descriptor(int fd, const std::filesystem::path& path) {
  while (::fsync(fd) != 0) {
    if (errno != EINTR) fail("cannot sync", path, errno);
  }
}

}  // namespace

void write_file_durably(const std::filesystem::path& path, std::string_view bytes) {
  const std::filesystem::path temporary = path.parent_path() / (path.filename().string() + ".tmp-" + random_hex(16));
  {
    FileDescriptor fd(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644));
    if (fd.get() < 0) fail("cannot create", temporary, errno);
    try {
      write_all(fd.get(), bytes, temporary);
      sync_descriptor(fd.get(), temporary);
      if (fd.close() != 0) fail("cannot write", temporary, errno);
    } catch (...) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw;
    }
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error_number = errno;
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    fail("cannot rename a temporary file over", path, error_number);
  }
  sync_directory(path.parent_path());
}

void sync_file(const std::filesystem::path& path) {
  FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) fail("cannot open", path, errno);
  sync_descriptor(fd.get(), path);
}

void sync_directory(const std::filesystem::path& folder) {
  FileDescriptor fd(::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd.get() < 0) fail("cannot open the folder", folder, errno);
  sync_descriptor(fd.get(), folder);
}

void create_directory_durably(const std::filesystem::path& folder) {
  std::error_code error;
  if (std::filesystem::create_directories(folder, error)) {
    sync_directory(folder.parent_path());
  } else if (error) {
    throw ApiError(ErrorCode::internal, "cannot create the folder '" + folder.string() + "': " + error.message());
  } else if (!std::filesystem::is_directory(folder, error)) {
    throw ApiError(ErrorCode::internal, "'" + folder.string() + "' exists and is not a folder");
  }
}

bool is_temporary_name(const std::string& file_name) { return file_name.find(".tmp-") != std::string::npos; }

int remove_temporary_files(const std::filesystem::path& folder) {
  int removed = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    if (!is_temporary_name(entry.path().filename().string())) continue;
    std::error_code ignored;
    if (std::filesystem::remove_all(entry.path(), ignored) > 0) ++removed;
  }
  return removed;
}

std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot open", path, errno);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail("cannot read", path, errno);
  return bytes;
}

}  // namespace dacrt::server
