#pragma once
// Test inputs made without OpenImageIO, so that the reader is checked against bytes we control: a minimal PNG
// encoder (stored deflate blocks, no compression) and a self-deleting temporary folder.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace dacrt::image_testing {

/// A fresh folder under the system's temporary folder, removed with everything in it at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("dacrt-image-" + std::string(test->name()) + "-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Names of the entries directly in the folder.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path_)) names.push_back(entry.path().filename());
    return names;
  }

 private:
  std::filesystem::path path_;
};

inline void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

namespace detail {

/// CRC-32 as the PNG specification defines it (ISO 3309, reflected polynomial 0xEDB88320).
inline uint32_t crc32(const uint8_t* data, size_t size, uint32_t crc = 0xFFFFFFFFu) {
  for (size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc;
}

inline void put_be32(std::vector<uint8_t>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(uint8_t(v >> shift));
}

inline void put_chunk(std::vector<uint8_t>& png, const char type[4], const std::vector<uint8_t>& data) {
  put_be32(png, uint32_t(data.size()));
  const size_t start = png.size();
  png.insert(png.end(), type, type + 4);
  png.insert(png.end(), data.begin(), data.end());
  put_be32(png, crc32(png.data() + start, png.size() - start) ^ 0xFFFFFFFFu);
}

/// A zlib stream (RFC 1950) of stored deflate blocks (RFC 1951, BTYPE 00) with the Adler-32 trailer.
inline std::vector<uint8_t> zlib_stored(const std::vector<uint8_t>& raw) {
  std::vector<uint8_t> z = {0x78, 0x01};
  size_t offset = 0;
  do {
    const size_t length = std::min<size_t>(raw.size() - offset, 65535);
    const bool last = offset + length == raw.size();
    z.push_back(last ? 1 : 0);
    z.push_back(uint8_t(length));
    z.push_back(uint8_t(length >> 8));
    z.push_back(uint8_t(~length));
    z.push_back(uint8_t(~length >> 8));
    z.insert(z.end(), raw.begin() + std::ptrdiff_t(offset), raw.begin() + std::ptrdiff_t(offset + length));
    offset += length;
  } while (offset < raw.size());
  uint32_t a = 1, b = 0;
  for (uint8_t byte : raw) {
    a = (a + byte) % 65521;
    b = (b + a) % 65521;
  }
  put_be32(z, (b << 16) | a);
  return z;
}

}  // namespace detail

/// PNG colour types (PNG specification, table 11.1) and their channel counts.
enum class PngColour : uint8_t { grey = 0, rgb = 2, grey_alpha = 4, rgba = 6 };
inline int png_channels(PngColour colour) {
  return colour == PngColour::grey ? 1 : colour == PngColour::rgb ? 3 : colour == PngColour::grey_alpha ? 2 : 4;
}

/// A PNG of `samples` (png_channels(colour) per pixel, row-major; 0-255 for 8 bits, 0-65535 for 16 bits).
inline std::vector<uint8_t> encode_png(int width, int height, PngColour colour, int bit_depth,
                                       const std::vector<uint16_t>& samples) {
  const size_t row_samples = size_t(width) * size_t(png_channels(colour));
  std::vector<uint8_t> raw;
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);  // filter type None
    for (size_t i = 0; i < row_samples; ++i) {
      const uint16_t v = samples.at(size_t(y) * row_samples + i);
      if (bit_depth == 16) raw.push_back(uint8_t(v >> 8));  // PNG stores 16-bit samples big-endian
      raw.push_back(uint8_t(v));
    }
  }
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<uint8_t> header;
  detail::put_be32(header, uint32_t(width));
  detail::put_be32(header, uint32_t(height));
  header.insert(header.end(), {uint8_t(bit_depth), uint8_t(colour), 0, 0, 0});  // deflate, filter 0, no interlace
  detail::put_chunk(png, "IHDR", header);
  detail::put_chunk(png, "IDAT", detail::zlib_stored(raw));
  detail::put_chunk(png, "IEND", {});
  return png;
}

/// `png` with its header (IHDR, always the first chunk) rewritten to declare width x height: what a damaged or
/// hostile file looks like to a reader that trusts the header (the pixel stream stays as short as it was).
inline std::vector<uint8_t> with_declared_size(std::vector<uint8_t> png, uint32_t width, uint32_t height) {
  constexpr size_t kIhdrType = 12, kIhdrData = 16, kIhdrLength = 13;  // after the 8-byte signature and the length
  std::vector<uint8_t> size;
  detail::put_be32(size, width);
  detail::put_be32(size, height);
  std::copy(size.begin(), size.end(), png.begin() + kIhdrData);
  std::vector<uint8_t> crc;
  detail::put_be32(crc, detail::crc32(png.data() + kIhdrType, 4 + kIhdrLength) ^ 0xFFFFFFFFu);
  std::copy(crc.begin(), crc.end(), png.begin() + kIhdrData + kIhdrLength);
  return png;
}

}  // namespace dacrt::image_testing
