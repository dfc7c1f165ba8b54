#pragma once
// Helpers for the render-scene tests: a PNG encoder whose every decoded byte is known, small glTF files with a
// material, and checks on RenderScene.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "scene/render_scene.h"
#include "scene_test_support.h"

namespace dacrt::render_scene_testing {

using nlohmann::json;
using scene_testing::GltfWriter;
using scene_testing::TempDir;
using scene_testing::unit_triangle;
namespace st = scene_testing;

// ---- A PNG encoder: 8- or 16-bit RGBA, zlib "stored" (uncompressed) blocks, so that every byte of
// ---- the decoded image is known (W3C PNG specification; RFC 1950 and 1951 for the zlib stream).

inline uint32_t crc32(const uint8_t* data, size_t size, uint32_t crc = 0xFFFFFFFFu) {
  for (size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc;
}

inline void put_u32_be(std::vector<uint8_t>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(uint8_t(v >> shift));
}

inline void put_chunk(std::vector<uint8_t>& png, const char type[4], const std::vector<uint8_t>& data) {
  put_u32_be(png, uint32_t(data.size()));
  std::vector<uint8_t> typed(type, type + 4);
  typed.insert(typed.end(), data.begin(), data.end());
  png.insert(png.end(), typed.begin(), typed.end());
  put_u32_be(png, crc32(typed.data(), typed.size()) ^ 0xFFFFFFFFu);
}

/// A width x height RGBA PNG of `bits` (8 or 16) per channel; `rgba` holds its samples as PNG stores them
/// (4 or 8 bytes per pixel, 16-bit samples big-endian), rows from the top.
inline std::vector<uint8_t> make_png(int width, int height, const std::vector<uint8_t>& rgba, int bits = 8) {
  const int row_bytes = width * 4 * bits / 8;
  std::vector<uint8_t> raw;  // each row: filter type 0 (None), then the pixels
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), rgba.begin() + row_bytes * y, rgba.begin() + row_bytes * (y + 1));
  }
  std::vector<uint8_t> zlib = {0x78, 0x01};
  for (size_t at = 0; at < raw.size() || at == 0; at += 65535) {
    const size_t n = std::min<size_t>(65535, raw.size() - at);
    zlib.push_back(at + n >= raw.size() ? 1 : 0);  // BFINAL on the last block, BTYPE 00 (stored)
    zlib.insert(zlib.end(), {uint8_t(n), uint8_t(n >> 8), uint8_t(~n), uint8_t(~n >> 8)});
    zlib.insert(zlib.end(), raw.begin() + long(at), raw.begin() + long(at + n));
    if (raw.empty()) break;
  }
  uint32_t a = 1, b = 0;  // Adler-32 of the uncompressed bytes
  for (uint8_t byte : raw) a = (a + byte) % 65521, b = (b + a) % 65521;
  put_u32_be(zlib, (b << 16) | a);

  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<uint8_t> header;
  put_u32_be(header, uint32_t(width));
  put_u32_be(header, uint32_t(height));
  // Bit depth, colour type 6 (RGBA), deflate, no filter, no interlace.
  header.insert(header.end(), {uint8_t(bits), 6, 0, 0, 0});
  put_chunk(png, "IHDR", header);
  put_chunk(png, "IDAT", zlib);
  put_chunk(png, "IEND", {});
  return png;
}

/// Two pixels with known bytes: (188, 10, 255, 128) and (0, 64, 128, 255).
inline const std::vector<uint8_t> kTexels = {188, 10, 255, 128, 0, 64, 128, 255};

/// The sRGB decoding written out independently of the loader (IEC 61966-2-1).
inline double srgb_decode(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

/// A file with one unit triangle (with uvs) using material 0, which the caller fills in.
inline GltfWriter triangle_with_material(const json& material) {
  GltfWriter w;
  const int positions = w.add_positions(unit_triangle());
  const std::vector<float> uvs = {0.25f, 0.5f, 0.75f, 0.5f, 0.25f, 0.5f};
  const int texcoords = w.add_accessor(w.add_view(uvs.data(), uvs.size() * 4), st::kFloat, 3, "VEC2");
  json primitive = GltfWriter::primitive(positions);
  primitive["attributes"]["TEXCOORD_0"] = texcoords;
  primitive["material"] = 0;
  w.doc["meshes"].push_back({{"primitives", {primitive}}});
  w.doc["materials"].push_back(material);
  w.set_scene({w.add_node({{"mesh", 0}})});
  return w;
}

/// Adds the PNG as image + texture in a bufferView of the binary buffer; returns the texture index.
inline int add_embedded_png(GltfWriter& w, const std::vector<uint8_t>& png) {
  const int view = w.add_view(png.data(), png.size());
  w.doc["images"].push_back({{"bufferView", view}, {"mimeType", "image/png"}});
  w.doc["textures"].push_back({{"source", int(w.doc["images"].size()) - 1}});
  return int(w.doc["textures"].size()) - 1;
}

inline int add_uri_image(GltfWriter& w, const std::string& uri) {
  w.doc["images"].push_back({{"uri", uri}});
  w.doc["textures"].push_back({{"source", int(w.doc["images"].size()) - 1}});
  return int(w.doc["textures"].size()) - 1;
}

inline bool any_warning_contains(const RenderScene& scene, const std::string& part) {
  for (const std::string& w : scene.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

inline std::string all_warnings(const RenderScene& scene) {
  std::string out;
  for (const std::string& w : scene.warnings) out += w + "\n";
  return out;
}

/// The message of the SceneError that `load` throws, or "" when it does not throw one.
template <typename Load>
inline std::string scene_error(Load&& load) {
  try {
    load();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}


/// What the renderer relies on in every loaded scene.
inline void expect_consistent(const RenderScene& s) {
  ASSERT_GT(s.mesh.triangle_count(), 0u);
  ASSERT_FALSE(s.materials.empty());
  ASSERT_EQ(s.normals.size(), s.mesh.positions.size());
  ASSERT_EQ(s.uvs.size(), 2 * s.mesh.positions.size());
  ASSERT_EQ(s.triangle_material.size(), s.mesh.triangle_count());
  for (uint32_t m : s.triangle_material) ASSERT_LT(m, s.materials.size());
  // Unit length, or zero: a flat-shaded vertex (a primitive without NORMAL, glTF 2.0 §3.7.2.1).
  for (const Vec3f& n : s.normals) {
    if (length(n) != 0.f) {
      ASSERT_NEAR(length(n), 1.f, 1e-5f);
    }
  }
  for (float uv : s.uvs) ASSERT_TRUE(std::isfinite(uv));
  for (const Material& m : s.materials) {
    for (const TextureSlot* slot : {&m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture,
                                    &m.emissive_texture, &m.transmission_texture}) {
      ASSERT_GE(slot->texture, -1);
      ASSERT_LT(slot->texture, int(s.textures.size()));
    }
    for (float c : m.base_color) ASSERT_TRUE(c >= 0.f && c <= 1.f);
    ASSERT_TRUE(m.roughness >= 0.f && m.roughness <= 1.f && m.metallic >= 0.f && m.metallic <= 1.f);
    ASSERT_TRUE(m.ior >= 1.f && std::isfinite(m.ior));
  }
  for (const ImageRGBA& t : s.textures) ASSERT_EQ(t.pixels.size(), 4 * t.pixel_count());
  for (const PunctualLight& l : s.lights) {
    ASSERT_TRUE(is_finite(l.position) && is_finite(l.direction));
    ASSERT_LT(l.inner_cone_angle, l.outer_cone_angle);
  }
}


}  // namespace dacrt::render_scene_testing
