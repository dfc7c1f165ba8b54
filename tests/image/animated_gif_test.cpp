// write_animated_gif (image_io.h): read back through OpenImageIO's GIF reader, frame by frame.

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/image_io.h"
#include "image/tone_map.h"
#include "image_test_support.h"

namespace dacrt {
namespace {

using image_testing::TempDir;

ImageRGBA solid(int width, int height, float r, float g, float b) {
  ImageRGBA image(width, height);
  for (size_t p = 0; p < image.pixel_count(); ++p) {
    image.pixels[4 * p + 0] = r;
    image.pixels[4 * p + 1] = g;
    image.pixels[4 * p + 2] = b;
    image.pixels[4 * p + 3] = 1.f;
  }
  return image;
}

struct GifFrame {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  float fps = 0;
};

std::vector<GifFrame> read_gif(const std::string& path) {
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error("cannot open " + path + ": " + OIIO::geterror());
  std::vector<GifFrame> frames;
  for (int subimage = 0; in->seek_subimage(subimage, 0); ++subimage) {
    const OIIO::ImageSpec& spec = in->spec();
    GifFrame frame{spec.width, spec.height, std::vector<uint8_t>(size_t(spec.width) * size_t(spec.height) * 4), 0.f};
    EXPECT_TRUE(in->read_image(subimage, 0, 0, 4, OIIO::TypeUInt8, frame.rgba.data())) << in->geterror();
    const OIIO::ParamValue* rate = spec.find_attribute("FramesPerSecond");
    if (rate) frame.fps = rate->get_float();
    frames.push_back(std::move(frame));
  }
  return frames;
}

TEST(AnimatedGif, EveryFrameReadsBackInOrderAtItsRate) {
  TempDir dir;
  const std::string path = dir.file("walk.gif");
  // Primary colours and mid grey: exactly representable in any palette, so quantisation cannot blur them.
  const std::vector<ImageRGBA> frames = {solid(6, 4, 1, 0, 0), solid(6, 4, 0, 1, 0), solid(6, 4, 0, 0, 1),
                                         solid(6, 4, 0.214f, 0.214f, 0.214f)};
  // 25 fps is a whole 4/100 s per frame; GIF rounds other rates' delays to hundredths (12 fps reads back as 12.5).
  write_animated_gif(path, frames, 25.0);
  const std::vector<GifFrame> read = read_gif(path);
  ASSERT_EQ(read.size(), frames.size());
  const uint8_t grey = preview_byte(0.214f, 1.f);
  const uint8_t expected[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {grey, grey, grey}};
  for (size_t f = 0; f < read.size(); ++f) {
    ASSERT_EQ(read[f].width, 6);
    ASSERT_EQ(read[f].height, 4);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(read[f].rgba[c], expected[f][c], 2) << "frame " << f << " channel " << c;
      EXPECT_NEAR(read[f].rgba[read[f].rgba.size() - 4 + size_t(c)], expected[f][c], 2) << "frame " << f;
    }
    EXPECT_NEAR(read[f].fps, 25.f, 0.01f) << "frame " << f;
  }
}

TEST(AnimatedGif, BadSequencesAreRefusedNamingTheProblem) {
  TempDir dir;
  const std::string path = dir.file("bad.gif");
  EXPECT_THROW(write_animated_gif(path, {}, 24.0), ImageError);
  try {
    write_animated_gif(path, {solid(4, 4, 1, 1, 1), solid(4, 5, 1, 1, 1)}, 24.0);
    ADD_FAILURE() << "frames of different sizes were written";
  } catch (const ImageError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 1 is 4x5, frame 0 is 4x4"), std::string::npos) << e.what();
  }
  for (const double fps : {0.0, -1.0, 1e9, std::nan("")}) {
    EXPECT_THROW(write_animated_gif(path, {solid(2, 2, 1, 1, 1)}, fps), std::invalid_argument) << fps;
  }
  EXPECT_TRUE(dir.entries().empty()) << "a refused sequence must leave no file";
}

}  // namespace
}  // namespace dacrt
