#include "render/surface.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/sampling.h"
#include "render/texture_sampler.h"
#include "rays/ray_generation.h"

namespace dacrt {
namespace {

struct DVec {
  double x, y, z;
};
DVec to_d(const Vec3f& v) { return {v.x, v.y, v.z}; }
DVec sub(const DVec& a, const DVec& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double ddot(const DVec& a, const DVec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
DVec dcross(const DVec& a, const DVec& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

/// glTF factors and texture values live in [0, 1] (spec 5.19); out-of-range or NaN products are held there
/// so that no material can add energy. NaN maps to 0.
float clamp01(float x) { return x > 0.f ? (x < 1.f ? x : 1.f) : 0.f; }

bool nonzero_finite(const Vec3f& n) { return is_finite(n) && dot(n, n) > 0.f; }

}  // namespace

namespace {

/// Whether any slot of the materials reads the texture with mipmaps (the only users of coarser levels).
std::vector<uint8_t> textures_with_mipmaps(const RenderScene& scene) {
  std::vector<uint8_t> mipmapped(scene.textures.size(), 0);
  for (const Material& m : scene.materials) {
    for (const TextureSlot* slot : {&m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture,
                                    &m.emissive_texture, &m.transmission_texture}) {
      if (slot->present() && slot->sampling.mipmaps) mipmapped[size_t(slot->texture)] = 1;
    }
  }
  return mipmapped;
}

}  // namespace

SurfaceShader::SurfaceShader(const RenderScene& scene, const SurfaceFeatures& features)
    : scene_(scene), features_(features) {
  if (features_.textures || features_.normal_mapping) {
    const std::vector<uint8_t> mipmapped = textures_with_mipmaps(scene);
    pyramids_.reserve(scene.textures.size());
    for (size_t i = 0; i < scene.textures.size(); ++i) pyramids_.emplace_back(scene.textures[i], mipmapped[i] != 0);
  }
  pass_through_.reserve(scene.materials.size());
  for (const Material& m : scene.materials) {
    pass_through_.push_back(m.alpha_mode != AlphaMode::opaque || scene.culls_back_of(m));
  }
}

bool SurfaceShader::may_pass_through(uint32_t triangle) const {
  return pass_through_[scene_.triangle_material[triangle]] != 0;
}

bool SurfaceShader::culled(const SurfaceHit& h, const Vec3f& d) const {
  return scene_.culls_back_of(*h.material) && dot(d, h.ng) > 0.f;
}

void SurfaceShader::set_footprint(SurfaceHit& h, const Vec3f& origin, const Vec3f& dx, const Vec3f& dy) const {
  const TriangleMesh& mesh = scene_.mesh;
  const Vec3f a = mesh.vertex(h.triangle, 0);
  const Vec3f e1 = mesh.vertex(h.triangle, 1) - a, e2 = mesh.vertex(h.triangle, 2) - a;
  const float d00 = dot(e1, e1), d01 = dot(e1, e2), d11 = dot(e2, e2);
  const float det = d00 * d11 - d01 * d01;
  if (!(det > 0.f) || !std::isfinite(det)) return;
  const float plane = dot(h.ng, h.p - origin);
  auto barycentric_step = [&](const Vec3f& dir, float& db1, float& db2) {
    const float denom = dot(h.ng, dir);
    if (!(std::fabs(denom) > 0.f)) return false;
    const float t = plane / denom;
    const Vec3f dp = origin + dir * t - h.p;
    const float r1 = dot(dp, e1), r2 = dot(dp, e2);
    db1 = (d11 * r1 - d01 * r2) / det;
    db2 = (d00 * r2 - d01 * r1) / det;
    return std::isfinite(db1) && std::isfinite(db2);
  };
  float b1x, b2x, b1y, b2y;
  if (barycentric_step(dx, b1x, b2x) && barycentric_step(dy, b1y, b2y)) {
    h.db1dx = b1x;
    h.db2dx = b2x;
    h.db1dy = b1y;
    h.db2dy = b2y;
  }
}

void SurfaceShader::slot_uv(const TextureSlot& slot, const SurfaceHit& h, float& u, float& v,
                            UvDerivatives& d) const {
  const std::vector<float>* set = scene_.uv_set(slot.tex_coord);
  u = v = 0.f;
  d = {};
  if (set == nullptr) return;
  const uint32_t* idx = &scene_.mesh.indices[3 * size_t(h.triangle)];
  const float* uv = set->data();
  const float u0 = uv[2 * idx[0]], v0 = uv[2 * idx[0] + 1];
  const float du1 = uv[2 * idx[1]] - u0, dv1 = uv[2 * idx[1] + 1] - v0;
  const float du2 = uv[2 * idx[2]] - u0, dv2 = uv[2 * idx[2] + 1] - v0;
  u = u0 + h.b1 * du1 + h.b2 * du2;
  v = v0 + h.b1 * dv1 + h.b2 * dv2;
  d = {du1 * h.db1dx + du2 * h.db2dx, dv1 * h.db1dx + dv2 * h.db2dx, du1 * h.db1dy + du2 * h.db2dy,
       dv1 * h.db1dy + dv2 * h.db2dy};
}

Rgba SurfaceShader::lookup(const TextureSlot& slot, const SurfaceHit& h) const {
  float u, v;
  UvDerivatives d;
  slot_uv(slot, h, u, v, d);
  if (!slot.transform.is_identity()) {
    slot.transform.apply(u, v);
    slot.transform.apply_to_difference(d.dudx, d.dvdx);
    slot.transform.apply_to_difference(d.dudy, d.dvdy);
  }
  return sample_texture(pyramids_[size_t(slot.texture)], slot.sampling, u, v, d);
}

Rgba SurfaceShader::vertex_color(const SurfaceHit& h) const {
  if (scene_.colors.empty()) return {1.f, 1.f, 1.f, 1.f};
  const uint32_t* idx = &scene_.mesh.indices[3 * size_t(h.triangle)];
  const float b0 = 1.f - h.b1 - h.b2;
  const float* c = scene_.colors.data();
  Rgba out;
  for (size_t k = 0; k < 4; ++k) {
    out[k] = b0 * c[4 * idx[0] + k] + h.b1 * c[4 * idx[1] + k] + h.b2 * c[4 * idx[2] + k];
  }
  return out;
}

Vec3f SurfaceShader::unlit_color(const SurfaceHit& h) const {
  const Material& m = *h.material;
  Vec3f base{m.base_color[0], m.base_color[1], m.base_color[2]};
  if (features_.textures && m.base_color_texture.present()) {
    const Rgba t = lookup(m.base_color_texture, h);
    base = hadamard(base, {t[0], t[1], t[2]});
  }
  const Rgba c = vertex_color(h);
  base = hadamard(base, {c[0], c[1], c[2]});
  return {clamp01(base.x), clamp01(base.y), clamp01(base.z)};
}

void SurfaceShader::interpolate_uv(SurfaceHit& h) const {
  if (scene_.uvs.empty()) return;
  const uint32_t* idx = &scene_.mesh.indices[3 * size_t(h.triangle)];
  const float b0 = 1.f - h.b1 - h.b2;
  const float* uv = scene_.uvs.data();
  h.u = b0 * uv[2 * idx[0]] + h.b1 * uv[2 * idx[1]] + h.b2 * uv[2 * idx[2]];
  h.v = b0 * uv[2 * idx[0] + 1] + h.b1 * uv[2 * idx[1] + 1] + h.b2 * uv[2 * idx[2] + 1];
}

SurfaceHit SurfaceShader::point(uint32_t triangle, float b1, float b2) const {
  const TriangleMesh& mesh = scene_.mesh;
  SurfaceHit h;
  h.triangle = triangle;
  h.scale = triangle_scale(mesh, triangle);
  h.material = &scene_.material_of(triangle);
  const Vec3f a = mesh.vertex(triangle, 0), b = mesh.vertex(triangle, 1), c = mesh.vertex(triangle, 2);
  h.p = a * (1.f - b1 - b2) + b * b1 + c * b2;
  h.ng = geometric_normal(mesh, triangle);
  h.ns = h.ng;
  h.b1 = b1;
  h.b2 = b2;
  interpolate_uv(h);
  return h;
}

SurfaceHit SurfaceShader::hit(uint32_t triangle, const Vec3f& o, const Vec3f& d, float t, bool shading_normals) const {
  const TriangleMesh& mesh = scene_.mesh;
  const DVec a = to_d(mesh.vertex(triangle, 0)), b = to_d(mesh.vertex(triangle, 1)), c = to_d(mesh.vertex(triangle, 2));
  const DVec e1 = sub(b, a), e2 = sub(c, a);
  const DVec n = dcross(e1, e2);
  const DVec od = to_d(o), dd = to_d(d);
  // The point on the triangle's plane, in double: o + t d in float errs by ulp(|o| + t|d|), more than the
  // origin offset of the next ray when the camera is far from a small-coordinate hit.
  const double denom = ddot(n, dd);
  const double tp = ddot(n, sub(a, od)) / denom;
  DVec p;
  if (denom != 0.0 && std::isfinite(tp)) {
    p = {od.x + tp * dd.x, od.y + tp * dd.y, od.z + tp * dd.z};
  } else {
    p = {od.x + double(t) * dd.x, od.y + double(t) * dd.y, od.z + double(t) * dd.z};
  }
  // Barycentrics by projected areas, in double (Ericson, Real-Time Collision Detection, 3.4).
  const DVec ep = sub(p, a);
  const double d00 = ddot(e1, e1), d01 = ddot(e1, e2), d11 = ddot(e2, e2);
  const double d20 = ddot(ep, e1), d21 = ddot(ep, e2);
  const double det = d00 * d11 - d01 * d01;
  double b1 = 1.0 / 3.0, b2 = 1.0 / 3.0;
  if (det > 0.0 && std::isfinite(det)) {
    const double inv_det = 1.0 / det;
    b1 = std::clamp((d11 * d20 - d01 * d21) * inv_det, 0.0, 1.0);
    b2 = std::clamp((d00 * d21 - d01 * d20) * inv_det, 0.0, 1.0 - b1);
  }
  SurfaceHit h;
  h.triangle = triangle;
  h.scale = triangle_scale(mesh, triangle);
  h.material = &scene_.material_of(triangle);
  h.p = {float(p.x), float(p.y), float(p.z)};
  h.b1 = float(b1);
  h.b2 = float(b2);
  // The same normal as geometric_normal(), from the cross product already at hand.
  const double len = std::sqrt(ddot(n, n));
  if (len > 0.0 && std::isfinite(len)) {
    const double inv_len = 1.0 / len;
    h.ng = {float(n.x * inv_len), float(n.y * inv_len), float(n.z * inv_len)};
  } else {
    h.ng = -normalize(d);  // tracers never report degenerate triangles; stay finite if one does
  }
  interpolate_uv(h);
  h.ns = h.ng;
  if (shading_normals) {
    Vec3f ns = interpolated_normal(h);
    if (features_.normal_mapping && h.material->normal_texture.present()) ns = normal_mapped(h, ns);
    h.ns = ns;
  }
  return h;
}

Vec3f SurfaceShader::interpolated_normal(const SurfaceHit& h) const {
  if (scene_.normals.empty()) return h.ng;
  const uint32_t* idx = &scene_.mesh.indices[3 * size_t(h.triangle)];
  const float b0 = 1.f - h.b1 - h.b2;
  const Vec3f n = scene_.normals[idx[0]] * b0 + scene_.normals[idx[1]] * h.b1 + scene_.normals[idx[2]] * h.b2;
  const float len2 = dot(n, n);
  if (!(len2 > 0.f) || !std::isfinite(len2)) return h.ng;  // zero, NaN or Inf vertex normals
  Vec3f ns = n * (1.f / std::sqrt(len2));
  // Vertex normals on the back of the winding (mirrored exports) are turned to the front, so that one side
  // test (against ng) decides what is inside for every normal.
  if (dot(ns, h.ng) < 0.f) ns = -ns;
  return ns;
}

bool SurfaceShader::file_tangent_frame(const SurfaceHit& h, const Vec3f& n, Vec3f& t, Vec3f& b) const {
  if (scene_.tangents.empty()) return false;
  const uint32_t* idx = &scene_.mesh.indices[3 * size_t(h.triangle)];
  const float* t0 = &scene_.tangents[4 * size_t(idx[0])];
  const float* t1 = &scene_.tangents[4 * size_t(idx[1])];
  const float* t2 = &scene_.tangents[4 * size_t(idx[2])];
  if (t0[3] == 0.f || t1[3] == 0.f || t2[3] == 0.f) return false;  // a corner without a usable TANGENT
  const float b0 = 1.f - h.b1 - h.b2;
  const Vec3f interpolated = Vec3f{t0[0], t0[1], t0[2]} * b0 + Vec3f{t1[0], t1[1], t1[2]} * h.b1 +
                             Vec3f{t2[0], t2[1], t2[2]} * h.b2;
  // Gram-Schmidt against the shading normal, as MikkTSpace-baked maps expect.
  t = interpolated - n * dot(n, interpolated);
  if (!nonzero_finite(t)) return false;
  t = normalize(t);
  // glTF 2.0 "Meshes", TANGENT: "bitangent vectors MUST be computed by taking the cross product of the normal
  // and tangent XYZ vectors and multiplying it against the W component". The corners share one w in any
  // sane export; the first corner's decides.
  b = cross(n, t) * (t0[3] < 0.f ? -1.f : 1.f);
  return true;
}

bool SurfaceShader::uv_tangent_frame(const SurfaceHit& h, const Vec3f& n, const std::vector<float>& uvs, Vec3f& t,
                                     Vec3f& b) const {
  const TriangleMesh& mesh = scene_.mesh;
  const uint32_t* idx = &mesh.indices[3 * size_t(h.triangle)];
  const Vec3f dp1 = mesh.positions[idx[1]] - mesh.positions[idx[0]];
  const Vec3f dp2 = mesh.positions[idx[2]] - mesh.positions[idx[0]];
  const float du1 = uvs[2 * idx[1]] - uvs[2 * idx[0]];
  const float dv1 = uvs[2 * idx[1] + 1] - uvs[2 * idx[0] + 1];
  const float du2 = uvs[2 * idx[2]] - uvs[2 * idx[0]];
  const float dv2 = uvs[2 * idx[2] + 1] - uvs[2 * idx[0] + 1];
  const float det = du1 * dv2 - du2 * dv1;
  if (!(std::fabs(det) > 0.f)) return false;  // UVs without area: no tangent frame
  // The tangent is dp/du and the bitangent the image's "up", -dp/dv: glTF's v axis points down the image
  // while normal maps store +Y up (glTF 2.0, 3.9.3; the tangent frame MikkTSpace gives after the V flip).
  const Vec3f dpdu = (dp1 * dv2 - dp2 * dv1) * (1.f / det);
  const Vec3f dpdv = (dp2 * du1 - dp1 * du2) * (1.f / det);
  t = dpdu - n * dot(n, dpdu);
  if (!nonzero_finite(t)) return false;
  t = normalize(t);
  b = cross(n, t);
  if (dot(b, dpdv) > 0.f) b = -b;  // mirrored UVs
  return true;
}

Vec3f SurfaceShader::normal_mapped(const SurfaceHit& h, const Vec3f& n) const {
  const Material& m = *h.material;
  // The tangent frame is the file's TANGENT where it has one (glTF 2.0: "When tangents are not specified,
  // client implementations SHOULD calculate tangents"), else the frame of the UV set the normal texture reads
  // (its transform's rotation is not applied to the frame).
  const std::vector<float>* set = scene_.uv_set(m.normal_texture.tex_coord);
  if (set == nullptr) return n;
  Vec3f t, b;
  if (!file_tangent_frame(h, n, t, b) && !uv_tangent_frame(h, n, *set, t, b)) return n;
  const Rgba tex = lookup(m.normal_texture, h);
  const float x = (2.f * tex[0] - 1.f) * m.normal_scale;
  const float y = (2.f * tex[1] - 1.f) * m.normal_scale;
  const float z = 2.f * tex[2] - 1.f;
  const Vec3f mapped = t * x + b * y + n * z;
  if (!nonzero_finite(mapped)) return n;
  const Vec3f out = normalize(mapped);
  return nonzero_finite(out) ? out : n;
}

float SurfaceShader::alpha(const SurfaceHit& h) const {
  const Material& m = *h.material;
  float a = m.base_color[3] * vertex_color(h)[3];
  if (features_.textures && m.base_color_texture.present()) a *= lookup(m.base_color_texture, h)[3];
  return clamp01(a);
}

bool SurfaceShader::cut_out(const SurfaceHit& h, float u) const {
  const Material& m = *h.material;
  switch (m.alpha_mode) {
    case AlphaMode::opaque:
      return false;
    case AlphaMode::mask:
      return alpha(h) < m.alpha_cutoff;  // glTF 3.9.4: rendered fully opaque when alpha >= alphaCutoff
    case AlphaMode::blend:
      // Stochastic transparency (Enderton et al., I3D 2010): in expectation, alpha of the surface and 1 - alpha
      // of what lies behind it, as glTF's "over" blending asks.
      return u >= alpha(h);
  }
  return false;
}

BsdfParams SurfaceShader::bsdf_params(const SurfaceHit& h) const {
  const Material& m = *h.material;
  BsdfParams p;
  Vec3f base{m.base_color[0], m.base_color[1], m.base_color[2]};
  float metallic = m.metallic, roughness = m.roughness, transmission = m.transmission;
  if (features_.textures) {
    if (m.base_color_texture.present()) {
      const Rgba t = lookup(m.base_color_texture, h);
      base = hadamard(base, {t[0], t[1], t[2]});
    }
    if (m.metallic_roughness_texture.present()) {
      const Rgba t = lookup(m.metallic_roughness_texture, h);
      roughness *= t[1];
      metallic *= t[2];
    }
    if (m.transmission_texture.present()) transmission *= lookup(m.transmission_texture, h)[0];
  }
  // glTF 2.0 "Metallic-Roughness Material": COLOR_0 multiplies the base colour.
  const Rgba vertex = vertex_color(h);
  base = hadamard(base, {vertex[0], vertex[1], vertex[2]});
  p.base_color = {clamp01(base.x), clamp01(base.y), clamp01(base.z)};
  p.metallic = clamp01(metallic);
  p.roughness = clamp01(roughness);
  p.transmission = clamp01(transmission);
  p.ior = m.ior;
  return p;
}

Vec3f SurfaceShader::emission(const SurfaceHit& h) const {
  const Material& m = *h.material;
  if (!m.is_emissive()) return {};
  Vec3f e = Vec3f{std::fmax(0.f, m.emissive[0]), std::fmax(0.f, m.emissive[1]), std::fmax(0.f, m.emissive[2])} *
            m.emissive_strength;
  if (features_.textures && m.emissive_texture.present()) {
    const Rgba t = lookup(m.emissive_texture, h);
    e = hadamard(e, {std::fmax(0.f, t[0]), std::fmax(0.f, t[1]), std::fmax(0.f, t[2])});
  }
  return is_finite(e) ? e : Vec3f{};
}

void validate_render_scene(const RenderScene& scene) {
  const std::string source = scene.source.empty() ? scene.name : scene.source;
  const std::string where = "scene '" + source + "': ";
  // The geometry first: everything below (and the effect analysis) indexes positions through it.
  validate_mesh(scene.mesh, source);
  const size_t vertices = scene.mesh.positions.size();
  const size_t triangles = scene.mesh.triangle_count();
  if (triangles == 0) throw SceneError(where + "no triangles");
  if (!scene.normals.empty() && scene.normals.size() != vertices) {
    throw SceneError(where + std::to_string(scene.normals.size()) + " normals for " + std::to_string(vertices) +
                     " vertices");
  }
  if (!scene.uvs.empty() && scene.uvs.size() != 2 * vertices) {
    throw SceneError(where + std::to_string(scene.uvs.size()) + " UV values for " + std::to_string(vertices) +
                     " vertices (2 per vertex expected)");
  }
  for (size_t k = 0; k < scene.extra_uvs.size(); ++k) {
    if (!scene.extra_uvs[k].empty() && scene.extra_uvs[k].size() != 2 * vertices) {
      throw SceneError(where + std::to_string(scene.extra_uvs[k].size()) + " TEXCOORD_" + std::to_string(k + 1) +
                       " values for " + std::to_string(vertices) + " vertices (2 per vertex expected)");
    }
  }
  if (!scene.tangents.empty() && scene.tangents.size() != 4 * vertices) {
    throw SceneError(where + std::to_string(scene.tangents.size()) + " TANGENT values for " +
                     std::to_string(vertices) + " vertices (4 per vertex expected)");
  }
  if (!scene.colors.empty() && scene.colors.size() != 4 * vertices) {
    throw SceneError(where + std::to_string(scene.colors.size()) + " COLOR_0 values for " + std::to_string(vertices) +
                     " vertices (4 per vertex expected)");
  }
  if (scene.materials.empty()) throw SceneError(where + "no materials");
  if (scene.triangle_material.size() != triangles) {
    throw SceneError(where + std::to_string(scene.triangle_material.size()) + " triangle materials for " +
                     std::to_string(triangles) + " triangles");
  }
  for (size_t t = 0; t < triangles; ++t) {
    if (scene.triangle_material[t] >= scene.materials.size()) {
      throw SceneError(where + "triangle " + std::to_string(t) + " names material " +
                       std::to_string(scene.triangle_material[t]) + " of " + std::to_string(scene.materials.size()));
    }
  }
  for (size_t i = 0; i < scene.textures.size(); ++i) {
    const ImageRGBA& tex = scene.textures[i];
    if (tex.width <= 0 || tex.height <= 0 || tex.pixels.size() != 4 * tex.pixel_count()) {
      throw SceneError(where + "texture " + std::to_string(i) + " is empty or has the wrong pixel count");
    }
    for (float x : tex.pixels) {
      if (!std::isfinite(x)) throw SceneError(where + "texture " + std::to_string(i) + " has a non-finite texel");
    }
  }
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    const std::string name = "material " + std::to_string(i) + (m.name.empty() ? "" : " '" + m.name + "'");
    for (const TextureSlot* slot : {&m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture,
                                    &m.emissive_texture, &m.transmission_texture}) {
      if (slot->texture >= 0 && size_t(slot->texture) >= scene.textures.size()) {
        throw SceneError(where + name + " names texture " + std::to_string(slot->texture) + " of " +
                         std::to_string(scene.textures.size()));
      }
      if (slot->texture >= 0 && slot->tex_coord < 0) {
        throw SceneError(where + name + " reads TEXCOORD_" + std::to_string(slot->tex_coord));
      }
      for (float x : slot->transform.m) {
        if (!std::isfinite(x)) throw SceneError(where + name + " has a non-finite texture transform");
      }
    }
    if (!(std::isfinite(m.ior) && m.ior > 0.f)) {
      throw SceneError(where + name + " has ior " + std::to_string(m.ior) + " (must be finite and positive)");
    }
    const float factors[] = {m.base_color[0], m.base_color[1], m.base_color[2], m.base_color[3], m.metallic,
                             m.roughness, m.emissive[0], m.emissive[1], m.emissive[2], m.emissive_strength,
                             m.alpha_cutoff, m.transmission, m.normal_scale};
    for (float f : factors) {
      if (!std::isfinite(f)) throw SceneError(where + name + " has a non-finite factor");
    }
  }
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const PunctualLight& l = scene.lights[i];
    const bool finite = is_finite(l.position) && is_finite(l.direction) && is_finite(l.color) &&
                        std::isfinite(l.intensity) && std::isfinite(l.range) &&
                        std::isfinite(l.inner_cone_angle) && std::isfinite(l.outer_cone_angle);
    if (!finite) throw SceneError(where + "light " + std::to_string(i) + " has a non-finite value");
    if (l.type != PunctualLight::Type::point && !(length(l.direction) > 0.f)) {
      throw SceneError(where + "light " + std::to_string(i) + " has a zero direction");
    }
  }
}

}  // namespace dacrt
