#include "tests/server/support/test_gltf.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/image/image_test_support.h"

namespace dacrt::server::testing {
namespace {

using Json = nlohmann::json;

/// The binary buffer and the JSON entries that describe it, built together so offsets always agree.
class BufferBuilder {
 public:
  /// Positions as a float VEC3 accessor (with min and max, which glTF requires); returns its index.
  int add_positions(const std::vector<float>& xyz) {
    float lo[3] = {xyz[0], xyz[1], xyz[2]}, hi[3] = {xyz[0], xyz[1], xyz[2]};
    for (size_t i = 0; i < xyz.size(); ++i) {
      lo[i % 3] = std::min(lo[i % 3], xyz[i]);
      hi[i % 3] = std::max(hi[i % 3], xyz[i]);
    }
    const int view = add_view(xyz.data(), xyz.size() * sizeof(float), 34962);  // ARRAY_BUFFER
    accessors_.push_back({{"bufferView", view}, {"componentType", 5126}, {"count", xyz.size() / 3},
                          {"type", "VEC3"}, {"min", {lo[0], lo[1], lo[2]}}, {"max", {hi[0], hi[1], hi[2]}}});
    return int(accessors_.size()) - 1;
  }
  /// Triangle indices as an unsigned short SCALAR accessor; returns its index.
  int add_indices(const std::vector<uint16_t>& indices) {
    const int view = add_view(indices.data(), indices.size() * sizeof(uint16_t), 34963);  // ELEMENT_ARRAY_BUFFER
    accessors_.push_back({{"bufferView", view}, {"componentType", 5123}, {"count", indices.size()}, {"type", "SCALAR"}});
    return int(accessors_.size()) - 1;
  }
  /// Keyframe times as a float SCALAR accessor (with the min and max glTF requires of animation inputs).
  int add_times(const std::vector<float>& times) {
    const int view = add_view(times.data(), times.size() * sizeof(float), 0);
    accessors_.push_back({{"bufferView", view}, {"componentType", 5126}, {"count", times.size()}, {"type", "SCALAR"},
                          {"min", {*std::min_element(times.begin(), times.end())}},
                          {"max", {*std::max_element(times.begin(), times.end())}}});
    return int(accessors_.size()) - 1;
  }
  const std::string& bytes() const { return bytes_; }
  const Json& views() const { return views_; }
  const Json& accessors() const { return accessors_; }

 private:
  int add_view(const void* data, size_t size, int target) {
    while (bytes_.size() % 4 != 0) bytes_.push_back('\0');  // accessors of floats must be 4-byte aligned
    views_.push_back({{"buffer", 0}, {"byteOffset", bytes_.size()}, {"byteLength", size}});
    if (target != 0) views_.back()["target"] = target;  // 0: animation data, which has no target
    bytes_.append(static_cast<const char*>(data), size);
    return int(views_.size()) - 1;
  }

  std::string bytes_;
  Json views_ = Json::array();
  Json accessors_ = Json::array();
};

/// The box [-0.5, 0.5] x [0, 1] x [-0.5, 0.5], four vertices per face (flat normals), outward winding.
void add_box(std::vector<float>& xyz, std::vector<uint16_t>& indices) {
  // Each face: its normal axis and sign; corners from two tangent axes.
  for (int axis = 0; axis < 3; ++axis) {
    for (const float sign : {-1.f, 1.f}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const uint16_t base = uint16_t(xyz.size() / 3);
      for (const auto& [a, b] : {std::pair{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}) {
        float p[3];
        p[axis] = 0.5f * sign;
        p[u] = 0.5f * a;
        p[v] = 0.5f * b;
        p[1] += 0.5f;  // the box stands on the floor
        xyz.insert(xyz.end(), {p[0], p[1], p[2]});
      }
      // (u, v, axis) is right-handed, so counter-clockwise around +axis for sign > 0.
      if (sign > 0) {
        indices.insert(indices.end(), {base, uint16_t(base + 1), uint16_t(base + 2), base, uint16_t(base + 2),
                                       uint16_t(base + 3)});
      } else {
        indices.insert(indices.end(), {base, uint16_t(base + 2), uint16_t(base + 1), base, uint16_t(base + 3),
                                       uint16_t(base + 2)});
      }
    }
  }
}

/// The scene's JSON (without buffers) and its binary buffer. `animation_seconds` > 0: two animations of the box
/// over [0, animation_seconds], "slide" (x from -0.5 to 0.5) and "hop" (y from 0 to 0.5), both LINEAR.
Json scene_json(std::string* bin, double animation_seconds = 0.0) {
  BufferBuilder buffer;
  const int floor_positions = buffer.add_positions({-1, 0, -1, 1, 0, -1, 1, 0, 1, -1, 0, 1});
  const int floor_indices = buffer.add_indices({0, 2, 1, 0, 3, 2});  // facing +y
  std::vector<float> box_xyz;
  std::vector<uint16_t> box_indices;
  add_box(box_xyz, box_indices);
  const int box_positions = buffer.add_positions(box_xyz);
  const int box_index_accessor = buffer.add_indices(box_indices);
  Json animations = Json::array();
  if (animation_seconds > 0) {
    const int times = buffer.add_times({0.f, float(animation_seconds)});
    for (const auto& [name, to] : {std::pair{"slide", std::vector<float>{-0.5f, 0, 0, 0.5f, 0, 0}},
                                   std::pair{"hop", std::vector<float>{0, 0, 0, 0, 0.5f, 0}}}) {
      const int values = buffer.add_positions(to);
      animations.push_back({{"name", name},
                            {"samplers", {{{"input", times}, {"output", values}, {"interpolation", "LINEAR"}}}},
                            {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}}}}});
    }
  }
  *bin = buffer.bytes();

  const double tilt = -20.0 * M_PI / 180.0;  // the camera looks 20 degrees down
  Json doc = {
      {"asset", {{"version", "2.0"}, {"generator", "dacrt service tests"}}},
      {"extensionsUsed", {"KHR_lights_punctual"}},
      {"extensions", {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}, {"color", {1, 1, 1}},
                                                            {"intensity", 20}}}}}}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0, 1, 2, 3}}}}},
      {"nodes",
       {{{"name", "floor"}, {"mesh", 0}, {"scale", {2, 1, 2}}},
        {{"name", "box"}, {"mesh", 1}},
        {{"name", "light"}, {"translation", {0.5, 2.5, 1.5}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}},
        {{"name", "camera"},
         {"camera", 0},
         {"translation", {0, 2, 3.5}},
         {"rotation", {std::sin(tilt / 2), 0, 0, std::cos(tilt / 2)}}}}},
      {"cameras", {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.05}}}}}},
      {"materials",
       {{{"name", "floor"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.8, 0.8, 1}},
                                                      {"metallicFactor", 0}, {"roughnessFactor", 1}}}},
        {{"name", "box"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.8, 0.3, 0.2, 1}},
                                                    {"metallicFactor", 0}, {"roughnessFactor", 0.6}}}}}},
      {"meshes",
       {{{"name", "floor"},
         {"primitives", {{{"attributes", {{"POSITION", floor_positions}}}, {"indices", floor_indices}, {"material", 0}}}}},
        {{"name", "box"},
         {"primitives",
          {{{"attributes", {{"POSITION", box_positions}}}, {"indices", box_index_accessor}, {"material", 1}}}}}}},
      {"bufferViews", buffer.views()},
      {"accessors", buffer.accessors()},
  };
  if (!animations.empty()) doc["animations"] = animations;
  return doc;
}

void append_u32(std::string& out, uint32_t value) {
  char bytes[4];
  std::memcpy(bytes, &value, 4);  // GLB is little-endian, as x86-64
  out.append(bytes, 4);
}

/// The GLB container of `doc` and its buffer.
std::string glb_of(Json doc, std::string bin) {
  doc["buffers"] = {{{"byteLength", bin.size()}}};
  std::string json = doc.dump();
  while (json.size() % 4 != 0) json.push_back(' ');  // the JSON chunk is padded with spaces
  while (bin.size() % 4 != 0) bin.push_back('\0');   // the BIN chunk with zeros
  std::string glb = "glTF";
  append_u32(glb, 2);
  append_u32(glb, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
  append_u32(glb, uint32_t(json.size()));
  append_u32(glb, 0x4E4F534A);  // "JSON"
  glb += json;
  append_u32(glb, uint32_t(bin.size()));
  append_u32(glb, 0x004E4942);  // "BIN\0"
  glb += bin;
  return glb;
}

}  // namespace

std::string make_test_glb() {
  std::string bin;
  Json doc = scene_json(&bin);
  return glb_of(std::move(doc), std::move(bin));
}

std::string make_animated_test_glb(double seconds) {
  std::string bin;
  Json doc = scene_json(&bin, seconds);
  return glb_of(std::move(doc), std::move(bin));
}

std::string make_test_gltf(const std::string& bin_name, std::string* bin) {
  Json doc = scene_json(bin);
  doc["buffers"] = {{{"byteLength", bin->size()}, {"uri", bin_name}}};
  return doc.dump(1);
}

std::string make_test_png(int width, int height) {
  std::vector<uint16_t> samples;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) samples.insert(samples.end(), {uint16_t(x * 255 / width), uint16_t(y * 255 / height), 128});
  }
  const std::vector<uint8_t> png = image_testing::encode_png(width, height, image_testing::PngColour::rgb, 8, samples);
  return std::string(png.begin(), png.end());
}

std::string png_declaring(std::string png, uint32_t width, uint32_t height) {
  const std::vector<uint8_t> rewritten =
      image_testing::with_declared_size(std::vector<uint8_t>(png.begin(), png.end()), width, height);
  return std::string(rewritten.begin(), rewritten.end());
}

std::vector<FolderFile> make_exporter_folder(const std::vector<std::string>& image_uris,
                                             const std::vector<std::string>& missing) {
  std::string bin;
  Json doc = scene_json(&bin);
  doc["buffers"] = {{{"byteLength", bin.size()}, {"uri", "scene.bin"}}};
  doc["images"] = Json::array();
  doc["textures"] = Json::array();
  for (size_t i = 0; i < image_uris.size(); ++i) {
    doc["images"].push_back({{"uri", image_uris[i]}});
    doc["textures"].push_back({{"source", i}});
  }
  if (!image_uris.empty()) doc["materials"][1]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  // Further images are the floor's: each material slot names one texture.
  if (image_uris.size() > 1) doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 1}};
  if (image_uris.size() > 2) doc["materials"][0]["emissiveTexture"] = {{"index", 2}};
  std::vector<FolderFile> files = {{"scene.gltf", doc.dump(1)}, {"scene.bin", bin}};
  for (const std::string& uri : image_uris) {
    if (std::find(missing.begin(), missing.end(), uri) == missing.end()) files.push_back({uri, make_test_png(8, 8)});
  }
  return files;
}

}  // namespace dacrt::server::testing
