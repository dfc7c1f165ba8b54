#pragma once
// Helpers for the scene tests, kept apart from the tracers so that a scene test fails only for a scene bug:
// a topological watertightness check, a brute-force ray cast, and a writer of small glTF files (.gltf with a
// data-URI or external buffer, and .glb) built from C++ arrays.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "scene/procedural_random.h"
#include "scene/triangle_mesh.h"

namespace dacrt::scene_testing {

/// Empty when the mesh is a closed, consistently wound 2-manifold: every directed edge occurs exactly once and
/// its reverse exactly once, and no triangle repeats a vertex. Otherwise the first problem found.
inline std::string watertightness_problem(const TriangleMesh& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t v[3] = {mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) return "triangle " + std::to_string(t) + " repeats a vertex";
    for (int e = 0; e < 3; ++e) ++directed[{v[e], v[(e + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    const std::string name = "edge " + std::to_string(edge.first) + "->" + std::to_string(edge.second);
    if (count != 1) return name + " is used " + std::to_string(count) + " times in the same direction";
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end()) return name + " has no opposite (a boundary edge)";
  }
  return "";
}

/// Number of positions that occur more than once (0 when the builder shares every vertex).
inline size_t duplicate_position_count(const TriangleMesh& mesh) {
  std::map<std::tuple<float, float, float>, int> seen;
  size_t duplicates = 0;
  for (const Vec3f& p : mesh.positions) duplicates += seen[{p.x, p.y, p.z}]++ > 0 ? 1 : 0;
  return duplicates;
}

/// Closest hit distance along origin + t dir (t > 1e-6), by testing every triangle (Moeller-Trumbore in double).
inline std::optional<double> brute_force_hit(const TriangleMesh& mesh, const Vec3f& origin, const Vec3f& dir) {
  std::optional<double> best;
  const double o[3] = {origin.x, origin.y, origin.z}, d[3] = {dir.x, dir.y, dir.z};
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3f a = mesh.vertex(t, 0), b = mesh.vertex(t, 1), c = mesh.vertex(t, 2);
    const double e1[3] = {double(b.x) - a.x, double(b.y) - a.y, double(b.z) - a.z};
    const double e2[3] = {double(c.x) - a.x, double(c.y) - a.y, double(c.z) - a.z};
    const double p[3] = {d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0]};
    const double det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
    if (std::fabs(det) < 1e-18) continue;
    const double s[3] = {o[0] - a.x, o[1] - a.y, o[2] - a.z};
    const double u = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) / det;
    if (u < 0 || u > 1) continue;
    const double q[3] = {s[1] * e1[2] - s[2] * e1[1], s[2] * e1[0] - s[0] * e1[2], s[0] * e1[1] - s[1] * e1[0]};
    const double v = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) / det;
    if (v < 0 || u + v > 1) continue;
    const double dist = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det;
    if (dist > 1e-6 && (!best || dist < *best)) best = dist;
  }
  return best;
}

/// A fresh directory under the system temp folder, removed with everything in it when the object dies.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("dacrt_scene_") + (info ? info->test_suite_name() : "x") + "_" +
                       (info ? info->name() : "y") + "_" + std::to_string(::getpid());
    for (char& ch : name)
      if (ch == '/') ch = '_';
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = (uint32_t(bytes[i]) << 16) | (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                       (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

// glTF constants (glTF 2.0 specification, "Accessor Data Types" and "Meshes").
constexpr int kUnsignedByte = 5121, kUnsignedShort = 5123, kUnsignedInt = 5125, kFloat = 5126;
constexpr int kPoints = 0, kLines = 1, kTriangles = 4, kStrip = 5, kFan = 6;

/// Builds a glTF document with one binary buffer; tests edit `doc` directly for anything unusual.
class GltfWriter {
 public:
  nlohmann::json doc = {{"asset", {{"version", "2.0"}}}};
  std::vector<uint8_t> bin;

  int add_view(const void* data, size_t size, size_t stride = 0) {
    while (bin.size() % 4) bin.push_back(0);
    const size_t offset = bin.size();
    bin.resize(offset + size);
    std::memcpy(bin.data() + offset, data, size);
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
    if (stride) view["byteStride"] = stride;
    return push("bufferViews", view);
  }
  int add_accessor(int view, int component_type, size_t count, const std::string& type, size_t byte_offset = 0) {
    nlohmann::json accessor = {{"componentType", component_type}, {"count", count}, {"type", type}};
    if (view >= 0) accessor["bufferView"] = view;
    if (byte_offset) accessor["byteOffset"] = byte_offset;
    return push("accessors", accessor);
  }
  int add_positions(const std::vector<Vec3f>& positions) {
    return add_accessor(add_view(positions.data(), positions.size() * 12), kFloat, positions.size(), "VEC3");
  }
  template <typename Index>
  int add_indices(const std::vector<Index>& indices) {
    const int type = sizeof(Index) == 1 ? kUnsignedByte : sizeof(Index) == 2 ? kUnsignedShort : kUnsignedInt;
    return add_accessor(add_view(indices.data(), indices.size() * sizeof(Index)), type, indices.size(), "SCALAR");
  }
  /// A mesh with one primitive; indices < 0 means non-indexed, mode < 0 leaves "mode" out.
  int add_mesh(int positions, int indices = -1, int mode = -1) {
    return push("meshes", {{"primitives", nlohmann::json::array({primitive(positions, indices, mode)})}});
  }
  static nlohmann::json primitive(int positions, int indices = -1, int mode = -1) {
    nlohmann::json p = {{"attributes", {{"POSITION", positions}}}};
    if (indices >= 0) p["indices"] = indices;
    if (mode >= 0) p["mode"] = mode;
    return p;
  }
  int add_node(const nlohmann::json& node) { return push("nodes", node); }
  /// One scene holding `roots`, made the default.
  void set_scene(const std::vector<int>& roots) {
    doc["scenes"] = nlohmann::json::array({{{"nodes", roots}}});
    doc["scene"] = 0;
  }

  std::string write_embedded(const TempDir& dir, const std::string& name) {
    nlohmann::json d = doc;
    d["buffers"] = nlohmann::json::array(
        {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
    const std::string path = dir.file(name);
    write_text(path, d.dump());
    return path;
  }
  std::string write_external(const TempDir& dir, const std::string& name, const std::string& bin_name) {
    nlohmann::json d = doc;
    d["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}, {"uri", bin_name}}});
    std::ofstream(dir.file(bin_name), std::ios::binary).write(reinterpret_cast<const char*>(bin.data()),
                                                               std::streamsize(bin.size()));
    const std::string path = dir.file(name);
    write_text(path, d.dump());
    return path;
  }
  /// GLB container: 12-byte header, a JSON chunk padded with spaces, a BIN chunk padded with zeros
  /// (glTF 2.0 specification, "GLB File Format Specification").
  std::string write_glb(const TempDir& dir, const std::string& name) {
    nlohmann::json d = doc;
    std::vector<uint8_t> payload = bin;
    while (payload.size() % 4) payload.push_back(0);
    d["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}}});
    std::string json = d.dump();
    while (json.size() % 4) json += ' ';
    std::vector<uint8_t> glb;
    auto u32 = [&](uint32_t v) {
      for (int i = 0; i < 4; ++i) glb.push_back(uint8_t(v >> (8 * i)));
    };
    const uint32_t total = uint32_t(12 + 8 + json.size() + 8 + payload.size());
    glb.insert(glb.end(), {'g', 'l', 'T', 'F'});
    u32(2);
    u32(total);
    u32(uint32_t(json.size()));
    glb.insert(glb.end(), {'J', 'S', 'O', 'N'});
    glb.insert(glb.end(), json.begin(), json.end());
    u32(uint32_t(payload.size()));
    glb.insert(glb.end(), {'B', 'I', 'N', 0});
    glb.insert(glb.end(), payload.begin(), payload.end());
    const std::string path = dir.file(name);
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(glb.data()), std::streamsize(glb.size()));
    return path;
  }

 private:
  int push(const char* array, const nlohmann::json& value) {
    doc[array].push_back(value);
    return int(doc[array].size()) - 1;
  }
};

/// The unit right triangle in the z = 0 plane, counter-clockwise seen from +z.
inline std::vector<Vec3f> unit_triangle() { return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}; }

inline void expect_near(const Vec3f& actual, const Vec3f& expected, float tolerance = 1e-5f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

/// The whole contents of a file.
inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// A randomly damaged copy of a glTF file's bytes: 1-4 bytes replaced (in JSON, by characters that keep it
/// almost valid, which reaches deeper into the loader), and one time in ten truncated.
inline std::string damaged_copy(const std::string& bytes, bool glb, SplitMix64& rng) {
  std::string damaged = bytes;
  const int flips = 1 + int(rng.next() % 4);
  for (int f = 0; f < flips; ++f) {
    const char* json_chars = "0123456789-.e\"[]{},:";
    damaged[rng.next() % damaged.size()] = glb ? char(rng.next()) : json_chars[rng.next() % 20];
  }
  if (rng.next() % 10 == 0) damaged.resize(rng.next() % damaged.size());
  return damaged;
}

}  // namespace dacrt::scene_testing
