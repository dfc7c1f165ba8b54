// The built-in render scenes: the Cornell-box room, procedural geometry dressed as a RenderScene, and the
// scene-string entry point.

#include "scene/builtin_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "scene/procedural_scenes.h"
#include "scene_test_support.h"

namespace dacrt {
namespace {

using scene_testing::brute_force_hit;
using scene_testing::expect_near;

Vec3f face_normal(const RenderScene& s, size_t t) {
  return normalize(cross(s.mesh.vertex(t, 1) - s.mesh.vertex(t, 0), s.mesh.vertex(t, 2) - s.mesh.vertex(t, 0)));
}

bool all_corners(const RenderScene& s, size_t t, int axis, float value) {
  for (int k = 0; k < 3; ++k)
    if (s.mesh.vertex(t, k)[axis] != value) return false;
  return true;
}

TEST(CornellBox, HasTheRoomTheBoxesAndTheLight) {
  const RenderScene s = make_cornell_box();
  EXPECT_EQ(s.name, "cornell");
  EXPECT_EQ(s.source, "builtin:cornell");
  // Five walls, two closed boxes and the light, two triangles per quad.
  EXPECT_EQ(s.mesh.triangle_count(), size_t(2 * (5 + 6 + 6 + 1)));
  ASSERT_EQ(s.triangle_material.size(), s.mesh.triangle_count());
  ASSERT_EQ(s.normals.size(), s.mesh.positions.size());
  ASSERT_EQ(s.uvs.size(), 2 * s.mesh.positions.size());
  ASSERT_EQ(s.cameras.size(), 1u);
  EXPECT_TRUE(s.lights.empty()) << "the light is an emissive surface";
  EXPECT_TRUE(s.textures.empty());
  EXPECT_TRUE(s.warnings.empty());

  // Exactly one emissive material, with the classic (17, 12, 4).
  int emissive = -1;
  for (size_t m = 0; m < s.materials.size(); ++m) {
    if (!s.materials[m].is_emissive()) continue;
    EXPECT_EQ(emissive, -1) << "a second emissive material";
    emissive = int(m);
  }
  ASSERT_GE(emissive, 0);
  const Material& light = s.materials[size_t(emissive)];
  EXPECT_NEAR(light.emissive[0] * light.emissive_strength, 17.f, 1e-4f);
  EXPECT_NEAR(light.emissive[1] * light.emissive_strength, 12.f, 1e-4f);
  EXPECT_NEAR(light.emissive[2] * light.emissive_strength, 4.f, 1e-4f);
  for (float e : light.emissive) EXPECT_LE(e, 1.f) << "a glTF-style factor in [0, 1]";
  for (const Material& m : s.materials) {
    EXPECT_EQ(m.metallic, 0.f) << m.name;
    EXPECT_EQ(m.roughness, 1.f) << m.name;
    EXPECT_EQ(m.transmission, 0.f) << m.name;
  }
}

TEST(CornellBox, TriangleMaterialsMatchTheirSurfaces) {
  const RenderScene s = make_cornell_box();
  auto material = [&](size_t t) -> const Material& { return s.material_of(t); };
  size_t red = 0, green = 0, emitting = 0;
  for (size_t t = 0; t < s.mesh.triangle_count(); ++t) {
    SCOPED_TRACE(t);
    const Material& m = material(t);
    const float* c = m.base_color;
    if (all_corners(s, t, 0, -1.f)) {
      EXPECT_TRUE(c[0] > 2 * c[1] && c[0] > 2 * c[2]) << "the left wall is red";
      ++red;
    } else if (all_corners(s, t, 0, 1.f)) {
      EXPECT_TRUE(c[1] > 2 * c[0] && c[1] > 2 * c[2]) << "the right wall is green";
      ++green;
    } else if (m.is_emissive()) {
      // Just below the ceiling, facing down into the room.
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.mesh.vertex(t, k).y, 2.f, 0.01f);
      for (int k = 0; k < 3; ++k) EXPECT_LT(s.mesh.vertex(t, k).y, 2.f);
      expect_near(face_normal(s, t), {0, -1, 0});
      ++emitting;
    } else {
      EXPECT_NEAR(c[0], c[1], 0.05f) << "every other surface is white";
      EXPECT_NEAR(c[1], c[2], 0.05f);
      EXPECT_GT(c[0], 0.6f);
    }
    // Flat faces: every vertex normal is the face normal.
    for (int k = 0; k < 3; ++k) expect_near(s.normals[s.mesh.indices[3 * t + k]], face_normal(s, t), 1e-5f);
  }
  EXPECT_EQ(red, 2u);
  EXPECT_EQ(green, 2u);
  EXPECT_EQ(emitting, 2u);
  // Faces of different materials never share vertices.
  std::map<uint32_t, uint32_t> material_of_vertex;
  for (size_t i = 0; i < s.mesh.indices.size(); ++i) {
    const auto [it, inserted] = material_of_vertex.try_emplace(s.mesh.indices[i], s.triangle_material[i / 3]);
    EXPECT_EQ(it->second, s.triangle_material[i / 3]);
  }
}

TEST(CornellBox, IsClosedExceptTheOpenSide) {
  const RenderScene s = make_cornell_box();
  // Rays from a point above both boxes, in a spiral of directions over the whole sphere: each one either hits
  // a surface facing it (the walls and boxes face the inside) or leaves through the opening at z = +1.
  const Vec3f origin{0.1f, 1.5f, 0.4f};
  const int n = 4000;
  int escaped = 0;
  for (int i = 0; i < n; ++i) {
    const float z = 1.f - 2.f * (float(i) + 0.5f) / float(n);
    const float r = std::sqrt(1.f - z * z);
    const float phi = float(i) * std::numbers::pi_v<float> * (3.f - std::sqrt(5.f));
    const Vec3f dir{r * std::cos(phi), r * std::sin(phi), z};
    const bool towards_opening = dir.z > 0.f && [&] {
      const float t = (1.f - origin.z) / dir.z;
      const Vec3f p = origin + dir * t;
      return std::fabs(p.x) < 1.f && p.y > 0.f && p.y < 2.f;
    }();
    const auto hit = brute_force_hit(s.mesh, origin, dir);
    if (!hit) {
      EXPECT_TRUE(towards_opening) << "ray " << i << " escapes through a wall";
      ++escaped;
    }
  }
  EXPECT_GT(escaped, n / 20) << "the open side lets rays out";

  // Topologically: every edge of the room and the boxes (by its end points) is shared by two triangles,
  // except those on the open side; the light is a separate quad.
  std::map<std::tuple<float, float, float, float, float, float>, int> edges;
  for (size_t t = 0; t < s.mesh.triangle_count(); ++t) {
    if (s.material_of(t).is_emissive()) continue;
    for (int k = 0; k < 3; ++k) {
      Vec3f a = s.mesh.vertex(t, k), b = s.mesh.vertex(t, (k + 1) % 3);
      if (std::tie(b.x, b.y, b.z) < std::tie(a.x, a.y, a.z)) std::swap(a, b);
      ++edges[{a.x, a.y, a.z, b.x, b.y, b.z}];
    }
  }
  int open_edges = 0;
  for (const auto& [edge, count] : edges) {
    const bool on_open_side = std::get<2>(edge) == 1.f && std::get<5>(edge) == 1.f;
    if (on_open_side && count == 1) {
      ++open_edges;
      continue;
    }
    EXPECT_EQ(count, 2) << "edge (" << std::get<0>(edge) << ", " << std::get<1>(edge) << ", " << std::get<2>(edge)
                        << ") - (" << std::get<3>(edge) << ", " << std::get<4>(edge) << ", " << std::get<5>(edge) << ")";
  }
  EXPECT_EQ(open_edges, 4) << "the rim of the opening: floor, ceiling and the two side walls";
}

TEST(CornellBox, TheCameraLooksIntoTheOpenSide) {
  const RenderScene s = make_cornell_box();
  const CameraPose& c = s.cameras.at(0);
  EXPECT_GT(c.eye.z, 1.f) << "outside the room, in front of the opening";
  const Vec3f forward = normalize(c.target - c.eye);
  EXPECT_LT(forward.z, -0.99f);
  // The whole opening is in view: its corners lie inside the vertical field of view.
  const float half_fov = 0.5f * c.vertical_fov_degrees * std::numbers::pi_v<float> / 180.f;
  for (const Vec3f corner : {Vec3f{-1, 0, 1}, Vec3f{1, 2, 1}}) {
    const Vec3f to = corner - c.eye;
    EXPECT_LE(std::fabs(to.y) / -to.z, std::tan(half_fov) * 1.05f);
  }
}

TEST(CornellBox, IsTheSameOnEveryCall) {
  const RenderScene a = make_cornell_box(), b = make_cornell_box();
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  EXPECT_EQ(a.mesh.indices, b.mesh.indices);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.triangle_material, b.triangle_material);
}

TEST(RenderSceneFromGeometry, DressesAProceduralSceneWithTheDefaultMaterial) {
  const LoadedScene hall = make_procedural_scene("hall");
  const RenderScene s = render_scene_from_geometry(hall);
  EXPECT_EQ(s.name, "hall");
  EXPECT_EQ(s.source, "builtin:hall");
  EXPECT_EQ(s.mesh.positions, hall.mesh.positions);
  EXPECT_EQ(s.mesh.indices, hall.mesh.indices);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "default");
  EXPECT_EQ(s.materials[0].metallic, 0.f);
  EXPECT_EQ(s.triangle_material, std::vector<uint32_t>(s.mesh.triangle_count(), 0));
  EXPECT_EQ(s.uvs, std::vector<float>(2 * s.mesh.positions.size(), 0.f));
  ASSERT_EQ(s.normals.size(), s.mesh.positions.size());
  for (const Vec3f& n : s.normals) ASSERT_NEAR(length(n), 1.f, 1e-5f);
  ASSERT_EQ(s.cameras.size(), 1u);
  EXPECT_EQ(s.cameras[0].eye, hall.camera.eye);
}

TEST(RenderSceneFromGeometry, ComputesAreaWeightedNormals) {
  LoadedScene geometry;
  geometry.name = "pair";
  // Two triangles sharing vertex 0: one of area 2 facing +z, one of area 0.5 facing +x.
  geometry.mesh.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, -1}, {0, 1, 0}};
  geometry.mesh.indices = {0, 1, 2, 0, 3, 4};
  const RenderScene s = render_scene_from_geometry(geometry);
  expect_near(s.normals[0], normalize(Vec3f{0.5f, 0.f, 2.f}), 1e-6f);
  expect_near(s.normals[1], {0, 0, 1}, 1e-6f);
  expect_near(s.normals[3], {1, 0, 0}, 1e-6f);
}

TEST(LoadRenderSceneAny, PicksTheSourceByName) {
  EXPECT_EQ(load_render_scene_any("").name, "cornell");
  EXPECT_EQ(load_render_scene_any("cornell").name, "cornell");
  EXPECT_EQ(load_render_scene_any("hall").source, "builtin:hall");
  EXPECT_THROW(load_render_scene_any("hallway"), std::invalid_argument);
  try {
    load_render_scene_any("scene.obj");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("scene.obj"), std::string::npos) << message;
    EXPECT_NE(message.find("cornell"), std::string::npos) << message;
    EXPECT_NE(message.find("terrain"), std::string::npos) << message;
  }
  // A glTF path goes to the loader, whatever the case of its extension.
  EXPECT_THROW(load_render_scene_any("/no/such/dir/scene.GLB"), SceneError);
  const std::string bunny = std::string(DACRT_SHARED_SCENES_DIR) + "/bunny.glb";
  if (std::filesystem::exists(bunny)) {
    EXPECT_EQ(load_render_scene_any(bunny).mesh.triangle_count(), 69630u);
  }
}

}  // namespace
}  // namespace dacrt
