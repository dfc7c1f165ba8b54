#include "server/core/preview_render.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "image/image_channels.h"
#include "image/image_io.h"
#include "image/tone_map.h"
#include "server/core/api_error.h"

namespace dacrt::server {

namespace {

/// The linear value whose sRGB encoding is `display` (so the PNG shows `display`).
float srgb_decoded(float display) {
  const float d = std::clamp(display, 0.f, 1.f);
  return d <= 0.04045f ? d / 12.92f : std::pow((d + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

ImageRGBA aov_preview_image(const std::string& path, const std::string& layer) {
  static const std::map<std::string, std::vector<std::string>> channels{
      {"albedo", {"albedo.R", "albedo.G", "albedo.B"}}, {"normal", {"N.X", "N.Y", "N.Z"}}, {"depth", {"Z"}}};
  const auto wanted = channels.find(layer);
  if (wanted == channels.end()) {
    throw ApiError(ErrorCode::invalid_argument, "layer: '" + layer + "' is not color, albedo, normal or depth",
                   "layer");
  }
  const ImageChannels file = read_image_channels(path);
  std::vector<size_t> index;
  for (const std::string& name : wanted->second) {
    const auto at = std::find(file.names.begin(), file.names.end(), name);
    if (at == file.names.end()) {
      throw ApiError(ErrorCode::invalid_argument,
                     "layer: the job's EXR has no " + layer + " layer (submit the job with aovs: true)", "layer");
    }
    index.push_back(size_t(at - file.names.begin()));
  }
  const size_t stride = file.names.size();
  const auto value = [&](size_t pixel, size_t k) { return file.values[pixel * stride + index[k]]; };
  ImageRGBA image(file.width, file.height);
  float far = 0.f;
  if (layer == "depth") {
    for (size_t p = 0; p < image.pixel_count(); ++p) {
      if (std::isfinite(value(p, 0))) far = std::max(far, value(p, 0));
    }
  }
  for (size_t p = 0; p < image.pixel_count(); ++p) {
    float* out = image.pixels.data() + 4 * p;
    for (int c = 0; c < 3; ++c) {
      if (layer == "albedo") {
        out[c] = value(p, size_t(c));
      } else if (layer == "normal") {
        out[c] = srgb_decoded(0.5f * (value(p, size_t(c)) + 1.f));
      } else {
        const float z = value(p, 0);
        out[c] = std::isfinite(z) && far > 0.f ? srgb_decoded(1.f - 0.9f * z / far) : 0.f;
      }
    }
    out[3] = 1.f;
  }
  return image;
}

std::string preview_png_of(const OutputFile& exr, const std::string& view, double exposure_stops,
                           const std::string& layer) {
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
  const bool color = layer.empty() || layer == "color";
  const ImageRGBA image = color ? read_image(exr.path.string()) : aov_preview_image(exr.path.string(), layer);
  write_png_preview(temporary.string(), image, float(exposure_stops), transform);
  std::ifstream in(temporary, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace dacrt::server
