#include "scene/gltf_materials.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "scene/gltf_scene_graph.h"

namespace dacrt::gltf {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

/// Reads one material's values, warning under the material's name about each one it has to repair.
class MaterialReader {
 public:
  MaterialReader(const tinygltf::Material& material, size_t index, TextureTable& textures, const std::string& source,
                 std::vector<std::string>& warnings)
      : material_(material), textures_(textures), source_(source), warnings_(warnings),
        what_(describe("material", index, material.name)) {}

  /// `value` clamped to [lo, hi]; `fallback` when it is not finite.
  float factor(double value, float lo, float hi, float fallback, const char* property) {
    if (!std::isfinite(value)) {
      warn(std::string(property) + " is not finite; " + number(fallback) + " is used");
      return fallback;
    }
    if (value < lo || value > hi) {
      const float clamped = value < lo ? lo : hi;
      warn(std::string(property) + " " + number(value) + " is outside [" + number(lo) + ", " + number(hi) +
           "]; " + number(clamped) + " is used");
      return clamped;
    }
    return float(value);
  }

  /// A glTF number array of `count` factors into `out` (which holds the defaults), each clamped to [lo, hi].
  void factors(const std::vector<double>& values, size_t count, float lo, float hi, float* out, const char* property) {
    if (values.empty()) return;
    if (values.size() != count) {
      warn(std::string(property) + " has " + std::to_string(values.size()) + " numbers, not " +
           std::to_string(count) + "; the default is used");
      return;
    }
    for (size_t i = 0; i < count; ++i) out[i] = factor(values[i], lo, hi, out[i], property);
  }

  /// Member `key` of an extension object, clamped to [lo, hi]; `fallback` when absent or not a number.
  float extension_factor(const tinygltf::Value& extension, const char* key, float lo, float hi, float fallback,
                         const char* property) {
    if (!extension.IsObject() || !extension.Has(key)) return fallback;
    const tinygltf::Value& value = extension.Get(key);
    if (!value.IsNumber()) {
      warn(std::string(property) + " is not a number; " + number(fallback) + " is used");
      return fallback;
    }
    return factor(value.GetNumberAsDouble(), lo, hi, fallback, property);
  }

  TextureSlot texture(int index, int tex_coord, const tinygltf::ExtensionMap& extensions, TexelEncoding encoding,
                      const char* property) {
    if (index < 0) return {};
    static const tinygltf::Value none;
    const auto transform = extensions.find("KHR_texture_transform");
    return textures_.request(index, tex_coord, transform == extensions.end() ? none : transform->second, encoding,
                             what_ + " " + property);
  }

  /// A textureInfo inside an extension object (tinygltf leaves those as plain JSON values).
  TextureSlot extension_texture(const tinygltf::Value& extension, const char* key, TexelEncoding encoding,
                                const char* property) {
    if (!extension.IsObject() || !extension.Has(key)) return {};
    const tinygltf::Value& info = extension.Get(key);
    if (!info.IsObject() || !info.Has("index") || !info.Get("index").IsInt()) {
      warn(std::string(property) + " has no integer \"index\"; the factor is used instead");
      return {};
    }
    const int tex_coord = info.Has("texCoord") && info.Get("texCoord").IsInt() ? info.Get("texCoord").Get<int>() : 0;
    static const tinygltf::Value none;
    const bool transform = info.Has("extensions") && info.Get("extensions").Has("KHR_texture_transform");
    return textures_.request(info.Get("index").Get<int>(), tex_coord,
                             transform ? info.Get("extensions").Get("KHR_texture_transform") : none, encoding,
                             what_ + " " + property);
  }

  const tinygltf::Value& extension(const char* name) const {
    static const tinygltf::Value none;
    const auto found = material_.extensions.find(name);
    return found == material_.extensions.end() ? none : found->second;
  }

  void warn(const std::string& problem) { warnings_.push_back(source_ + ": " + what_ + ": " + problem); }

 private:
  static std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

  const tinygltf::Material& material_;
  TextureTable& textures_;
  const std::string& source_;
  std::vector<std::string>& warnings_;
  const std::string what_;
};

bool material_has(const tinygltf::Material& material, const char* extension) {
  return material.extensions.find(extension) != material.extensions.end();
}

}  // namespace

Material read_material(const tinygltf::Model& model, size_t index, TextureTable& textures, const std::string& source,
                       std::vector<std::string>& warnings) {
  const tinygltf::Material& in = model.materials[index];
  const tinygltf::PbrMetallicRoughness& pbr = in.pbrMetallicRoughness;
  MaterialReader r(in, index, textures, source, warnings);
  Material m;
  m.name = in.name;

  // Core glTF 2.0 ("Materials"): factors in [0, 1], textures multiply them.
  r.factors(pbr.baseColorFactor, 4, 0.f, 1.f, m.base_color, "baseColorFactor");
  m.base_color_texture = r.texture(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                   pbr.baseColorTexture.extensions, TexelEncoding::srgb, "baseColorTexture");
  m.metallic = r.factor(pbr.metallicFactor, 0.f, 1.f, 1.f, "metallicFactor");
  m.roughness = r.factor(pbr.roughnessFactor, 0.f, 1.f, 1.f, "roughnessFactor");
  m.metallic_roughness_texture =
      r.texture(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                pbr.metallicRoughnessTexture.extensions, TexelEncoding::linear, "metallicRoughnessTexture");
  m.normal_texture = r.texture(in.normalTexture.index, in.normalTexture.texCoord, in.normalTexture.extensions,
                               TexelEncoding::linear, "normalTexture");
  // Any finite scale is meaningful (negative flips the bumps), so only non-finite values are repaired.
  m.normal_scale = r.factor(in.normalTexture.scale, -kInfinity, kInfinity, 1.f, "normalTexture.scale");
  // The specification bounds emissiveFactor by 1 (KHR_materials_emissive_strength goes beyond), but exporters
  // that write more mean more light, so only negative values are repaired.
  r.factors(in.emissiveFactor, 3, 0.f, kInfinity, m.emissive, "emissiveFactor");
  m.emissive_texture = r.texture(in.emissiveTexture.index, in.emissiveTexture.texCoord, in.emissiveTexture.extensions,
                                 TexelEncoding::srgb, "emissiveTexture");

  if (in.alphaMode == "MASK") {
    m.alpha_mode = AlphaMode::mask;
  } else if (in.alphaMode == "BLEND") {
    m.alpha_mode = AlphaMode::blend;
  } else if (in.alphaMode != "OPAQUE" && !in.alphaMode.empty()) {
    r.warn("alphaMode '" + in.alphaMode + "' is not OPAQUE, MASK or BLEND; OPAQUE is used");
  }
  m.alpha_cutoff = r.factor(in.alphaCutoff, 0.f, kInfinity, 0.5f, "alphaCutoff");
  m.double_sided = in.doubleSided;

  // KHR_materials_emissive_strength: a multiplier >= 0 on the emissive factor, for emission above 1.
  m.emissive_strength = r.extension_factor(r.extension("KHR_materials_emissive_strength"), "emissiveStrength", 0.f,
                                           kInfinity, 1.f, "KHR_materials_emissive_strength.emissiveStrength");
  // KHR_materials_transmission: the fraction of light transmitted through the surface, in [0, 1], times the
  // texture's R channel.
  const tinygltf::Value& transmission = r.extension("KHR_materials_transmission");
  m.transmission = r.extension_factor(transmission, "transmissionFactor", 0.f, 1.f, 0.f,
                                      "KHR_materials_transmission.transmissionFactor");
  m.transmission_texture = r.extension_texture(transmission, "transmissionTexture", TexelEncoding::linear,
                                               "KHR_materials_transmission.transmissionTexture");
  // KHR_materials_ior: an index of refraction >= 1 (1.5 without the extension).
  m.ior = r.extension_factor(r.extension("KHR_materials_ior"), "ior", 1.f, kInfinity, 1.5f, "KHR_materials_ior.ior");
  // KHR_materials_unlit: "the material should be rendered with its base colour (and vertex colour) only";
  // the extension object has no properties.
  m.unlit = material_has(in, "KHR_materials_unlit");
  return m;
}

}  // namespace dacrt::gltf
