#include "server/core/data_folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "server/core/api_error.h"
#include "server/core/durable_file.h"

namespace dacrt::server {

DataFolderLock::DataFolderLock(const std::filesystem::path& data_folder) {
  create_directory_durably(data_folder);
  const std::filesystem::path path = data_folder / "lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw ApiError(ErrorCode::internal, "cannot open '" + path.string() + "': " + std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error_number = errno;
    ::close(fd_);
    fd_ = -1;
    throw ApiError(ErrorCode::internal,
                   error_number == EWOULDBLOCK
                       ? "the data folder '" + data_folder.string() + "' is in use by another dacrt-server"
                       : "cannot lock '" + path.string() + "': " + std::strerror(error_number));
  }
}

DataFolderLock::~DataFolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock
}

}  // namespace dacrt::server
