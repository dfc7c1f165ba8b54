#pragma once
// Half-size copies of an image for texture mip levels, made by OpenImageIO (ImageBufAlgo::resize with a box
// filter), so that the project does not keep a resampler of its own.

#include "image/image.h"

namespace dacrt {

/// The next mip level: max(1, width / 2) x max(1, height / 2), each texel the box-filtered mean of the texels
/// it covers (for even sizes exactly the mean of its 2x2 parent texels). Single-threaded, so the result never
/// depends on a thread pool and the call is safe from any thread. Throws ImageError for an empty image.
ImageRGBA downsample_half(const ImageRGBA& image);

}  // namespace dacrt
