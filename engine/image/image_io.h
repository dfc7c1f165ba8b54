#pragma once
// Reading and writing images through OpenImageIO (only engine/image/*.cpp include it).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "image/image.h"
#include "image/tone_map.h"

namespace dacrt {

/// The largest image the readers accept: at most kMaxImageSide pixels a side and kMaxImagePixels in all,
/// checked against the size the file declares before anything is allocated, so that a damaged header claiming
/// 100000 x 100000 pixels is refused rather than allocated. 2^28 pixels is 16384 x 16384, the largest image
/// render() makes, so any render can be read back (dacrt-render --reference).
inline constexpr int kMaxImageSide = 65536;
inline constexpr int64_t kMaxImagePixels = int64_t(1) << 28;

/// Reads any format OpenImageIO knows (PNG, JPEG, EXR, HDR, ...) into RGBA float: 8/16-bit values scaled to
/// [0, 1] as stored (no colour-space conversion), 1-3 channel images expanded (grey to rgb, alpha 1).
/// Throws ImageError naming the file and OpenImageIO's reason, or the declared size when it is over the limits
/// above.
ImageRGBA read_image(const std::string& path);
/// The same from bytes in memory (an image embedded in a .glb or a data URI); `name` is used in errors and
/// to guess the format.
ImageRGBA read_image_from_memory(const void* data, size_t size, const std::string& name);

/// What an image file declares about itself, read from its header only (no pixel is decoded or allocated).
struct ImageHeader {
  int width = 0, height = 0, channels = 0;
  int64_t pixels() const { return int64_t(width) * int64_t(height); }
};
/// The header of the image in `data` (as read_image_from_memory would open it). Throws ImageError when no reader
/// takes the bytes or the header is broken; the limits above are not applied, so a caller can apply its own.
ImageHeader read_image_header_from_memory(const void* data, size_t size, const std::string& name);

/// Attributes written into an EXR header. Our own go under the "dacrt/" namespace (dacrt/method, dacrt/spp...).
struct ImageMetadata {
  std::vector<std::pair<std::string, std::string>> strings;
  std::vector<std::pair<std::string, int>> ints;
  std::vector<std::pair<std::string, float>> floats;

  /// The first attribute of that name and type, if any.
  std::optional<std::string> find_string(const std::string& name) const { return find(strings, name); }
  std::optional<int> find_int(const std::string& name) const { return find(ints, name); }
  std::optional<float> find_float(const std::string& name) const { return find(floats, name); }
  /// Adds every attribute of `more` after this one's.
  void append(const ImageMetadata& more) {
    strings.insert(strings.end(), more.strings.begin(), more.strings.end());
    ints.insert(ints.end(), more.ints.begin(), more.ints.end());
    floats.insert(floats.end(), more.floats.begin(), more.floats.end());
  }

 private:
  template <typename T>
  static std::optional<T> find(const std::vector<std::pair<std::string, T>>& list, const std::string& name) {
    for (const auto& [key, value] : list)
      if (key == name) return value;
    return std::nullopt;
  }
};

/// An extra image stored as more channels of the same EXR, named as EXR viewers expect:
/// {"albedo", {"R","G","B"}} becomes albedo.R, albedo.G, albedo.B; {"N", {"X","Y","Z"}}; {"", {"Z"}} is Z.
struct ExrLayer {
  std::string name;
  std::vector<std::string> channels;  ///< taken from the first channels.size() floats of each pixel
  const ImageRGBA* image = nullptr;   ///< same size as the colour image
};

/// Writes RGBA float (half=false: 32-bit float channels) plus the layers and the metadata. Atomic: a temporary
/// file in the same folder, then rename. Throws ImageError.
void write_exr(const std::string& path, const ImageRGBA& color, const std::vector<ExrLayer>& layers,
               const ImageMetadata& metadata);

/// An 8-bit sRGB PNG of linear radiance: exposure in stops, then the view transform per channel (tone_map.h;
/// standard: clamped, so radiance 1 is white), then the sRGB transfer curve. Atomic like write_exr.
void write_png_preview(const std::string& path, const ImageRGBA& linear, float exposure_stops = 0.f,
                       ViewTransform view = ViewTransform::standard);

/// An animated GIF of a frame sequence, each frame tone-mapped as write_png_preview does (then quantised to
/// GIF's 256 colours by OpenImageIO), shown at `fps` frames per second (GIF rounds each frame's delay to
/// 1/100 s) and looping for ever. Every frame must have frame 0's size. Atomic like write_exr. Throws
/// ImageError (no frames, sizes that differ, a writer error) and std::invalid_argument (fps outside (0, 100]).
void write_animated_gif(const std::string& path, const std::vector<ImageRGBA>& frames, double fps,
                        float exposure_stops = 0.f, ViewTransform view = ViewTransform::standard);

/// Reads back an EXR's attributes (for tests and for --reference checks): every string, int and float attribute.
ImageMetadata read_image_metadata(const std::string& path);

/// The error of `image` against `reference` over RGB: root mean squared error, relative MSE (mean of
/// (x - r)^2 / (r^2 + 0.01), as in the denoising literature) and PSNR in dB with peak 1. Throws ImageError when
/// the sizes differ. Identical images give psnr_db = +infinity; a NaN in either image makes all three NaN.
struct ImageDifference {
  double rmse = 0, relative_mse = 0, psnr_db = 0;
};
ImageDifference compare_images(const ImageRGBA& image, const ImageRGBA& reference);

/// Count of pixels with a NaN or infinite channel.
size_t count_nonfinite_pixels(const ImageRGBA& image);

}  // namespace dacrt
