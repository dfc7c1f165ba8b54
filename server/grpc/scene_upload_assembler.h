#pragma once
// Turns UploadScene's stream of SceneChunk into the files Backend::upload_scene takes: a chunk with a file name
// starts a file (its name a relative path: "textures/a.png"; the core checks it), chunks without one continue it,
// and the first chunk may carry the scene's name. The running total is checked on every chunk, so an oversize
// upload is refused as soon as it crosses the limit instead of after the client has sent all of it.

#include <cstdint>
#include <string>
#include <vector>

#include "dacrt/v1/render.pb.h"
#include "server/core/backend.h"

namespace dacrt::server {

class SceneUploadAssembler {
 public:
  /// `max_bytes`: ServiceLimits::max_upload_bytes. File names count toward it too, so that a stream of many
  /// files with long names is bounded in memory as well; `max_files`: ServiceLimits::max_upload_files, so that
  /// a stream of empty files is.
  explicit SceneUploadAssembler(uint64_t max_bytes, uint64_t max_files = UINT64_MAX)
      : max_bytes_(max_bytes), max_files_(max_files) {}

  /// Throws ApiError(invalid_argument, "fileName") for data before the first file name, ApiError(invalid_argument,
  /// "name") for a name in any chunk but the first, and ApiError(payload_too_large) once the total exceeds the
  /// limit.
  void add(const v1::SceneChunk& chunk);

  uint64_t total_bytes() const { return total_bytes_; }
  /// SceneChunk.name of the first chunk (empty: none given).
  const std::string& scene_name() const { return scene_name_; }
  /// The files so far, in the order they were started; leaves the assembler empty.
  std::vector<UploadedFile> take_files() { return std::move(files_); }

 private:
  uint64_t max_bytes_;
  uint64_t max_files_;
  uint64_t total_bytes_ = 0;
  bool first_chunk_ = true;
  std::string scene_name_;
  std::vector<UploadedFile> files_;
};

}  // namespace dacrt::server
