#include "image/image_downsample.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>

namespace dacrt {

ImageRGBA downsample_half(const ImageRGBA& image) {
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != 4 * image.pixel_count()) {
    throw ImageError("downsample_half: empty image or wrong pixel count");
  }
  namespace OIIO = OIIO_NAMESPACE;
  const OIIO::ImageSpec src_spec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT);
  // Wraps the caller's pixels without copying (ImageBuf over application memory, read only here).
  const OIIO::ImageBuf src(src_spec, const_cast<float*>(image.pixels.data()));
  ImageRGBA out(std::max(1, image.width / 2), std::max(1, image.height / 2));
  const OIIO::ImageSpec dst_spec(out.width, out.height, 4, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf dst(dst_spec, out.pixels.data());
  // "box" with the default width averages exactly the source texels under each destination texel; nthreads 1
  // keeps the result independent of OpenImageIO's pool.
  if (!OIIO::ImageBufAlgo::resize(dst, src, "box", 0.f, OIIO::ROI(), 1)) {
    throw ImageError("downsample_half: " + dst.geterror());
  }
  return out;
}

}  // namespace dacrt
