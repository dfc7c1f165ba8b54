// Error metrics between images, for --reference and the accuracy-against-time sweep.

#include <cmath>
#include <limits>

#include "image/image_io.h"
#include "image/image_validation.h"

namespace dacrt {

ImageDifference compare_images(const ImageRGBA& image, const ImageRGBA& reference) {
  require_valid_image(image, "the image", "compare_images");
  require_valid_image(reference, "the reference", "compare_images");
  if (image.width != reference.width || image.height != reference.height)
    throw ImageError("compare_images: the image is " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " but the reference is " + std::to_string(reference.width) +
                     "x" + std::to_string(reference.height));
  // Sums in double: a 4-megapixel image has 12 million terms, beyond float's 24-bit mantissa.
  double squared = 0, relative = 0;
  for (size_t p = 0; p < image.pixel_count(); ++p)
    for (int c = 0; c < 3; ++c) {
      const double r = reference.pixels[4 * p + c];
      const double d = double(image.pixels[4 * p + c]) - r;
      squared += d * d;
      // The relMSE of the Monte Carlo denoising literature (Rousselle, Knaus and Zwicker 2011 onward): the 0.01
      // keeps black reference pixels from dominating.
      relative += d * d / (r * r + 0.01);
    }
  const double n = 3.0 * double(image.pixel_count());
  ImageDifference difference;
  const double mse = squared / n;
  difference.rmse = std::sqrt(mse);
  difference.relative_mse = relative / n;
  // PSNR with peak 1: 10 log10(1 / MSE); identical images have infinite PSNR.
  difference.psnr_db = mse == 0 ? std::numeric_limits<double>::infinity() : -10.0 * std::log10(mse);
  return difference;
}

size_t count_nonfinite_pixels(const ImageRGBA& image) {
  require_valid_image(image, "the image", "count_nonfinite_pixels");
  size_t count = 0;
  for (size_t p = 0; p < image.pixel_count(); ++p) {
    const float* v = image.pixels.data() + 4 * p;
    count += !(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && std::isfinite(v[3]));
  }
  return count;
}

}  // namespace dacrt
