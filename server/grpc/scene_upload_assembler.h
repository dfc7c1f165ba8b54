#pragma once
// Turns UploadScene's stream of SceneChunk into the files Backend::upload_scene takes: a chunk with a file name
// starts a file, chunks without one continue it. The running total is checked on every chunk, so an oversize
// upload is refused as soon as it crosses the limit instead of after the client has sent all of it.

#include <cstdint>
#include <vector>

#include "dacrt/v1/render.pb.h"
#include "server/core/backend.h"

namespace dacrt::server {

class SceneUploadAssembler {
 public:
  /// `max_bytes`: ServiceLimits::max_upload_bytes. File names count toward it too, so that a stream of many
  /// files with long names is bounded in memory as well.
  explicit SceneUploadAssembler(uint64_t max_bytes) : max_bytes_(max_bytes) {}

  /// Throws ApiError(invalid_argument, "fileName") for data before the first file name, and
  /// ApiError(payload_too_large) once the total exceeds the limit.
  void add(const v1::SceneChunk& chunk);

  uint64_t total_bytes() const { return total_bytes_; }
  /// The files so far, in the order they were started; leaves the assembler empty.
  std::vector<UploadedFile> take_files() { return std::move(files_); }

 private:
  uint64_t max_bytes_;
  uint64_t total_bytes_ = 0;
  std::vector<UploadedFile> files_;
};

}  // namespace dacrt::server
