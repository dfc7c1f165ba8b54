#include "server/core/preview_render.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "image/image_io.h"
#include "image/tone_map.h"
#include "server/core/api_error.h"

namespace dacrt::server {

std::string preview_png_of(const OutputFile& exr, const std::string& view, double exposure_stops) {
  ViewTransform transform = ViewTransform::standard;
  if (!view.empty()) {
    try {
      transform = parse_view_transform(view);
    } catch (const std::invalid_argument& error) {
      throw ApiError(ErrorCode::invalid_argument, error.what(), "view");
    }
  }
  if (!std::isfinite(exposure_stops) || std::fabs(exposure_stops) > 64.0) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", exposure_stops);
    throw ApiError(ErrorCode::invalid_argument, std::string("exposure: ") + text + " is not a number of stops in [-64, 64]",
                   "exposure");
  }
  // Encoded through a temporary file (the PNG writer writes files), removed before this returns.
  static std::atomic<uint64_t> counter{0};
  const std::filesystem::path temporary =
      std::filesystem::temp_directory_path() /
      ("dacrt-preview-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".png");
  struct Remove {
    std::filesystem::path path;
    ~Remove() {
      std::error_code ignored;
      std::filesystem::remove(path, ignored);
    }
  } remove{temporary};
  write_png_preview(temporary.string(), read_image(exr.path.string()), float(exposure_stops), transform);
  std::ifstream in(temporary, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace dacrt::server
