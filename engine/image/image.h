#pragma once
// A float RGBA image in memory, row-major from the top-left pixel, 4 floats per pixel. The type every image
// user shares; only engine/image/*.cpp include OpenImageIO.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace dacrt {

/// Thrown when an image cannot be read or written; the message names the file and the reason.
class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ImageRGBA {
  int width = 0, height = 0;
  std::vector<float> pixels;  ///< 4 * width * height, linear (unless a caller says otherwise)

  ImageRGBA() = default;
  ImageRGBA(int w, int h) : width(w), height(h), pixels(size_t(4) * size_t(w) * size_t(h), 0.f) {}
  size_t pixel_count() const { return size_t(width) * size_t(height); }
  float* at(int x, int y) { return pixels.data() + 4 * (size_t(y) * size_t(width) + size_t(x)); }
  const float* at(int x, int y) const { return pixels.data() + 4 * (size_t(y) * size_t(width) + size_t(x)); }
};

}  // namespace dacrt
