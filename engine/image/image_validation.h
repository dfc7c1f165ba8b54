#pragma once
// Checks shared by the image functions: an ImageRGBA whose buffer disagrees with its size is a caller's bug that
// would otherwise read out of bounds inside OpenImageIO.

#include <string>

#include "image/image.h"

namespace dacrt {

/// Throws ImageError "<context>: <what> ..." unless the image is non-empty and holds 4 * width * height floats.
void require_valid_image(const ImageRGBA& image, const std::string& what, const std::string& context);

}  // namespace dacrt
