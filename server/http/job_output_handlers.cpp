// GET /v1/jobs/{id}/image.exr, /stats.json, /preview.png: the files the job wrote, streamed from disk in pieces
// (an EXR of a large render is hundreds of megabytes) with their Content-Type and Content-Length.
// preview.png?view=V&exposure=STOPS renders the preview again from the job's EXR with that view transform and
// exposure, and &layer=albedo|normal|depth from one of its AOV layers; without them the stored preview (standard
// view, exposure 0) is sent. /v1/jobs/{id}/frames/{frame}/... serve a frame job's frame the same way.
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <unistd.h>

#include "server/core/preview_render.h"
#include "server/http/http_errors.h"
#include "server/http/http_handlers.h"
#include "server/http/request_parsing.h"

namespace dacrt::server {
namespace {

constexpr size_t kChunkBytes = 256 << 10;

double exposure_parameter(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  // ERANGE also flags an underflow ("5e-324"): a value that small is 0 stops for the preview, not an error.
  const bool overflow = errno == ERANGE && std::fabs(value) >= 1.0;
  if (text.empty() || end != text.c_str() + text.size() || overflow || !std::isfinite(value) ||
      std::fabs(value) > 64.0) {
    throw ApiError(ErrorCode::invalid_argument,
                   "exposure: " + quote_request_text(text) + " is not a number of stops in [-64, 64]", "exposure");
  }
  return value;
}

}  // namespace

namespace {

/// Serves one of a job's files: `locate(kind)` says which (the job's own or a frame's). preview.png with view,
/// exposure or layer is made again from the EXR `locate` gives.
void serve_output(const httplib::Request& request, httplib::Response& response, v1::OutputKind kind,
                  const std::function<OutputFile(v1::OutputKind)>& locate) {
  if (kind == v1::OUTPUT_KIND_PREVIEW_PNG) {
    check_query_parameters(request, {"view", "exposure", "layer"});
    if (request.has_param("view") || request.has_param("exposure") || request.has_param("layer")) {
      if (request.has_param("view") && request.get_param_value("view").empty()) {
        throw ApiError(ErrorCode::invalid_argument, "view: empty (standard, filmic or reinhard)", "view");
      }
      if (request.has_param("layer") && request.get_param_value("layer").empty()) {
        throw ApiError(ErrorCode::invalid_argument, "layer: empty (color, albedo, normal or depth)", "layer");
      }
      const double exposure = request.has_param("exposure") ? exposure_parameter(request.get_param_value("exposure")) : 0.0;
      const OutputFile exr = locate(v1::OUTPUT_KIND_EXR);
      response.set_content(preview_png_of(exr, request.get_param_value("view"), exposure, request.get_param_value("layer")),
                           "image/png");
      return;
    }
  } else {
    check_query_parameters(request, {});
  }
  const OutputFile output = locate(kind);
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

}  // namespace

void handle_job_output(HttpContext& context, const httplib::Request& request, httplib::Response& response,
                       v1::OutputKind kind) {
  // The ids are read when the file is looked up, after the query's check, as for every route.
  serve_output(request, response, kind,
               [&](v1::OutputKind k) { return context.backend.output_file(checked_job_id(request), k); });
}

void handle_frame_output(HttpContext& context, const httplib::Request& request, httplib::Response& response,
                         v1::OutputKind kind) {
  serve_output(request, response, kind, [&](v1::OutputKind k) {
    return context.backend.frame_output_file(checked_job_id(request), checked_frame_number(request), k);
  });
}

}  // namespace dacrt::server
