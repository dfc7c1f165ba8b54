#pragma once
// What a ray hit: the point, its normals and UV, and the material there after textures and normal mapping.
// Only the stages the scene analysis built are evaluated (textures, normal mapping, alpha).

#include <cstdint>
#include <vector>

#include "math/vec3.h"
#include "render/bsdf.h"
#include "render/texture_lookup.h"
#include "scene/render_scene.h"

namespace dacrt {

/// The optional parts of surface evaluation (from the effect analysis).
struct SurfaceFeatures {
  bool textures = false;
  bool normal_mapping = false;
};

struct SurfaceHit {
  Vec3f p;         ///< the hit point (plane intersection in double: exact to float rounding)
  Vec3f ng;        ///< unit geometric normal on the front side (counter-clockwise winding, glTF 3.7.2.1)
  Vec3f ns;        ///< unit shading normal (interpolated, normal-mapped), on ng's side
  float b1 = 0.f, b2 = 0.f;  ///< barycentric weights of the triangle's second and third vertex
  float u = 0.f, v = 0.f;    ///< TEXCOORD_0
  /// How b1 and b2 change from one pixel to the next (set_footprint, camera rays); all zero: no footprint,
  /// so textures are read at their finest level.
  float db1dx = 0.f, db2dx = 0.f, db1dy = 0.f, db2dy = 0.f;
  uint32_t triangle = 0;
  float scale = 0.f;  ///< triangle_scale(): what offset_ray_origin must clear to leave the triangle (ray_generation.h)
  const Material* material = nullptr;
};

/// Evaluates hits on one scene. The scene must have passed validate_render_scene().
class SurfaceShader {
 public:
  /// Builds the mip levels of the textures that a sampler minifies with mipmaps (with features.textures or
  /// normal_mapping), once, before any thread samples them.
  SurfaceShader(const RenderScene& scene, const SurfaceFeatures& features);

  /// The hit of the ray (o, d) at distance t on `triangle`. With `shading_normals` false, ns is left = ng and
  /// no normal map is read (for alpha tests and light sampling).
  SurfaceHit hit(uint32_t triangle, const Vec3f& o, const Vec3f& d, float t, bool shading_normals = true) const;
  /// A point given by barycentric weights (light sampling); ns = ng.
  SurfaceHit point(uint32_t triangle, float b1, float b2) const;

  /// The texture footprint of a camera ray (pbrt-v4's ray differentials, SurfaceInteraction::ComputeDifferentials):
  /// the rays from `origin` along `dx` and `dy` (the directions through the next pixel to the right and below)
  /// meet the hit's plane at two points, whose offsets from h.p give db1/dx, db2/dx, db1/dy and db2/dy by least
  /// squares on the triangle's edges. Secondary rays carry no footprint (finest level).
  void set_footprint(SurfaceHit& h, const Vec3f& origin, const Vec3f& dx, const Vec3f& dy) const;

  /// A material texture at the hit: its UV set (TEXCOORD_n) interpolated, KHR_texture_transform applied, and
  /// its sampler (wrap, filters, mip level from the hit's footprint).
  Rgba lookup(const TextureSlot& slot, const SurfaceHit& hit) const;
  /// COLOR_0 at the hit (RGBA), (1, 1, 1, 1) where the scene has none.
  Rgba vertex_color(const SurfaceHit& hit) const;
  /// Whether the hit is on the back of a face that glTF's back-face culling hides ("doubleSided": false, in
  /// a scene with cull_back_faces), for a ray travelling along d. Transmissive materials are never culled:
  /// their back faces are where refracted light leaves the volume.
  bool culled(const SurfaceHit& hit, const Vec3f& d) const;
  /// Whether rays may pass through hits on this triangle (cut-outs or culled back faces): the tracers' hits
  /// there must go through the continuation rays.
  bool may_pass_through(uint32_t triangle) const;

  /// KHR_materials_unlit: the colour the surface shows, base colour x texture x vertex colour, in [0, 1].
  Vec3f unlit_color(const SurfaceHit& hit) const;

  /// glTF alpha coverage: baseColorFactor.a times the base colour texture's alpha and COLOR_0's alpha.
  float alpha(const SurfaceHit& hit) const;
  /// Whether the hit is cut away: MASK below alphaCutoff; BLEND stochastically, kept with probability alpha
  /// (u uniform in [0, 1)). OPAQUE never.
  bool cut_out(const SurfaceHit& hit, float u) const;

  BsdfParams bsdf_params(const SurfaceHit& hit) const;
  /// Emitted radiance (emissive factor x strength x texture), for whichever side the caller sees.
  Vec3f emission(const SurfaceHit& hit) const;

  const RenderScene& scene() const { return scene_; }
  const SurfaceFeatures& features() const { return features_; }

 private:
  void interpolate_uv(SurfaceHit& hit) const;
  /// The lookup's UV and its pixel derivatives in the slot's set, before the transform.
  void slot_uv(const TextureSlot& slot, const SurfaceHit& hit, float& u, float& v, UvDerivatives& d) const;
  Vec3f interpolated_normal(const SurfaceHit& hit) const;
  Vec3f normal_mapped(const SurfaceHit& hit, const Vec3f& n) const;
  /// The tangent t and bitangent b around unit n at the hit: from the file's TANGENT, or from the UVs' dp/du
  /// and dp/dv. False when there is none (no TANGENT; UVs without area).
  bool file_tangent_frame(const SurfaceHit& hit, const Vec3f& n, Vec3f& t, Vec3f& b) const;
  bool uv_tangent_frame(const SurfaceHit& hit, const Vec3f& n, const std::vector<float>& uvs, Vec3f& t,
                        Vec3f& b) const;

  const RenderScene& scene_;
  SurfaceFeatures features_;
  std::vector<MipPyramid> pyramids_;  ///< per scene texture (with textures or normal mapping)
  std::vector<uint8_t> pass_through_; ///< per material: may_pass_through
};

/// Refuses a scene the renderer cannot shade: an invalid mesh (validate_mesh: indices out of range, non-finite
/// positions), no triangles, per-vertex arrays of the wrong length, a triangle without a valid material,
/// texture references out of range (or a negative texCoord, or a non-finite UV transform), extra UV sets or
/// COLOR_0 of the wrong length, empty or non-finite textures, non-finite factors, non-positive IOR,
/// non-finite lights. Throws SceneError naming the scene's source and the element at fault.
void validate_render_scene(const RenderScene& scene);

}  // namespace dacrt
