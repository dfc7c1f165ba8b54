// GET /v1/jobs/{id}/image.exr, /stats.json, /preview.png: the files the job wrote, streamed from disk in pieces
// (an EXR of a large render is hundreds of megabytes) with their Content-Type and Content-Length.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>

#include "server/http/http_handlers.h"
#include "server/http/request_parsing.h"

namespace dacrt::server {
namespace {

constexpr size_t kChunkBytes = 256 << 10;

}  // namespace

void handle_job_output(HttpContext& context, const httplib::Request& request, httplib::Response& response,
                       v1::OutputKind kind) {
  check_query_parameters(request, {});
  const OutputFile output = context.backend.output_file(checked_job_id(request), kind);
  // Opened here, before the status line goes out, so that a missing file is a clean 500 and not a cut response.
  // Outputs are renamed into place once complete and never rewritten, so the open file stays what it was.
  auto file = std::make_shared<std::ifstream>(output.path, std::ios::binary);
  std::error_code size_error;
  const uint64_t size = std::filesystem::file_size(output.path, size_error);
  if (!*file || size_error) {
    throw ApiError(ErrorCode::internal, "the job's " + output.path.filename().string() + " cannot be read");
  }
  response.set_content_provider(
      size, output.content_type, [file](size_t offset, size_t length, httplib::DataSink& sink) {
        std::string buffer(std::min(length, kChunkBytes), '\0');
        file->seekg(std::streamoff(offset));
        file->read(buffer.data(), std::streamsize(buffer.size()));
        const std::streamsize got = file->gcount();
        if (got <= 0) return false;  // the file shrank: end the response, the client sees it short
        return sink.write(buffer.data(), size_t(got));
      });
}

}  // namespace dacrt::server
