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
#include "scene/uv_transform.h"

namespace dacrt {

/// glTF 2.0 sampler wrap modes ("Samplers", wrapS / wrapT), with OpenGL's meaning: REPEAT takes the texel
/// index modulo the size, CLAMP_TO_EDGE clamps it to the border texel, MIRRORED_REPEAT repeats every second
/// copy mirrored.
enum class TextureWrap { repeat, clamp_to_edge, mirrored_repeat };
/// Filtering within one image level (glTF NEAREST / LINEAR).
enum class TextureFilter { nearest, linear };

/// A glTF sampler as the renderer applies it. Undefined filters are implementation-defined in glTF; as the
/// Khronos sample viewer does, they mean LINEAR magnification and LINEAR_MIPMAP_LINEAR (trilinear) minification.
struct TextureSampling {
  TextureWrap wrap_s = TextureWrap::repeat;
  TextureWrap wrap_t = TextureWrap::repeat;
  TextureFilter mag = TextureFilter::linear;
  TextureFilter min = TextureFilter::linear;  ///< within the chosen mip level(s)
  bool mipmaps = true;                        ///< minFilter is one of the *_MIPMAP_* modes
  TextureFilter between_levels = TextureFilter::linear;  ///< *_MIPMAP_LINEAR blends two levels, *_MIPMAP_NEAREST picks one
};

/// A texture reference of a material (a glTF textureInfo): an index into RenderScene::textures, the UV set it
/// reads (TEXCOORD_n, after KHR_texture_transform's texCoord override), its sampler and its UV transform.
struct TextureSlot {
  int texture = -1;  ///< -1: none
  int tex_coord = 0;
  TextureSampling sampling;
  UvTransform transform;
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
  /// glTF's doubleSided: a single-sided face emits only from its front and, where the scene's
  /// cull_back_faces is set (glTF files), is invisible from behind.
  bool double_sided = false;
  bool unlit = false;  ///< KHR_materials_unlit: shows its base colour (times vertex colour), lit by nothing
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
  std::vector<std::vector<float>> extra_uvs;  ///< extra_uvs[k]: TEXCOORD_(k+1), 2 per vertex, 0 when absent
  std::vector<float> colors;          ///< COLOR_0, 4 per vertex (RGBA, alpha 1 for VEC3), 1 when absent; empty: none
  std::vector<float> tangents;        ///< TANGENT, 4 per vertex: unit xyz, w = +-1 the bitangent's handedness;
                                      ///< all 0 where absent (normal maps then use the UVs' frame); empty: none
  std::vector<uint32_t> triangle_material;  ///< per triangle, into materials
  std::vector<Material> materials;    ///< never empty: a default grey material when the file has none
  std::vector<ImageRGBA> textures;    ///< decoded, see Material for colour spaces
  std::vector<PunctualLight> lights;
  std::vector<CameraPose> cameras;    ///< perspective cameras of the file, in node order
  std::vector<std::string> warnings;  ///< e.g. a missing texture file (the factor is used instead)
  /// Single-sided, non-transmissive materials are invisible from behind, to every ray (glTF 2.0 "Double
  /// Sided": back-face culling). Set by the glTF loader, whose winding is a contract; builtin and hand-built
  /// scenes have no winding convention and keep every face visible.
  bool cull_back_faces = false;

  const Material& material_of(size_t triangle) const { return materials[triangle_material[triangle]]; }
  /// Whether cull_back_faces hides the back of this material's faces: single-sided and not transmissive
  /// (a transmissive material's back faces are where refracted light leaves its volume, so they stay).
  bool culls_back_of(const Material& m) const {
    return cull_back_faces && !m.double_sided && m.transmission == 0.f && !m.transmission_texture.present();
  }
  /// TEXCOORD_n, or nullptr when no vertex has it (or it is empty).
  const std::vector<float>* uv_set(int n) const {
    const std::vector<float>* set = n == 0 ? &uvs : (n > 0 && size_t(n) <= extra_uvs.size() ? &extra_uvs[size_t(n) - 1] : nullptr);
    return set && !set->empty() ? set : nullptr;
  }
};

}  // namespace dacrt
