#pragma once
// A scene whose stored file the test has swapped for a named pipe (FIFO), for a job that must stay in the same
// state, whatever the machine's speed, until the test lets it go on: the worker's scene load blocks in open()
// until the pipe has a writer, so a job on the scene stays RUNNING (phase "load"), and CANCELLING once its client
// cancels it, until release(). Its load then fails (a pipe has no size), so the job ends FAILED, or CANCELLED
// when its client cancelled it meanwhile. The Backend must keep no loaded scenes (loaded_scene_cache 0): the
// upload's own load would otherwise stay in memory and no job would read the file.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "server/core/backend.h"
#include "tests/server/support/test_gltf.h"

namespace dacrt::server::testing {

class StalledScene {
 public:
  /// Uploads a small .glb to `backend` (whose data folder is `data_dir`) and swaps its stored file for a pipe.
  StalledScene(Backend& backend, const std::string& data_dir) {
    id_ = backend.upload_scene({{"stalled.glb", make_test_glb()}}).scene.id();
    path_ = (std::filesystem::path(data_dir) / "scenes" / id_ / "stalled.glb").string();
    std::filesystem::remove(path_);
    if (::mkfifo(path_.c_str(), 0600) != 0) {
      throw std::runtime_error("mkfifo " + path_ + ": " + std::strerror(errno));
    }
  }
  /// Releases the pipe (a test that stopped early must not leave a worker blocked: the Backend would wait for it).
  ~StalledScene() { release(); }
  StalledScene(const StalledScene&) = delete;
  StalledScene& operator=(const StalledScene&) = delete;

  const std::string& id() const { return id_; }

  /// Lets every job on the scene go on at once, without waiting for anything: a load blocked in open() gets the
  /// pipe (opened here for writing, so it has a writer) and then fails to read it, and a load that comes later
  /// finds no file. Idempotent.
  void release() {
    if (released_) return;
    released_ = true;
    // O_RDWR never blocks on a FIFO and counts as a writer for the blocked reader; the name goes before the
    // descriptor, so that no load can open the pipe after it has lost its last writer.
    const int fd = ::open(path_.c_str(), O_RDWR | O_NONBLOCK);
    std::filesystem::remove(path_);
    if (fd >= 0) ::close(fd);
  }

 private:
  std::string id_;
  std::string path_;
  bool released_ = false;
};

}  // namespace dacrt::server::testing
