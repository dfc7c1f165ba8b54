#include "scene/builtin_scenes.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "scene/default_material.h"
#include "scene/gltf_render_scene_loader.h"
#include "scene/procedural_scenes.h"
#include "scene/vertex_normals.h"

namespace dacrt {
namespace {

Material diffuse(const char* name, float r, float g, float b) {
  Material m;
  m.name = name;
  m.base_color[0] = r, m.base_color[1] = g, m.base_color[2] = b;
  m.metallic = 0.f;
  m.roughness = 1.f;
  return m;
}

/// Appends the planar quad p0 p1 p2 p3 (counter-clockwise seen from the side it faces) as two triangles with
/// their own four vertices.
void add_quad(RenderScene& scene, const Vec3f& p0, const Vec3f& p1, const Vec3f& p2, const Vec3f& p3,
              uint32_t material) {
  const auto base = static_cast<uint32_t>(scene.mesh.positions.size());
  const Vec3f normal = normalize(cross(p1 - p0, p3 - p0));
  const Vec3f corners[4] = {p0, p1, p2, p3};
  const float uv[4][2] = {{0.f, 0.f}, {1.f, 0.f}, {1.f, 1.f}, {0.f, 1.f}};
  for (int k = 0; k < 4; ++k) {
    scene.mesh.positions.push_back(corners[k]);
    scene.normals.push_back(normal);
    scene.uvs.insert(scene.uvs.end(), {uv[k][0], uv[k][1]});
  }
  scene.mesh.indices.insert(scene.mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  scene.triangle_material.insert(scene.triangle_material.end(), {material, material});
}

/// The parallelogram origin, origin + u, origin + u + v, origin + v, facing cross(u, v).
void add_face(RenderScene& scene, const Vec3f& origin, const Vec3f& u, const Vec3f& v, uint32_t material) {
  add_quad(scene, origin, origin + u, origin + u + v, origin + v, material);
}

/// A closed box standing on the floor at (x, z), turned by `degrees` about +y, its six faces facing outward.
/// Its eight corners are computed once, so that faces meeting at an edge share its end points bit for bit.
void add_box(RenderScene& scene, float x, float z, const Vec3f& half, float degrees, uint32_t material) {
  const float a = degrees * std::numbers::pi_v<float> / 180.f;
  // A right-handed frame (e[0] x e[1] = e[2]): the box's axes.
  const Vec3f e[3] = {{std::cos(a), 0.f, -std::sin(a)}, {0.f, 1.f, 0.f}, {std::sin(a), 0.f, std::cos(a)}};
  const float h[3] = {half.x, half.y, half.z};
  const Vec3f center{x, half.y, z};
  // corner(s) for signs s[k] in {-1, +1} along e[k].
  auto corner = [&](const int s[3]) {
    return center + e[0] * (float(s[0]) * h[0]) + e[1] * (float(s[1]) * h[1]) + e[2] * (float(s[2]) * h[2]);
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    for (int side : {1, -1}) {
      // Around the face counter-clockwise seen from outside: along e[b] then e[c] on the + side
      // (e[b] x e[c] = e[axis]), along e[c] then e[b] on the - side.
      const int steps[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      Vec3f p[4];
      for (int k = 0; k < 4; ++k) {
        int s[3];
        s[axis] = side;
        s[b] = side > 0 ? steps[k][0] : steps[k][1];
        s[c] = side > 0 ? steps[k][1] : steps[k][0];
        p[k] = corner(s);
      }
      add_quad(scene, p[0], p[1], p[2], p[3], material);
    }
  }
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  return ext;
}

}  // namespace

RenderScene make_cornell_box() {
  RenderScene scene;
  scene.name = "cornell";
  scene.source = "builtin:cornell";
  // Reflectances of the measured box as physically based renderers commonly tabulate them (linear RGB).
  scene.materials = {diffuse("white", 0.725f, 0.71f, 0.68f), diffuse("red", 0.63f, 0.065f, 0.05f),
                     diffuse("green", 0.14f, 0.45f, 0.091f), diffuse("light", 0.78f, 0.78f, 0.78f)};
  Material& light = scene.materials[3];
  // Radiance (17, 12, 4), the classic warm light, as a glTF emissive factor in [0, 1] times a strength.
  light.emissive[0] = 1.f, light.emissive[1] = 12.f / 17.f, light.emissive[2] = 4.f / 17.f;
  light.emissive_strength = 17.f;
  constexpr uint32_t white = 0, red = 1, green = 2, emitter = 3;

  // The room, every wall facing inward.
  add_face(scene, {-1, 0, -1}, {0, 0, 2}, {2, 0, 0}, white);   // floor, +y
  add_face(scene, {-1, 2, -1}, {2, 0, 0}, {0, 0, 2}, white);   // ceiling, -y
  add_face(scene, {-1, 0, -1}, {2, 0, 0}, {0, 2, 0}, white);   // back wall, +z
  add_face(scene, {-1, 0, -1}, {0, 2, 0}, {0, 0, 2}, red);     // left wall, +x
  add_face(scene, {1, 0, -1}, {0, 0, 2}, {0, 2, 0}, green);    // right wall, -x
  // The two boxes of the original, scaled from its 555-unit room: the short one front right, the tall one
  // back left, turned by about 17 degrees in opposite directions.
  add_box(scene, 0.33f, 0.40f, {0.3f, 0.3f, 0.3f}, -18.f, white);
  add_box(scene, -0.32f, -0.26f, {0.3f, 0.6f, 0.3f}, 17.f, white);
  // The light: 0.47 x 0.38 like the original's 130 x 105, 1e-3 below the ceiling, facing down.
  add_face(scene, {-0.235f, 2.f - 1e-3f, -0.19f}, {0.47f, 0, 0}, {0, 0, 0.38f}, emitter);

  CameraPose camera;
  camera.eye = {0.f, 1.f, 3.9f};
  camera.target = {0.f, 1.f, 0.f};
  camera.up = {0.f, 1.f, 0.f};
  camera.vertical_fov_degrees = 39.3077f;  // the original camera's field of view
  scene.cameras.push_back(camera);
  validate_mesh(scene.mesh, scene.source);
  return scene;
}

RenderScene render_scene_from_geometry(LoadedScene geometry) {
  RenderScene scene;
  scene.name = geometry.name;
  scene.source = "builtin:" + geometry.name;
  scene.mesh = std::move(geometry.mesh);
  scene.normals = area_weighted_vertex_normals(scene.mesh);
  scene.uvs.assign(2 * scene.mesh.positions.size(), 0.f);
  scene.materials = {default_material()};
  scene.triangle_material.assign(scene.mesh.triangle_count(), 0);
  scene.cameras = {geometry.camera};
  return scene;
}

RenderScene load_render_scene_any(const std::string& name_or_path) { return load_render_scene_any(name_or_path, {}); }

RenderScene load_render_scene_any(const std::string& name_or_path, const RenderSceneOptions& options) {
  const std::string ext = lower_extension(name_or_path);
  if (ext == ".gltf" || ext == ".glb") return load_render_scene(name_or_path, options);
  if (options.animation_time) {
    throw std::invalid_argument("the built-in scene '" + (name_or_path.empty() ? std::string("cornell") : name_or_path) +
                                "' has no animation: frames need a .gltf or .glb file with one");
  }
  if (name_or_path.empty() || name_or_path == "cornell") return make_cornell_box();
  const std::vector<std::string> names = procedural_scene_names();
  if (std::find(names.begin(), names.end(), name_or_path) != names.end()) {
    return render_scene_from_geometry(make_procedural_scene(name_or_path));
  }
  std::string valid = "cornell";
  for (const std::string& name : names) valid += ", " + name;
  throw std::invalid_argument("unknown scene '" + name_or_path +
                              "': expected a .gltf or .glb file path or one of the built-in scenes " + valid);
}

}  // namespace dacrt
