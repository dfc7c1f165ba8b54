// The reading half of image_io.h (plus image_channels.h) over OpenImageIO; image_write.cpp is the writing half.

#include "image/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <initializer_list>
#include <memory>
#include <stdexcept>

#include "image/image_channels.h"

namespace dacrt {
namespace {

using InputPtr = std::unique_ptr<OIIO::ImageInput>;

/// OpenImageIO's error text without the trailing newlines it leaves between accumulated messages.
std::string reason(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text.empty() ? "unknown OpenImageIO error" : text;
}

[[noreturn]] void fail(const std::string& name, const std::string& why) {
  throw ImageError("cannot read image '" + name + "': " + why);
}

/// Hints for every read. OpenImageIO premultiplies the colour of PNG/TGA files by their alpha unless told the
/// data is "unassociated"; PNG defines its alpha as unassociated (W3C PNG specification, "Alpha channel"), and a
/// glTF base-colour texture's RGB must arrive as stored wherever alpha < 1.
OIIO::ImageSpec read_config() {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  return config;
}

/// The converters below handle flat 2D images; volumes and deep (per-sample) images are refused by name, and so
/// are images whose declared size is over the limits (image_io.h): this runs after the header is read and
/// before any pixel buffer is allocated.
void require_flat_image(const OIIO::ImageSpec& spec, const std::string& name) {
  if (spec.deep) fail(name, "deep images are not supported");
  if (spec.depth > 1) fail(name, "volume images (depth " + std::to_string(spec.depth) + ") are not supported");
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    fail(name, "the image has no pixels (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", " +
                   std::to_string(spec.nchannels) + " channels)");
  const int64_t pixels = int64_t(spec.width) * int64_t(spec.height);
  if (spec.width > kMaxImageSide || spec.height > kMaxImageSide || pixels > kMaxImagePixels)
    fail(name, "its declared size " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                   " is over the limit of " + std::to_string(kMaxImageSide) + " pixels a side and " +
                   std::to_string(kMaxImagePixels) + " pixels in all");
}

/// The OpenImageIO format name for the file signature at the start of `bytes`, or nullptr. The signatures are
/// those of the formats' specifications: PNG (section 5.2), JFIF/JPEG SOI marker, OpenEXR magic number 20000630,
/// Radiance "#?", TIFF byte-order marks, BMP "BM", GIF87a/89a, WebP's RIFF container.
const char* format_from_signature(const unsigned char* bytes, size_t size) {
  auto starts_with = [&](std::initializer_list<unsigned char> magic, size_t at = 0) {
    if (size < at + magic.size()) return false;
    return std::equal(magic.begin(), magic.end(), bytes + at);
  };
  if (starts_with({0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'})) return "png";
  if (starts_with({0xFF, 0xD8, 0xFF})) return "jpeg";
  if (starts_with({0x76, 0x2F, 0x31, 0x01})) return "openexr";
  if (starts_with({'#', '?'})) return "hdr";
  if (starts_with({'I', 'I', 42, 0}) || starts_with({'M', 'M', 0, 42})) return "tiff";
  if (starts_with({'B', 'M'})) return "bmp";
  if (starts_with({'G', 'I', 'F', '8'})) return "gif";
  if (starts_with({'R', 'I', 'F', 'F'}) && starts_with({'W', 'E', 'B', 'P'}, 8)) return "webp";
  return nullptr;
}

InputPtr open_file(const std::string& path) {
  const OIIO::ImageSpec config = read_config();
  InputPtr in = OIIO::ImageInput::open(path, &config);
  if (!in) fail(path, reason(OIIO::geterror()));
  require_flat_image(in->spec(), path);
  return in;
}

/// Channels [0, count) of subimage 0, full resolution, converted to float (integer formats scaled to [0, 1]).
std::vector<float> read_float_channels(OIIO::ImageInput& in, int count, const std::string& name) {
  std::vector<float> values(size_t(in.spec().image_pixels()) * size_t(count));
  if (!in.read_image(0, 0, 0, count, OIIO::TypeFloat, values.data())) fail(name, reason(in.geterror()));
  return values;
}

/// The first channels as RGBA. Which channel is alpha comes from the file (spec.alpha_channel: grey+alpha PNGs
/// have it at 1); the remaining ones among the first four are colour: 1 is grey (copied to R, G, B), 2 are R, G
/// (B = 0), 3 are R, G, B. A fourth channel that is not alpha (an EXR with R, G, B, Z) is dropped, alpha is 1.
ImageRGBA read_rgba(OIIO::ImageInput& in, const std::string& name) {
  const OIIO::ImageSpec& spec = in.spec();
  const int count = std::min(spec.nchannels, 4);
  const int alpha = spec.alpha_channel >= 0 && spec.alpha_channel < count ? spec.alpha_channel : -1;
  int colour[3] = {-1, -1, -1};
  int colour_count = 0;
  for (int c = 0; c < count && colour_count < 3; ++c)
    if (c != alpha) colour[colour_count++] = c;
  if (colour_count == 1) colour[1] = colour[2] = colour[0];
  if (colour_count == 0) fail(name, "the image has only an alpha channel");

  const std::vector<float> values = read_float_channels(in, count, name);
  ImageRGBA image(spec.width, spec.height);
  for (size_t p = 0; p < image.pixel_count(); ++p) {
    const float* source = values.data() + p * size_t(count);
    float* target = image.pixels.data() + 4 * p;
    for (int c = 0; c < 3; ++c) target[c] = colour[c] >= 0 ? source[colour[c]] : 0.f;
    target[3] = alpha >= 0 ? source[alpha] : 1.f;
  }
  return image;
}

}  // namespace

ImageRGBA read_image(const std::string& path) {
  InputPtr in = open_file(path);
  return read_rgba(*in, path);
}

namespace {

/// An OpenImageIO reader over `memory` (which must outlive it), its header read; the bytes choose the reader.
InputPtr open_memory(OIIO::Filesystem::IOMemReader& memory, const void* data, size_t size, const std::string& name) {
  if (data == nullptr || size == 0) fail(name, "no bytes (an empty buffer)");
  const auto* bytes = static_cast<const unsigned char*>(data);
  OIIO::ImageSpec config = read_config();
  // OpenImageIO 2.4 readers take an IOProxy from the "oiio:ioproxy" pointer attribute of the open() hints.
  OIIO::Filesystem::IOProxy* proxy = &memory;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  // The bytes choose the reader: names of embedded images ("scene.glb#image3") often have no extension, and
  // OpenImageIO only guesses from the name. Formats without a signature (TGA) still go by the name's extension.
  const char* format = format_from_signature(bytes, size);
  InputPtr in;
  if (format == nullptr) {
    in = OIIO::ImageInput::open(name, &config);
    if (!in) fail(name, "unrecognised image data (" + reason(OIIO::geterror()) + ")");
  } else {
    in = OIIO::ImageInput::create(format);
    if (!in) fail(name, std::string("no OpenImageIO reader for ") + format + ": " + reason(OIIO::geterror()));
    if (!in->supports("ioproxy")) fail(name, std::string("the ") + format + " reader cannot read from memory");
    OIIO::ImageSpec ignored;
    if (!in->open(name, ignored, config)) fail(name, reason(in->geterror()));
  }
  return in;
}

}  // namespace

ImageRGBA read_image_from_memory(const void* data, size_t size, const std::string& name) {
  // Declared before `in` so that it outlives the reader, which keeps a pointer to it.
  OIIO::Filesystem::IOMemReader memory(data, size);
  InputPtr in = open_memory(memory, data, size, name);
  require_flat_image(in->spec(), name);
  return read_rgba(*in, name);
}

ImageHeader read_image_header_from_memory(const void* data, size_t size, const std::string& name) {
  OIIO::Filesystem::IOMemReader memory(data, size);
  InputPtr in = open_memory(memory, data, size, name);
  const OIIO::ImageSpec& spec = in->spec();
  return ImageHeader{spec.width, spec.height, spec.nchannels};
}

ImageMetadata read_image_metadata(const std::string& path) {
  InputPtr in = open_file(path);
  ImageMetadata metadata;
  for (const OIIO::ParamValue& attribute : in->spec().extra_attribs) {
    const OIIO::TypeDesc type = attribute.type();
    const std::string name(attribute.name());
    if (type == OIIO::TypeString)
      metadata.strings.emplace_back(name, attribute.get_ustring().string());
    else if (type == OIIO::TypeInt)
      metadata.ints.emplace_back(name, attribute.get_int());
    else if (type == OIIO::TypeFloat)
      metadata.floats.emplace_back(name, attribute.get_float());
  }
  return metadata;
}

ImageChannels read_image_channels(const std::string& path) {
  InputPtr in = open_file(path);
  const OIIO::ImageSpec& spec = in->spec();
  ImageChannels channels;
  channels.width = spec.width;
  channels.height = spec.height;
  channels.names = spec.channelnames;
  channels.values = read_float_channels(*in, spec.nchannels, path);
  return channels;
}

float ImageChannels::value(const std::string& name, int x, int y) const {
  const auto found = std::find(names.begin(), names.end(), name);
  if (found == names.end()) throw std::invalid_argument("the image has no channel named '" + name + "'");
  if (x < 0 || y < 0 || x >= width || y >= height)
    throw std::invalid_argument("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                                std::to_string(width) + "x" + std::to_string(height) + " image");
  const size_t pixel = size_t(y) * size_t(width) + size_t(x);
  return values[pixel * names.size() + size_t(found - names.begin())];
}

}  // namespace dacrt
