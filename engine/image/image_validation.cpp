#include "image/image_validation.h"

namespace dacrt {

void require_valid_image(const ImageRGBA& image, const std::string& what, const std::string& context) {
  const std::string size = std::to_string(image.width) + "x" + std::to_string(image.height);
  if (image.width <= 0 || image.height <= 0)
    throw ImageError(context + ": " + what + " is empty (" + size + ")");
  if (image.pixels.size() != 4 * image.pixel_count())
    throw ImageError(context + ": " + what + " is " + size + " but holds " + std::to_string(image.pixels.size()) +
                     " floats instead of 4 per pixel");
}

}  // namespace dacrt
