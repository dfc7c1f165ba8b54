// The writing half of image_io.h: float EXR with AOV layers and metadata, the tone-mapped PNG preview, and the
// animated GIF of a frame sequence.

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>

#include "image/atomic_file_write.h"
#include "image/image_io.h"
#include "image/image_validation.h"
#include "image/tone_map.h"

namespace dacrt {
namespace {

std::string reason(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text.empty() ? "unknown OpenImageIO error" : text;
}

/// Writes `pixels` (laid out as `spec` says, in `type`) to `temporary` with the named OpenImageIO writer. The
/// writer is picked by format name because the temporary's extension (".tmp-...") names no format.
void write_with_oiio(const char* format, const std::string& path, const std::string& temporary,
                     const OIIO::ImageSpec& spec, OIIO::TypeDesc type, const void* pixels) {
  const std::string context = "cannot write '" + path + "'";
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(format);
  if (!out) throw ImageError(context + ": no OpenImageIO writer for " + format + ": " + reason(OIIO::geterror()));
  if (!out->open(temporary, spec)) throw ImageError(context + ": " + reason(out->geterror()));
  if (!out->write_image(type, pixels)) {
    const std::string why = reason(out->geterror());
    out->close();
    throw ImageError(context + ": " + why);
  }
  if (!out->close()) throw ImageError(context + ": " + reason(out->geterror()));
}

/// One output channel: which image and which of its four floats.
struct ChannelSource {
  const ImageRGBA* image;
  int channel;
};

}  // namespace

void write_exr(const std::string& path, const ImageRGBA& color, const std::vector<ExrLayer>& layers,
               const ImageMetadata& metadata) {
  const std::string context = "cannot write '" + path + "'";
  require_valid_image(color, "the colour image", context);

  std::vector<std::string> names = {"R", "G", "B", "A"};
  std::vector<ChannelSource> sources = {{&color, 0}, {&color, 1}, {&color, 2}, {&color, 3}};
  for (const ExrLayer& layer : layers) {
    const std::string what = "layer '" + layer.name + "'";
    if (layer.image == nullptr) throw ImageError(context + ": " + what + " has no image");
    require_valid_image(*layer.image, what, context);
    if (layer.image->width != color.width || layer.image->height != color.height)
      throw ImageError(context + ": " + what + " is " + std::to_string(layer.image->width) + "x" +
                       std::to_string(layer.image->height) + " but the colour image is " +
                       std::to_string(color.width) + "x" + std::to_string(color.height));
    if (layer.channels.empty() || layer.channels.size() > 4)
      throw ImageError(context + ": " + what + " names " + std::to_string(layer.channels.size()) +
                       " channels (1 to 4 expected)");
    for (size_t c = 0; c < layer.channels.size(); ++c) {
      if (layer.channels[c].empty()) throw ImageError(context + ": " + what + " has an unnamed channel");
      // EXR's layer convention: "<layer>.<channel>", and a channel of the unnamed layer is just its name.
      const std::string name = layer.name.empty() ? layer.channels[c] : layer.name + "." + layer.channels[c];
      if (std::find(names.begin(), names.end(), name) != names.end())
        throw ImageError(context + ": the channel '" + name + "' appears twice");
      names.push_back(name);
      sources.push_back({layer.image, int(c)});
    }
  }

  const int channel_count = int(names.size());
  OIIO::ImageSpec spec(color.width, color.height, channel_count, OIIO::TypeFloat);
  spec.channelnames = names;
  spec.alpha_channel = 3;
  const auto depth = std::find(names.begin(), names.end(), "Z");
  spec.z_channel = depth == names.end() ? -1 : int(depth - names.begin());
  // Lossless, so that a reference EXR reads back bit for bit; ZIP is OpenEXR's usual lossless default.
  spec.attribute("compression", "zip");
  for (const auto& [name, value] : metadata.strings) spec.attribute(name, value);
  for (const auto& [name, value] : metadata.ints) spec.attribute(name, value);
  for (const auto& [name, value] : metadata.floats) spec.attribute(name, value);

  std::vector<float> interleaved(color.pixel_count() * size_t(channel_count));
  for (size_t p = 0; p < color.pixel_count(); ++p)
    for (int c = 0; c < channel_count; ++c)
      interleaved[p * size_t(channel_count) + size_t(c)] = sources[c].image->pixels[4 * p + size_t(sources[c].channel)];

  write_file_atomically(path, [&](const std::string& temporary) {
    write_with_oiio("openexr", path, temporary, spec, OIIO::TypeFloat, interleaved.data());
  });
}

namespace {

/// The preview's 8-bit sRGB RGBA bytes of linear radiance (exposure in stops, then the view transform).
std::vector<uint8_t> preview_bytes(const ImageRGBA& linear, float exposure_stops, ViewTransform view,
                                   const char* caller) {
  if (!std::isfinite(exposure_stops))
    throw std::invalid_argument(std::string(caller) + ": the exposure must be finite, got " +
                                std::to_string(exposure_stops));
  const float scale = std::exp2(exposure_stops);
  std::vector<uint8_t> bytes(4 * linear.pixel_count());
  for (size_t p = 0; p < linear.pixel_count(); ++p) {
    for (int c = 0; c < 3; ++c) bytes[4 * p + c] = preview_byte(linear.pixels[4 * p + c], scale, view);
    bytes[4 * p + 3] = 255;  // a preview is opaque: the renderer's alpha is coverage, not for display
  }
  return bytes;
}

}  // namespace

void write_png_preview(const std::string& path, const ImageRGBA& linear, float exposure_stops, ViewTransform view) {
  require_valid_image(linear, "the image", "cannot write '" + path + "'");
  const std::vector<uint8_t> bytes = preview_bytes(linear, exposure_stops, view, "write_png_preview");

  OIIO::ImageSpec spec(linear.width, linear.height, 4, OIIO::TypeUInt8);
  spec.alpha_channel = 3;
  // The bytes are final: no un-premultiplying by the PNG writer, and an sRGB chunk so viewers skip gamma guesses.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  spec.attribute("oiio:ColorSpace", "sRGB");
  write_file_atomically(path, [&](const std::string& temporary) {
    write_with_oiio("png", path, temporary, spec, OIIO::TypeUInt8, bytes.data());
  });
}

void write_animated_gif(const std::string& path, const std::vector<ImageRGBA>& frames, double fps,
                        float exposure_stops, ViewTransform view) {
  const std::string context = "cannot write '" + path + "'";
  if (frames.empty()) throw ImageError(context + ": an animation needs at least one frame");
  if (!std::isfinite(fps) || fps <= 0 || fps > 100)
    throw std::invalid_argument("write_animated_gif: the frame rate must be in (0, 100] frames per second, got " +
                                std::to_string(fps));
  std::vector<std::vector<uint8_t>> bytes;
  for (size_t f = 0; f < frames.size(); ++f) {
    const std::string what = "frame " + std::to_string(f);
    require_valid_image(frames[f], what, context);
    if (frames[f].width != frames[0].width || frames[f].height != frames[0].height)
      throw ImageError(context + ": " + what + " is " + std::to_string(frames[f].width) + "x" +
                       std::to_string(frames[f].height) + ", frame 0 is " + std::to_string(frames[0].width) + "x" +
                       std::to_string(frames[0].height));
    bytes.push_back(preview_bytes(frames[f], exposure_stops, view, "write_animated_gif"));
  }
  // GIF stores each frame's delay in hundredths of a second; OpenImageIO's writer takes it as a rational frame
  // rate (FramesPerSecond) and rounds. Loop count 0 loops for ever, as a turntable or walk cycle should.
  OIIO::ImageSpec spec(frames[0].width, frames[0].height, 4, OIIO::TypeUInt8);
  spec.alpha_channel = 3;
  const int fps_hundredths = std::max(1, int(std::lround(fps * 100)));
  const int rational[2] = {fps_hundredths, 100};
  spec.attribute("FramesPerSecond", OIIO::TypeRational, rational);
  spec.attribute("gif:LoopCount", 0);
  const std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
  write_file_atomically(path, [&](const std::string& temporary) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("gif");
    if (!out) throw ImageError(context + ": no OpenImageIO writer for gif: " + reason(OIIO::geterror()));
    if (!out->open(temporary, int(specs.size()), specs.data())) throw ImageError(context + ": " + reason(out->geterror()));
    for (size_t f = 0; f < frames.size(); ++f) {
      const bool ok = (f == 0 || out->open(temporary, specs[f], OIIO::ImageOutput::AppendSubimage)) &&
                      out->write_image(OIIO::TypeUInt8, bytes[f].data());
      if (!ok) {
        const std::string why = reason(out->geterror());
        out->close();
        throw ImageError(context + ": frame " + std::to_string(f) + ": " + why);
      }
    }
    if (!out->close()) throw ImageError(context + ": " + reason(out->geterror()));
  });
}

}  // namespace dacrt
