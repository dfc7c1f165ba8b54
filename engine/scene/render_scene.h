#pragma once
// Everything the renderer needs of a scene beyond geometry: shading normals, UVs, glTF 2.0 materials (core
// pbrMetallicRoughness plus KHR_materials_emissive_strength, KHR_materials_transmission, KHR_materials_ior),
// decoded textures, KHR_lights_punctual lights and perspective cameras. All in world space.

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.h"
#include "scene/camera_pose.h"
#include "scene/triangle_mesh.h"

namespace dacrt {

/// A texture reference of a material: an index into RenderScene::textures and the UV set (only 0 is loaded).
struct TextureSlot {
  int texture = -1;  ///< -1: none
  bool present() const { return texture >= 0; }
};

enum class AlphaMode { opaque, mask, blend };

/// glTF 2.0 material, factors with the spec's defaults. Colour textures (base colour, emissive) are stored
/// already converted from sRGB to linear; data textures (metallic-roughness, normal, transmission) as they are.
struct Material {
  std::string name;
  float base_color[4] = {1.f, 1.f, 1.f, 1.f};
  TextureSlot base_color_texture;
  float metallic = 1.f;
  float roughness = 1.f;
  TextureSlot metallic_roughness_texture;  ///< roughness in G, metallic in B (glTF spec)
  TextureSlot normal_texture;
  float normal_scale = 1.f;
  float emissive[3] = {0.f, 0.f, 0.f};
  TextureSlot emissive_texture;
  float emissive_strength = 1.f;  ///< KHR_materials_emissive_strength
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
  float transmission = 0.f;  ///< KHR_materials_transmission
  TextureSlot transmission_texture;  ///< in R
  float ior = 1.5f;  ///< KHR_materials_ior

  bool is_emissive() const {
    return (emissive[0] > 0.f || emissive[1] > 0.f || emissive[2] > 0.f) && emissive_strength > 0.f;
  }
};

/// KHR_lights_punctual. Intensity in candela (point, spot) or lux (directional), as the extension defines.
struct PunctualLight {
  enum class Type { point, spot, directional };
  Type type = Type::point;
  std::string name;
  Vec3f position;                 ///< world space (point, spot)
  Vec3f direction{0.f, 0.f, -1.f};  ///< world space, the direction the light travels (spot, directional)
  Vec3f color{1.f, 1.f, 1.f};
  float intensity = 1.f;
  float range = 0.f;              ///< 0: infinite
  float inner_cone_angle = 0.f;   ///< radians (spot)
  float outer_cone_angle = 0.7853982f;
};

struct RenderScene {
  std::string name;
  std::string source;                 ///< the file it came from, or "builtin:..."
  TriangleMesh mesh;                  ///< world space, what every tracer gets
  std::vector<Vec3f> normals;         ///< per vertex of mesh.positions, unit length; zero: flat-shaded vertex
  std::vector<float> uvs;             ///< 2 per vertex (TEXCOORD_0), 0 when absent
  std::vector<uint32_t> triangle_material;  ///< per triangle, into materials
  std::vector<Material> materials;    ///< never empty: a default grey material when the file has none
  std::vector<ImageRGBA> textures;    ///< decoded, see Material for colour spaces
  std::vector<PunctualLight> lights;
  std::vector<CameraPose> cameras;    ///< perspective cameras of the file, in node order
  std::vector<std::string> warnings;  ///< e.g. a missing texture file (the factor is used instead)

  const Material& material_of(size_t triangle) const { return materials[triangle_material[triangle]]; }
};

}  // namespace dacrt
