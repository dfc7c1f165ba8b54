// SurfaceShader (engine/render/surface.h): the shading normal at a hit, from the vertex normals, or the face's
// own normal where the scene stores zero (a flat-shaded primitive: glTF 2.0 §3.7.2.1, the loader's default for
// primitives without NORMAL).

#include <gtest/gtest.h>

#include "render/surface.h"
#include "scene/default_material.h"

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

}  // namespace
}  // namespace dacrt
