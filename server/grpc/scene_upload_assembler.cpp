#include "server/grpc/scene_upload_assembler.h"

#include <string>

#include "server/core/api_error.h"

namespace dacrt::server {

void SceneUploadAssembler::add(const v1::SceneChunk& chunk) {
  total_bytes_ += chunk.file_name().size() + chunk.data().size() + chunk.name().size();
  if (total_bytes_ > max_bytes_)
    throw ApiError(ErrorCode::payload_too_large, "the upload exceeds the limit of " + std::to_string(max_bytes_) +
                                                     " bytes (dacrt-server --max-upload-mb)");
  if (!chunk.name().empty()) {
    if (!first_chunk_) {
      throw ApiError(ErrorCode::invalid_argument, "name: the scene's name goes in the first chunk of the upload only",
                     "name");
    }
    scene_name_ = chunk.name();
  }
  first_chunk_ = false;
  if (!chunk.file_name().empty()) {
    if (files_.size() >= max_files_) {
      throw ApiError(ErrorCode::payload_too_large, "the upload has more than " + std::to_string(max_files_) +
                                                       " files (dacrt-server --max-upload-files)");
    }
    files_.push_back(UploadedFile{chunk.file_name(), {}});
  } else if (files_.empty()) {
    throw ApiError(ErrorCode::invalid_argument, "the first chunk of an upload must name its file", "fileName");
  }
  files_.back().bytes += chunk.data();
}

}  // namespace dacrt::server
