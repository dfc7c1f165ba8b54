// Image I/O through OpenImageIO: float EXR round trips with AOV layers and metadata, the PNG preview's curve,
// reading 8/16-bit and grey PNGs that the test encodes itself, errors that name the file, headers declaring sizes
// over the limit, atomic writes, and the error metrics against analytic values.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "image/image_channels.h"
#include "image/image_io.h"
#include "image/tone_map.h"
#include "image_test_support.h"

namespace dacrt {
namespace {

using image_testing::encode_png;
using image_testing::PngColour;
using image_testing::TempDir;
using image_testing::write_bytes;

/// A small image whose every float differs, with values a lossy or half-float path would alter.
ImageRGBA distinct_image(int width, int height, float seed) {
  ImageRGBA image(width, height);
  for (size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = (seed + float(i)) * 0.123456789f - 1.f + (i % 7 == 0 ? 1e-30f : 0.f) + (i % 11 == 0 ? 7e4f : 0.f);
  return image;
}

/// Runs `action`, expecting an ImageError whose message contains `path`.
template <typename Action>
void expect_image_error_naming(const std::string& path, Action action) {
  try {
    action();
    ADD_FAILURE() << "no ImageError for " << path;
  } catch (const ImageError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << "the message must name the file: " << e.what();
  }
}

bool has_temporary_file(const TempDir& dir) {
  for (const std::string& name : dir.entries())
    if (name.find(".tmp-") != std::string::npos) return true;
  return false;
}

TEST(ExrIo, RoundTripOfLayersDepthAndMetadata) {
  TempDir dir;
  const int w = 5, h = 3;
  ImageRGBA color = distinct_image(w, h, 0.f);
  color.pixels[6] = std::numeric_limits<float>::infinity();  // an EXR stores non-finite values as they are
  const ImageRGBA albedo = distinct_image(w, h, 1000.f);
  const ImageRGBA normal = distinct_image(w, h, 2000.f);
  const ImageRGBA depth = distinct_image(w, h, 3000.f);
  const std::vector<ExrLayer> layers = {
      {"albedo", {"R", "G", "B"}, &albedo}, {"N", {"X", "Y", "Z"}, &normal}, {"", {"Z"}, &depth}};
  const std::string long_text(200, 'q');  // longer than OpenImageIO's 64-character default for printing values
  ImageMetadata metadata;
  metadata.strings = {{"dacrt/method", "ours"}, {"dacrt/sceneHash", long_text}};
  metadata.ints = {{"dacrt/spp", 16}, {"dacrt/seed", -7}};
  metadata.floats = {{"dacrt/renderTimeSeconds", 1.25f}};
  const std::string path = dir.file("render.exr");
  write_exr(path, color, layers, metadata);

  const ImageChannels channels = read_image_channels(path);
  ASSERT_EQ(channels.width, w);
  ASSERT_EQ(channels.height, h);
  // OpenImageIO lists R, G, B, A first, then the other channels of the unnamed layer, then the named layers.
  const std::vector<std::string> expected_names = {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z",
                                                   "albedo.R", "albedo.G", "albedo.B"};
  EXPECT_EQ(channels.names, expected_names);
  struct Expected {
    std::string name;
    const ImageRGBA* image;
    int channel;
  };
  const std::vector<Expected> sources = {{"R", &color, 0},        {"G", &color, 1},        {"B", &color, 2},
                                         {"A", &color, 3},        {"Z", &depth, 0},        {"N.X", &normal, 0},
                                         {"N.Y", &normal, 1},     {"N.Z", &normal, 2},     {"albedo.R", &albedo, 0},
                                         {"albedo.G", &albedo, 1}, {"albedo.B", &albedo, 2}};
  for (const Expected& e : sources)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        ASSERT_EQ(std::bit_cast<uint32_t>(channels.value(e.name, x, y)),
                  std::bit_cast<uint32_t>(e.image->at(x, y)[e.channel]))
            << e.name << " at (" << x << ", " << y << ")";

  EXPECT_THROW(channels.value("albedo.A", 0, 0), std::invalid_argument);
  EXPECT_THROW(channels.value("R", w, 0), std::invalid_argument);

  const ImageRGBA rgba = read_image(path);
  ASSERT_EQ(rgba.width, w);
  ASSERT_EQ(rgba.height, h);
  EXPECT_EQ(std::memcmp(rgba.pixels.data(), color.pixels.data(), color.pixels.size() * sizeof(float)), 0)
      << "the colour must read back bit for bit";

  const ImageMetadata read = read_image_metadata(path);
  auto find = [](const auto& list, const std::string& name) {
    for (const auto& [key, value] : list)
      if (key == name) return std::optional(value);
    return std::optional<std::decay_t<decltype(list[0].second)>>();
  };
  EXPECT_EQ(find(read.strings, "dacrt/method"), std::optional<std::string>("ours"));
  EXPECT_EQ(find(read.strings, "dacrt/sceneHash"), std::optional<std::string>(long_text));
  EXPECT_EQ(find(read.ints, "dacrt/spp"), std::optional<int>(16));
  EXPECT_EQ(find(read.ints, "dacrt/seed"), std::optional<int>(-7));
  EXPECT_EQ(find(read.floats, "dacrt/renderTimeSeconds"), std::optional<float>(1.25f));
  EXPECT_EQ(find(read.strings, "compression"), std::optional<std::string>("zip"));
  EXPECT_FALSE(has_temporary_file(dir));
}

TEST(ExrIo, OverwritesAnExistingFileAtomically) {
  TempDir dir;
  const std::string path = dir.file("again.exr");
  write_exr(path, distinct_image(2, 2, 0.f), {}, {});
  const ImageRGBA second = distinct_image(3, 1, 5.f);
  write_exr(path, second, {}, {});
  EXPECT_EQ(read_image(path).pixels, second.pixels);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"again.exr"});
}

TEST(ExrIo, BadLayersAreRefusedBeforeAnyFileExists) {
  TempDir dir;
  const ImageRGBA color(4, 4);
  const ImageRGBA wrong_size(4, 5);
  const std::string path = dir.file("bad.exr");
  expect_image_error_naming(path, [&] { write_exr(path, color, {{"albedo", {"R", "G", "B"}, &wrong_size}}, {}); });
  expect_image_error_naming(path, [&] { write_exr(path, color, {{"albedo", {"R"}, nullptr}}, {}); });
  expect_image_error_naming(path, [&] { write_exr(path, color, {{"", {"A"}, &color}}, {}); });  // A is taken
  expect_image_error_naming(path, [&] { write_exr(path, color, {{"many", {"a", "b", "c", "d", "e"}, &color}}, {}); });
  ImageRGBA inconsistent(4, 4);
  inconsistent.pixels.pop_back();
  expect_image_error_naming(path, [&] { write_exr(path, inconsistent, {}, {}); });
  EXPECT_TRUE(dir.entries().empty());
}

TEST(PngPreview, ViewTransformsOfKnownValues) {
  TempDir dir;
  // Standard clamps, so radiance 1 is white (a constant sky of 1 shows as 255) and 0.25 is sRGB(0.25) = 0.537 ->
  // 137. Reinhard maps 1 to exactly 0.5 and sRGB(0.5) = 0.73536 -> byte 188; 3 -> 0.75 -> 225. ACES filmic maps 1
  // to 2.54 / 3.16 = 0.804 -> 232. 0.001 falls on the linear toe of the sRGB curve (12.92 * 0.001 * 255 = 3.3).
  const float inputs[] = {0.f, 1.f, 3.f, 0.001f, -2.f, std::numeric_limits<float>::quiet_NaN(),
                          std::numeric_limits<float>::infinity(), 0.25f};
  const struct {
    ViewTransform view;
    int expected[8];
  } cases[] = {{ViewTransform::standard, {0, 255, 255, 3, 0, 0, 255, 137}},
               {ViewTransform::reinhard, {0, 188, 225, 3, 0, 0, 255, 124}},
               {ViewTransform::filmic, {0, 232, 250, 1, 0, 0, 255, 165}}};
  const int n = int(std::size(inputs));
  ImageRGBA image(n, 1);
  for (int x = 0; x < n; ++x) {
    float* p = image.at(x, 0);
    p[0] = p[1] = p[2] = inputs[x];
    p[3] = 0.f;  // the preview is opaque whatever the alpha
  }
  const std::string path = dir.file("preview.png");
  for (const auto& c : cases) {
    SCOPED_TRACE(view_transform_name(c.view));
    write_png_preview(path, image, 0.f, c.view);
    const ImageRGBA back = read_image(path);
    ASSERT_EQ(back.width, n);
    ASSERT_EQ(back.height, 1);
    for (int x = 0; x < n; ++x) {
      for (int ch = 0; ch < 3; ++ch) {
        EXPECT_EQ(std::lround(back.at(x, 0)[ch] * 255.f), c.expected[x]) << "input " << inputs[x];
      }
      EXPECT_EQ(back.at(x, 0)[3], 1.f);
    }
  }
  // The default is standard.
  write_png_preview(path, image);
  EXPECT_EQ(std::lround(read_image(path).at(1, 0)[0] * 255.f), 255);

  // One stop of exposure doubles the radiance: 0.5 then shows as 1 did.
  ImageRGBA half(1, 1);
  half.pixels = {0.5f, 0.5f, 0.5f, 1.f};
  write_png_preview(path, half, 1.f, ViewTransform::reinhard);
  EXPECT_EQ(std::lround(read_image(path).at(0, 0)[0] * 255.f), 188);
  EXPECT_EQ(preview_byte(0.5f, std::exp2(1.f), ViewTransform::reinhard), 188);
  EXPECT_EQ(preview_byte(0.5f, std::exp2(1.f)), 255);
  EXPECT_THROW(write_png_preview(path, half, std::numeric_limits<float>::infinity()), std::invalid_argument);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"preview.png"});
}

TEST(PngPreview, ViewTransformNamesRoundTripAndBadOnesAreNamed) {
  for (ViewTransform v : {ViewTransform::standard, ViewTransform::filmic, ViewTransform::reinhard}) {
    EXPECT_EQ(parse_view_transform(view_transform_name(v)), v);
  }
  try {
    parse_view_transform("agx");
    FAIL() << "agx was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'agx' is not a view transform (standard, filmic or reinhard)"),
              std::string::npos) << e.what();
  }
}

TEST(ReadImage, EightBitRgbaPngKeepsStraightAlpha) {
  TempDir dir;
  const std::vector<uint16_t> samples = {0, 128, 255, 128, /**/ 255, 255, 255, 0, /**/ 1, 2, 3, 255};
  const std::string path = dir.file("rgba8.png");
  write_bytes(path, encode_png(3, 1, PngColour::rgba, 8, samples));
  const ImageRGBA image = read_image(path);
  ASSERT_EQ(image.width, 3);
  ASSERT_EQ(image.height, 1);
  // Values as stored, scaled by 1/255; colour is not multiplied by alpha (white at alpha 0 stays white).
  for (size_t i = 0; i < samples.size(); ++i) EXPECT_FLOAT_EQ(image.pixels[i], float(samples[i]) / 255.f) << i;
}

TEST(ReadImage, SixteenBitPngScaledToUnitRange) {
  TempDir dir;
  const std::vector<uint16_t> samples = {0, 1, 32768, /**/ 65535, 4660, 65534};
  const std::string path = dir.file("rgb16.png");
  write_bytes(path, encode_png(2, 1, PngColour::rgb, 16, samples));
  const ImageRGBA image = read_image(path);
  ASSERT_EQ(image.width, 2);
  for (int x = 0; x < 2; ++x) {
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(image.at(x, 0)[c], float(samples[3 * x + c]) / 65535.f);
    EXPECT_EQ(image.at(x, 0)[3], 1.f);  // RGB gains an opaque alpha
  }
  // 1/65535 is distinguishable from 0: the file's 16 bits were not cut to 8.
  EXPECT_GT(image.at(0, 0)[1], 0.f);
}

TEST(ReadImage, GreyImagesBecomeRgba) {
  TempDir dir;
  const std::string grey_path = dir.file("grey.png");
  write_bytes(grey_path, encode_png(2, 2, PngColour::grey, 8, {0, 51, 204, 255}));
  const ImageRGBA grey = read_image(grey_path);
  ASSERT_EQ(grey.width, 2);
  ASSERT_EQ(grey.height, 2);
  const float levels[] = {0.f, 0.2f, 0.8f, 1.f};
  for (int i = 0; i < 4; ++i) {
    const float* p = grey.at(i % 2, i / 2);
    EXPECT_FLOAT_EQ(p[0], levels[i]);
    EXPECT_EQ(p[1], p[0]);
    EXPECT_EQ(p[2], p[0]);
    EXPECT_EQ(p[3], 1.f);
  }
  const std::string grey_alpha_path = dir.file("grey_alpha.png");
  write_bytes(grey_alpha_path, encode_png(1, 1, PngColour::grey_alpha, 16, {65535, 13107}));
  const ImageRGBA grey_alpha = read_image(grey_alpha_path);
  const float* ga = grey_alpha.at(0, 0);
  EXPECT_EQ(ga[0], 1.f);
  EXPECT_EQ(ga[1], 1.f);
  EXPECT_EQ(ga[2], 1.f);
  EXPECT_FLOAT_EQ(ga[3], 0.2f);
}

TEST(ReadImage, FromMemoryWithOrWithoutAnExtension) {
  const std::vector<uint8_t> png = encode_png(2, 1, PngColour::rgb, 8, {255, 0, 51, 0, 102, 255});
  for (const std::string name : {"texture.png", "scene.glb#image0"}) {
    const ImageRGBA image = read_image_from_memory(png.data(), png.size(), name);
    ASSERT_EQ(image.width, 2) << name;
    ASSERT_EQ(image.height, 1) << name;
    EXPECT_FLOAT_EQ(image.at(0, 0)[0], 1.f) << name;
    EXPECT_FLOAT_EQ(image.at(0, 0)[2], 0.2f) << name;
    EXPECT_FLOAT_EQ(image.at(1, 0)[1], 0.4f) << name;
    EXPECT_EQ(image.at(1, 0)[3], 1.f) << name;
  }
}

TEST(ReadImage, FromMemoryWithoutASignatureGoesByTheExtension) {
  // An uncompressed true-colour TGA (Truevision TGA 2.0, image type 2), 2x1, bottom-up rows, BGR order. TGA has
  // no magic number, so only the name's extension can pick its reader.
  std::vector<uint8_t> tga = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 1, 0, 24, 0};
  tga.insert(tga.end(), {51, 102, 255, /**/ 0, 0, 0});
  const ImageRGBA image = read_image_from_memory(tga.data(), tga.size(), "albedo.tga");
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.height, 1);
  EXPECT_FLOAT_EQ(image.at(0, 0)[0], 1.f);
  EXPECT_FLOAT_EQ(image.at(0, 0)[1], 0.4f);
  EXPECT_FLOAT_EQ(image.at(0, 0)[2], 0.2f);
  EXPECT_EQ(image.at(1, 0)[0], 0.f);
}

TEST(ImageErrors, UnreadableFilesAndBytesNameTheirSource) {
  TempDir dir;
  const std::string missing = dir.file("absent.png");
  expect_image_error_naming(missing, [&] { read_image(missing); });
  expect_image_error_naming(missing, [&] { read_image_metadata(missing); });

  const std::string garbage = dir.file("garbage.png");
  write_bytes(garbage, std::vector<uint8_t>(300, 0x5A));
  expect_image_error_naming(garbage, [&] { read_image(garbage); });

  // A valid header followed by a cut-off pixel stream.
  std::vector<uint8_t> png = encode_png(64, 64, PngColour::rgba, 8, std::vector<uint16_t>(64 * 64 * 4, 77));
  png.resize(png.size() / 2);
  const std::string truncated = dir.file("truncated.png");
  write_bytes(truncated, png);
  expect_image_error_naming(truncated, [&] { read_image(truncated); });
  expect_image_error_naming("embedded.png", [&] { read_image_from_memory(png.data(), png.size(), "embedded.png"); });

  const std::vector<uint8_t> noise(100, 0x33);
  expect_image_error_naming("noise.jpg", [&] { read_image_from_memory(noise.data(), noise.size(), "noise.jpg"); });
  expect_image_error_naming("empty.png", [&] { read_image_from_memory(nullptr, 0, "empty.png"); });
}

/// The message of the ImageError that `action` throws, or "" (and a test failure) when it throws none.
template <typename Action>
std::string image_error_message(Action action) {
  try {
    action();
  } catch (const ImageError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ImageError";
  return "";
}

TEST(ImageErrors, DeclaredSizesOverTheLimitAreRefusedBeforeAnyPixelIsAllocated) {
  TempDir dir;
  const std::vector<uint8_t> small = encode_png(2, 1, PngColour::rgba, 8, std::vector<uint16_t>(8, 200));
  // One side over 65536, or 2^28 pixels exceeded with both sides inside (what a 16384^2 render is not).
  const std::pair<uint32_t, uint32_t> oversized[] = {{65537, 1}, {1, 100000}, {100000, 100000}, {16384, 16385}};
  for (const auto& [width, height] : oversized) {
    const std::string declared = std::to_string(width) + "x" + std::to_string(height);
    const std::vector<uint8_t> png = image_testing::with_declared_size(small, width, height);
    const std::string path = dir.file("claims-" + declared + ".png");
    write_bytes(path, png);
    const std::string from_file = image_error_message([&] { read_image(path); });
    EXPECT_NE(from_file.find(path), std::string::npos) << from_file;
    EXPECT_NE(from_file.find("declared size " + declared), std::string::npos) << from_file;
    const std::string name = "scene.glb#image" + declared;
    const std::string from_memory = image_error_message([&] { read_image_from_memory(png.data(), png.size(), name); });
    EXPECT_NE(from_memory.find(name), std::string::npos) << from_memory;
    EXPECT_NE(from_memory.find("declared size " + declared), std::string::npos) << from_memory;
  }
  // A side of exactly 65536 is within the limit: this file fails only on its short pixel stream.
  const std::vector<uint8_t> wide = image_testing::with_declared_size(small, 65536, 1);
  const std::string message = image_error_message([&] { read_image_from_memory(wide.data(), wide.size(), "wide.png"); });
  EXPECT_EQ(message.find("declared size"), std::string::npos) << message;
}

TEST(ImageHeader, TheDeclaredSizeIsReadWithoutTheReadersLimits) {
  const std::vector<uint8_t> small = encode_png(3, 2, PngColour::rgb, 8, std::vector<uint16_t>(18, 100));
  const ImageHeader header = read_image_header_from_memory(small.data(), small.size(), "small.png");
  EXPECT_EQ(header.width, 3);
  EXPECT_EQ(header.height, 2);
  EXPECT_EQ(header.channels, 3);
  // Over the readers' limits, the header still says what the file claims: a caller applies its own limit.
  const std::vector<uint8_t> huge = image_testing::with_declared_size(small, 100000, 100000);
  EXPECT_EQ(read_image_header_from_memory(huge.data(), huge.size(), "huge.png").pixels(), int64_t(10000000000));
  const std::string garbage = "not an image at all";
  const std::string message =
      image_error_message([&] { read_image_header_from_memory(garbage.data(), garbage.size(), "junk.png"); });
  EXPECT_NE(message.find("junk.png"), std::string::npos) << message;
}

TEST(ImageErrors, FailedWritesNameThePathAndLeaveNoTemporaryFile) {
  TempDir dir;
  const ImageRGBA image(2, 2);
  // A folder that does not exist: nothing can be created.
  const std::string nowhere = dir.file("no-such-folder/out.exr");
  expect_image_error_naming(nowhere, [&] { write_exr(nowhere, image, {}, {}); });
  const std::string nowhere_png = dir.file("no-such-folder/out.png");
  expect_image_error_naming(nowhere_png, [&] { write_png_preview(nowhere_png, image); });

  // A target that is a non-empty folder: the temporary file is written, then the rename fails and it must go.
  const std::string taken = dir.file("taken.exr");
  std::filesystem::create_directories(taken + "/inside");
  expect_image_error_naming(taken, [&] { write_exr(taken, image, {}, {}); });
  const std::string taken_png = dir.file("taken.png");
  std::filesystem::create_directories(taken_png + "/inside");
  expect_image_error_naming(taken_png, [&] { write_png_preview(taken_png, image); });
  EXPECT_FALSE(has_temporary_file(dir));
  EXPECT_EQ(dir.entries().size(), 2u);
}

TEST(CompareImages, AnalyticErrors) {
  ImageRGBA reference(8, 4);
  for (size_t p = 0; p < reference.pixel_count(); ++p)
    for (int c = 0; c < 4; ++c) reference.pixels[4 * p + c] = 0.3f;

  const ImageDifference same = compare_images(reference, reference);
  EXPECT_EQ(same.rmse, 0.0);
  EXPECT_EQ(same.relative_mse, 0.0);
  EXPECT_EQ(same.psnr_db, std::numeric_limits<double>::infinity());

  // +0.1 everywhere: RMSE 0.1, PSNR 10 log10(1 / 0.01) = 20 dB, relMSE 0.01 / (0.3^2 + 0.01) = 0.1.
  ImageRGBA offset = reference;
  for (float& v : offset.pixels) v += 0.1f;
  const ImageDifference d = compare_images(offset, reference);
  EXPECT_NEAR(d.rmse, 0.1, 1e-6);
  EXPECT_NEAR(d.psnr_db, 20.0, 1e-4);
  EXPECT_NEAR(d.relative_mse, 0.1, 1e-6);

  // Alpha is not compared; half the pixels off by 0.2 in one channel: MSE = 0.04 / 2 / 3.
  ImageRGBA partial = reference;
  for (size_t p = 0; p < partial.pixel_count(); ++p) {
    partial.pixels[4 * p + 3] = 0.f;
    if (p % 2 == 0) partial.pixels[4 * p + 1] = 0.5f;
  }
  EXPECT_NEAR(compare_images(partial, reference).rmse, std::sqrt(0.04 / 6.0), 1e-6);

  // A NaN must not pass for a perfect match.
  ImageRGBA broken = reference;
  broken.pixels[5] = std::numeric_limits<float>::quiet_NaN();
  const ImageDifference nan = compare_images(broken, reference);
  EXPECT_TRUE(std::isnan(nan.rmse) && std::isnan(nan.relative_mse) && std::isnan(nan.psnr_db));

  expect_image_error_naming("compare_images", [&] { compare_images(ImageRGBA(8, 3), reference); });
}

TEST(CountNonfinitePixels, CountsPixelsWithNanOrInf) {
  ImageRGBA image(4, 2);
  EXPECT_EQ(count_nonfinite_pixels(image), 0u);
  image.at(1, 0)[0] = std::numeric_limits<float>::quiet_NaN();
  image.at(3, 0)[3] = std::numeric_limits<float>::infinity();
  image.at(2, 1)[1] = -std::numeric_limits<float>::infinity();
  image.at(2, 1)[2] = std::numeric_limits<float>::quiet_NaN();  // same pixel: counted once
  image.at(0, 1)[0] = std::numeric_limits<float>::max();        // large but finite
  EXPECT_EQ(count_nonfinite_pixels(image), 3u);
}

}  // namespace
}  // namespace dacrt
