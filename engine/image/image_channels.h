#pragma once
// Every channel of an image file by name, for checking what write_exr stored (AOV layers, depth) where
// read_image keeps only RGBA.

#include <cstddef>
#include <string>
#include <vector>

namespace dacrt {

struct ImageChannels {
  int width = 0, height = 0;
  std::vector<std::string> names;  ///< in OpenImageIO's order (EXR: R, G, B, A first, then the other channels)
  std::vector<float> values;       ///< names.size() floats per pixel, row-major from the top-left pixel

  /// The value of channel `name` at pixel (x, y); throws std::invalid_argument for an unknown channel name.
  float value(const std::string& name, int x, int y) const;
};

/// Reads all channels of the first subimage as float. Throws ImageError naming the file and OpenImageIO's reason.
ImageChannels read_image_channels(const std::string& path);

}  // namespace dacrt
