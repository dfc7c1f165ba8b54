// SurfaceShader (engine/render/surface.h): the shading normal at a hit, from the vertex normals, or the face's
// own normal where the scene stores zero (a flat-shaded primitive: glTF 2.0 §3.7.2.1, the loader's default for
// primitives without NORMAL).

#include <gtest/gtest.h>

#include "render/surface.h"
#include "scene/default_material.h"

#include <cmath>

namespace dacrt {
namespace {

RenderScene one_triangle(const Vec3f& vertex_normal) {
  RenderScene s;
  s.name = "triangle";
  s.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};  // counter-clockwise seen from +z: ng = +z
  s.mesh.indices = {0, 1, 2};
  s.normals.assign(3, vertex_normal);
  s.uvs.assign(6, 0.f);
  s.materials = {default_material()};
  s.triangle_material = {0};
  return s;
}

TEST(SurfaceShader, ZeroVertexNormalsShadeWithTheFaceNormal) {
  const RenderScene s = one_triangle({0, 0, 0});
  validate_render_scene(s);
  const SurfaceShader shader(s, {});
  const SurfaceHit h = shader.hit(0, {0.25f, 0.25f, 1.f}, {0, 0, -1}, 1.f);
  EXPECT_EQ(h.ng.z, 1.f);
  EXPECT_EQ(h.ns.x, h.ng.x);
  EXPECT_EQ(h.ns.y, h.ng.y);
  EXPECT_EQ(h.ns.z, h.ng.z);
}

TEST(SurfaceShader, UnitVertexNormalsAreInterpolated) {
  const RenderScene s = one_triangle({0.6f, 0.f, 0.8f});
  validate_render_scene(s);
  const SurfaceShader shader(s, {});
  const SurfaceHit h = shader.hit(0, {0.25f, 0.25f, 1.f}, {0, 0, -1}, 1.f);
  EXPECT_NEAR(h.ns.x, 0.6f, 1e-6f);
  EXPECT_NEAR(h.ns.z, 0.8f, 1e-6f);
  EXPECT_EQ(h.ng.z, 1.f);
}

/// one_triangle with +z vertex normals, UVs (0,0), (1,0), (0,1) (dp/du = +x, dp/dv = +y) and a 1x1 normal
/// texture tilting the normal toward the tangent: (0.8, 0, 0.6) in tangent space.
RenderScene normal_mapped_triangle() {
  RenderScene s = one_triangle({0, 0, 1});
  s.uvs = {0, 0, 1, 0, 0, 1};
  ImageRGBA texel(1, 1);
  const float t[4] = {0.5f * 0.8f + 0.5f, 0.5f, 0.5f * 0.6f + 0.5f, 1.f};  // stored as n * 0.5 + 0.5
  for (int c = 0; c < 4; ++c) texel.pixels[size_t(c)] = t[c];
  s.textures = {texel};
  s.materials[0].normal_texture.texture = 0;
  return s;
}

Vec3f mapped_normal(const RenderScene& s) {
  validate_render_scene(s);
  SurfaceFeatures features;
  features.normal_mapping = true;
  const SurfaceShader shader(s, features);
  return shader.hit(0, {0.25f, 0.25f, 1.f}, {0, 0, -1}, 1.f).ns;
}

TEST(SurfaceShader, NormalMapsWithoutTangentsUseTheUvsFrame) {
  const Vec3f n = mapped_normal(normal_mapped_triangle());
  EXPECT_NEAR(n.x, 0.8f, 1e-2f);  // the tangent is dp/du = +x
  EXPECT_NEAR(n.y, 0.f, 1e-2f);
  EXPECT_NEAR(n.z, 0.6f, 1e-2f);
}

TEST(SurfaceShader, NormalMapsUseTheFilesTangentsAndTheirHandedness) {
  RenderScene s = normal_mapped_triangle();
  // TANGENT +y: the map's x axis turns to +y, whatever the UVs say.
  s.tangents = {0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1};
  Vec3f n = mapped_normal(s);
  EXPECT_NEAR(n.x, 0.f, 1e-2f);
  EXPECT_NEAR(n.y, 0.8f, 1e-2f);
  EXPECT_NEAR(n.z, 0.6f, 1e-2f);
  // The bitangent is cross(n, t) w: a texel tilting toward the bitangent shows the handedness.
  s.textures[0].pixels = {0.5f, 0.5f * 0.8f + 0.5f, 0.5f * 0.6f + 0.5f, 1.f};
  n = mapped_normal(s);
  EXPECT_NEAR(n.x, -0.8f, 1e-2f);  // cross(+z, +y) = -x
  for (size_t v = 0; v < 3; ++v) s.tangents[4 * v + 3] = -1.f;
  n = mapped_normal(s);
  EXPECT_NEAR(n.x, 0.8f, 1e-2f);
  EXPECT_NEAR(n.y, 0.f, 1e-2f);
  // A corner without a usable tangent (w = 0) falls back to the UVs' frame.
  s.tangents[3] = 0.f;
  n = mapped_normal(s);
  EXPECT_NEAR(n.y, -0.8f, 1e-2f);  // the UVs' bitangent is the image's up, -dp/dv = -y
}

}  // namespace
}  // namespace dacrt
