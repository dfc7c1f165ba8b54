#pragma once
// One server per data folder: two would empty each other's uploads/ and run the same queued jobs twice. The lock
// is flock(2) on <data>/lock, held for the Backend's lifetime; the kernel drops it when the process dies (kill -9
// included), so a crash never leaves a stale lock behind.

#include <filesystem>

namespace dacrt::server {

class DataFolderLock {
 public:
  /// Creates the folder when missing and takes the lock. ApiError(internal) when the folder cannot be used or
  /// another process holds the lock.
  explicit DataFolderLock(const std::filesystem::path& data_folder);
  ~DataFolderLock();
  DataFolderLock(const DataFolderLock&) = delete;
  DataFolderLock& operator=(const DataFolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace dacrt::server
