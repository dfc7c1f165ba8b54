#include "output/scene_hash.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "output/sha256.h"

namespace dacrt::output {
namespace {

bool ends_with_ignoring_case(const std::string& text, const std::string& suffix) {
  if (text.size() < suffix.size()) return false;
  return std::equal(suffix.begin(), suffix.end(), text.end() - suffix.size(),
                    [](char a, char b) { return std::tolower(uint8_t(a)) == std::tolower(uint8_t(b)); });
}

/// Reads a whole file; false when it cannot be opened.
bool read_file(const std::filesystem::path& path, std::vector<char>& bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

/// glTF URIs are RFC 3986 references: "%20" is a space in the file name (glTF 2.0 §2.8 / 3.3).
std::string percent_decode(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(uint8_t(uri[i + 1])) &&
        std::isxdigit(uint8_t(uri[i + 2]))) {
      out.push_back(char(std::stoi(uri.substr(i + 1, 2), nullptr, 16)));
      i += 2;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

/// The external files a .gltf names, buffers first, then images; data: URIs are part of the .gltf's own bytes.
std::vector<std::string> external_uris(const std::vector<char>& gltf_text) {
  std::vector<std::string> uris;
  const nlohmann::json doc = nlohmann::json::parse(gltf_text.begin(), gltf_text.end(), nullptr, false);
  if (!doc.is_object()) return uris;  // the loader accepted the file, so this does not happen in practice
  for (const char* key : {"buffers", "images"}) {
    if (!doc.contains(key) || !doc[key].is_array()) continue;
    for (const nlohmann::json& item : doc[key]) {
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"].get<std::string>();
      if (!uri.starts_with("data:")) uris.push_back(percent_decode(uri));
    }
  }
  return uris;
}

template <typename T>
void hash_vector(Sha256& hash, const std::vector<T>& values) {
  const uint64_t count = values.size();
  hash.update(&count, sizeof count);  // the length first, so [a][bc] and [ab][c] differ
  if (!values.empty()) hash.update(values.data(), values.size() * sizeof(T));
}

void hash_floats(Sha256& hash, std::initializer_list<float> values) {
  for (const float v : values) hash.update(&v, sizeof v);
}

void hash_ints(Sha256& hash, std::initializer_list<int32_t> values) {
  for (const int32_t v : values) hash.update(&v, sizeof v);
}

void hash_vec3(Sha256& hash, const Vec3f& v) { hash_floats(hash, {v.x, v.y, v.z}); }

void hash_scene_content(Sha256& hash, const RenderScene& scene) {
  hash_vector(hash, scene.mesh.positions);
  hash_vector(hash, scene.mesh.indices);
  hash_vector(hash, scene.normals);
  hash_vector(hash, scene.uvs);
  hash_vector(hash, scene.triangle_material);
  for (const std::vector<float>& set : scene.extra_uvs) hash_vector(hash, set);
  hash_vector(hash, scene.colors);
  // Only when present, so that the hashes of scenes without TANGENT stay what they were before it was read.
  if (!scene.tangents.empty()) hash_vector(hash, scene.tangents);
  hash_ints(hash, {int32_t(scene.cull_back_faces)});
  for (const Material& m : scene.materials) {
    for (const TextureSlot* slot : {&m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture,
                                    &m.emissive_texture, &m.transmission_texture}) {
      const TextureSampling& s = slot->sampling;
      hash_ints(hash, {slot->tex_coord, int32_t(s.wrap_s), int32_t(s.wrap_t), int32_t(s.mag), int32_t(s.min),
                       int32_t(s.mipmaps), int32_t(s.between_levels)});
      for (const float x : slot->transform.m) hash_floats(hash, {x});
    }
    hash_ints(hash, {int32_t(m.unlit)});
    hash_floats(hash, {m.base_color[0], m.base_color[1], m.base_color[2], m.base_color[3], m.metallic,
                       m.roughness, m.normal_scale, m.emissive[0], m.emissive[1], m.emissive[2],
                       m.emissive_strength, m.alpha_cutoff, m.transmission, m.ior});
    hash_ints(hash, {m.base_color_texture.texture, m.metallic_roughness_texture.texture, m.normal_texture.texture,
                     m.emissive_texture.texture, m.transmission_texture.texture, int32_t(m.alpha_mode),
                     int32_t(m.double_sided)});
  }
  for (const PunctualLight& l : scene.lights) {
    hash_ints(hash, {int32_t(l.type)});
    hash_vec3(hash, l.position);
    hash_vec3(hash, l.direction);
    hash_vec3(hash, l.color);
    hash_floats(hash, {l.intensity, l.range, l.inner_cone_angle, l.outer_cone_angle});
  }
  for (const CameraPose& c : scene.cameras) {
    hash_vec3(hash, c.eye);
    hash_vec3(hash, c.target);
    hash_vec3(hash, c.up);
    hash_floats(hash, {c.vertical_fov_degrees});
  }
  for (const ImageRGBA& t : scene.textures) {
    hash_ints(hash, {t.width, t.height});
    hash_vector(hash, t.pixels);
  }
}

}  // namespace

bool is_gltf_path(const std::string& name_or_path) {
  return ends_with_ignoring_case(name_or_path, ".gltf") || ends_with_ignoring_case(name_or_path, ".glb");
}

std::string scene_hash(const std::string& name_or_path, const RenderScene& scene) {
  Sha256 hash;
  if (is_gltf_path(name_or_path)) {
    std::vector<char> bytes;
    if (!read_file(name_or_path, bytes)) throw SceneError(name_or_path + ": cannot read the file to hash it");
    hash.update(bytes.data(), bytes.size());
    if (ends_with_ignoring_case(name_or_path, ".gltf")) {
      const std::filesystem::path folder = std::filesystem::path(name_or_path).parent_path();
      std::vector<char> external;
      for (const std::string& uri : external_uris(bytes)) {
        if (read_file(folder / uri, external)) hash.update(external.data(), external.size());
      }
    }
  } else {
    hash_scene_content(hash, scene);
  }
  return "sha256:" + hash.finish_hex();
}

}  // namespace dacrt::output
