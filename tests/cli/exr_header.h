#pragma once
// A reader of an OpenEXR file's header that does not go through OpenImageIO, so that the CLI tests check the
// files dacrt-render writes independently of the library that wrote them. Layout from "The OpenEXR File
// Layout" (openexr.com): magic 20000630, a version word, then attributes (name\0 type\0 int32 size, value) up to
// an empty name. Single-part files only, which is what write_exr produces.

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace dacrt::cli_testing {

struct ExrAttribute {
  std::string type;  ///< "string", "int", "float", "chlist", "box2i", ...
  std::string value;  ///< the raw bytes
};

struct ExrHeader {
  std::vector<std::string> channels;  ///< in file order (OpenEXR sorts them by name)
  std::vector<int> channel_types;     ///< 0 uint, 1 half, 2 float
  std::map<std::string, ExrAttribute> attributes;

  bool has(const std::string& name) const { return attributes.count(name) > 0; }
  std::string string_value(const std::string& name) const { return attributes.at(name).value; }
  int32_t int_value(const std::string& name) const {
    int32_t v = 0;
    std::memcpy(&v, attributes.at(name).value.data(), sizeof v);
    return v;
  }
  float float_value(const std::string& name) const {
    float v = 0;
    std::memcpy(&v, attributes.at(name).value.data(), sizeof v);
    return v;
  }
};

/// Throws std::runtime_error for a file that is not a single-part EXR or is cut short.
inline ExrHeader read_exr_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  size_t at = 0;
  const auto need = [&](size_t n) {
    if (at + n > bytes.size()) throw std::runtime_error(path + ": header cut short");
  };
  const auto read_u32 = [&]() {
    need(4);
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= uint32_t(uint8_t(bytes[at + i])) << (8 * i);
    at += 4;
    return v;
  };
  const auto read_name = [&]() {
    const size_t end = bytes.find('\0', at);
    if (end == std::string::npos) throw std::runtime_error(path + ": unterminated name");
    std::string name = bytes.substr(at, end - at);
    at = end + 1;
    return name;
  };
  if (read_u32() != 20000630u) throw std::runtime_error(path + ": not an OpenEXR file");
  const uint32_t version = read_u32();
  if ((version & 0xff) != 2) throw std::runtime_error(path + ": EXR version is not 2");
  if (version & 0x1000) throw std::runtime_error(path + ": multi-part EXR");
  ExrHeader header;
  while (true) {
    const std::string name = read_name();
    if (name.empty()) break;
    ExrAttribute attribute;
    attribute.type = read_name();
    const uint32_t size = read_u32();
    need(size);
    attribute.value = bytes.substr(at, size);
    at += size;
    if (attribute.type == "chlist") {
      // name\0, int32 pixel type, uint8 pLinear, 3 reserved, int32 xSampling, int32 ySampling; then \0.
      size_t c = 0;
      const std::string& v = attribute.value;
      while (c < v.size() && v[c] != '\0') {
        const size_t end = v.find('\0', c);
        if (end == std::string::npos || end + 17 > v.size()) throw std::runtime_error(path + ": bad chlist");
        header.channels.push_back(v.substr(c, end - c));
        int32_t type = 0;
        std::memcpy(&type, v.data() + end + 1, 4);
        header.channel_types.push_back(type);
        c = end + 17;
      }
    }
    header.attributes[name] = attribute;
  }
  return header;
}

}  // namespace dacrt::cli_testing
