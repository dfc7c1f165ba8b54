#pragma once
// What a ray hit: the point, its normals and UV, and the material there after textures and normal mapping.
// Only the stages the scene analysis built are evaluated (textures, normal mapping, alpha).

#include <cstdint>

#include "math/vec3.h"
#include "render/bsdf.h"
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
  uint32_t triangle = 0;
  float scale = 0.f;  ///< triangle_scale(): what offset_ray_origin must clear to leave the triangle (ray_generation.h)
  const Material* material = nullptr;
};

/// Evaluates hits on one scene. The scene must have passed validate_render_scene().
class SurfaceShader {
 public:
  SurfaceShader(const RenderScene& scene, const SurfaceFeatures& features) : scene_(scene), features_(features) {}

  /// The hit of the ray (o, d) at distance t on `triangle`. With `shading_normals` false, ns is left = ng and
  /// no normal map is read (for alpha tests and light sampling).
  SurfaceHit hit(uint32_t triangle, const Vec3f& o, const Vec3f& d, float t, bool shading_normals = true) const;
  /// A point given by barycentric weights (light sampling); ns = ng.
  SurfaceHit point(uint32_t triangle, float b1, float b2) const;

  /// glTF alpha coverage: baseColorFactor.a times the base colour texture's alpha.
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
  Vec3f interpolated_normal(const SurfaceHit& hit) const;
  Vec3f normal_mapped(const SurfaceHit& hit, const Vec3f& n) const;

  const RenderScene& scene_;
  SurfaceFeatures features_;
};

/// Refuses a scene the renderer cannot shade: an invalid mesh (validate_mesh: indices out of range, non-finite
/// positions), no triangles, per-vertex arrays of the wrong length, a triangle without a valid material,
/// texture references out of range, empty or non-finite textures, non-finite factors, non-positive IOR,
/// non-finite lights. Throws SceneError naming the scene's source and the element at fault.
void validate_render_scene(const RenderScene& scene);

}  // namespace dacrt
