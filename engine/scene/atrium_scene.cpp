// "atrium": about 262K triangles standing in for Crytek Sponza (the seed paper's second scene). A rectangular
// courtyard open to the sky is ringed by two storeys of arcades (columns and arches) with galleries behind them,
// curtains hanging in the upper arches, a balustrade, a fountain and plant pots. Camera rays that climb above
// the roofline escape, the rest stay in a cluttered, semi-closed space.
//
// Units are metres: x across the courtyard, y up, z along it; the courtyard is centred on the origin.

#include <cmath>
#include <numbers>

#include "math/affine3.h"
#include "scene/camera_pose.h"
#include "scene/mesh_builders.h"
#include "scene/procedural_random.h"
#include "scene/procedural_scene_parts.h"

namespace dacrt::procedural {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kCourtX = 12.f;      // column lines at x = +-12 ...
constexpr float kCourtZ = 24.f;      // ... and z = +-24
constexpr float kSpacing = 4.f;      // between column centres
constexpr float kGallery = 5.f;      // gallery depth behind the column lines
constexpr float kWallThickness = 1.f;
constexpr float kStoreyHeight = 7.f;
constexpr float kSlabThickness = 0.6f;
constexpr float kColumnRadius = 0.4f;
constexpr float kArchRise = 2.f;     // the arches are semicircles of radius kSpacing / 2

/// One column from y0 to y1: plinth, moulding, shaft, capital. The arches spring from y1.
void add_column(TriangleMesh& scene, float x, float z, float y0, float y1) {
  const float r = kColumnRadius;
  scene.append(make_box({{x - 0.6f, y0, z - 0.6f}, {x + 0.6f, y0 + 0.3f, z + 0.6f}}, 2));
  scene.append(make_torus({x, y0 + 0.42f, z}, r + 0.04f, 0.12f, 24, 8));
  scene.append(make_cylinder({x, y0 + 0.3f, z}, {x, y1 - 0.4f, z}, r, 24, 8));
  scene.append(make_box({{x - 0.55f, y1 - 0.4f, z - 0.55f}, {x + 0.55f, y1, z + 0.55f}}, 2));
}

/// The column positions of one storey, going round the courtyard: (x, z) pairs, corners once.
std::vector<std::pair<float, float>> column_sites() {
  std::vector<std::pair<float, float>> sites;
  for (float z = -kCourtZ; z <= kCourtZ + 0.01f; z += kSpacing) {
    sites.emplace_back(-kCourtX, z);
    sites.emplace_back(kCourtX, z);
  }
  for (float x = -kCourtX + kSpacing; x < kCourtX - 0.01f; x += kSpacing) {
    sites.emplace_back(x, -kCourtZ);
    sites.emplace_back(x, kCourtZ);
  }
  return sites;
}

/// Both storeys of arches springing at height y: along the long sides they span z, along the short sides x.
void add_arches(TriangleMesh& scene, float y) {
  const TriangleMesh arch = make_arch(0.5f * kSpacing - 0.45f, 0.5f * kSpacing, 0.8f, 24);
  const Affine3f span_z = Affine3f::rotation({0.f, 1.f, 0.f}, 0.5f * kPi);
  for (float z = -kCourtZ + 0.5f * kSpacing; z < kCourtZ; z += kSpacing) {
    for (float x : {-kCourtX, kCourtX}) scene.append(transformed(arch, Affine3f::translation({x, y, z}) * span_z));
  }
  for (float x = -kCourtX + 0.5f * kSpacing; x < kCourtX; x += kSpacing) {
    for (float z : {-kCourtZ, kCourtZ}) scene.append(transformed(arch, Affine3f::translation({x, y, z})));
  }
}

/// A floor (or roof) slab over the galleries: a rectangular ring from the column lines to the outer walls,
/// made of four boxes.
void add_gallery_slab(TriangleMesh& scene, float y, int subdivisions) {
  const float in_x = kCourtX - 0.4f, in_z = kCourtZ - 0.4f;
  const float out_x = kCourtX + kGallery, out_z = kCourtZ + kGallery;
  const float y1 = y + kSlabThickness;
  scene.append(make_box({{-out_x, y, -out_z}, {-in_x, y1, out_z}}, subdivisions));
  scene.append(make_box({{in_x, y, -out_z}, {out_x, y1, out_z}}, subdivisions));
  scene.append(make_box({{-in_x, y, -out_z}, {in_x, y1, -in_z}}, subdivisions));
  scene.append(make_box({{-in_x, y, in_z}, {in_x, y1, out_z}}, subdivisions));
}

/// Balusters and a handrail along the upper gallery's edge, between the columns.
void add_balustrade(TriangleMesh& scene, float y) {
  const float height = 1.f, pitch = 0.5f;
  auto run = [&](const Vec3f& from, const Vec3f& to) {
    const float span = length(to - from);
    const int count = static_cast<int>(span / pitch);
    const Vec3f step = (to - from) / float(count);
    // Skip the ends, where the columns stand.
    for (int i = 1; i < count; ++i) {
      const Vec3f at = from + step * float(i);
      scene.append(make_cylinder(at + Vec3f{0.f, y, 0.f}, at + Vec3f{0.f, y + height, 0.f}, 0.07f, 10, 2));
    }
  };
  for (float z = -kCourtZ; z < kCourtZ - 0.01f; z += kSpacing) {
    for (float x : {-kCourtX, kCourtX}) run({x, 0.f, z}, {x, 0.f, z + kSpacing});
  }
  for (float x = -kCourtX; x < kCourtX - 0.01f; x += kSpacing) {
    for (float z : {-kCourtZ, kCourtZ}) run({x, 0.f, z}, {x + kSpacing, 0.f, z});
  }
  const float top = y + height, rail = 0.08f;
  scene.append(make_box({{-kCourtX - rail, top, -kCourtZ}, {-kCourtX + rail, top + 0.1f, kCourtZ}}, 4));
  scene.append(make_box({{kCourtX - rail, top, -kCourtZ}, {kCourtX + rail, top + 0.1f, kCourtZ}}, 4));
  scene.append(make_box({{-kCourtX, top, -kCourtZ - rail}, {kCourtX, top + 0.1f, -kCourtZ + rail}}, 4));
  scene.append(make_box({{-kCourtX, top, kCourtZ - rail}, {kCourtX, top + 0.1f, kCourtZ + rail}}, 4));
}

/// A curtain hanging in an upper arch on a long side, just behind the arcade: a sheet in the yz plane whose x
/// offset waves in folds that deepen towards the hem, each curtain with its own phase.
void add_curtain(TriangleMesh& scene, float x_line, float z_center, float y_top, float y_bottom, SplitMix64& rng) {
  const float half_width = 0.5f * kSpacing - 0.6f;  // clear of the capitals
  const float phase = 2.f * kPi * rng.uniform(), folds = 5.f + std::floor(3.f * rng.uniform());
  const float behind = x_line < 0.f ? -0.7f : 0.7f;  // towards the gallery
  scene.append(make_parametric_grid(40, 56, [&](float u, float v) {
    const float depth = 0.08f + 0.22f * v;  // v = 0 at the rail, 1 at the hem
    const float wave = std::sin(2.f * kPi * folds * u + phase) + 0.3f * std::sin(2.f * kPi * 2.3f * folds * u);
    return Vec3f{x_line + behind + depth * wave, y_top + (y_bottom - y_top) * v,
                 z_center - half_width + 2.f * half_width * u};
  }));
}

/// A pot (cylinder and rim) with a bush: an icosphere made lumpy by radial noise, which keeps it closed.
void add_plant(TriangleMesh& scene, float x, float z, uint64_t seed) {
  scene.append(make_cylinder({x, 0.f, z}, {x, 0.9f, z}, 0.6f, 24, 2));
  scene.append(make_torus({x, 0.9f, z}, 0.6f, 0.08f, 24, 8));
  TriangleMesh bush = make_icosphere({0.f, 0.f, 0.f}, 1.f, 3);
  for (Vec3f& p : bush.positions) {
    const float bump = fbm_2d(3.f * p.x + 7.f * p.y, 3.f * p.z - 5.f * p.y, 3, 0.5f, seed);
    p = p * (0.9f + 0.25f * bump);
  }
  scene.append(transformed(bush, Affine3f::translation({x, 1.8f, z}) * Affine3f::scaling({0.9f, 1.1f, 0.9f})));
}

void add_fountain(TriangleMesh& scene) {
  scene.append(make_cylinder({0.f, 0.f, 0.f}, {0.f, 0.6f, 0.f}, 3.f, 64, 4));
  scene.append(make_torus({0.f, 0.6f, 0.f}, 3.f, 0.2f, 64, 16));
  scene.append(make_cylinder({0.f, 0.6f, 0.f}, {0.f, 1.8f, 0.f}, 0.3f, 24, 4));
  scene.append(make_uv_sphere({0.f, 2.3f, 0.f}, 0.6f, 32, 48));
}

}  // namespace

LoadedScene make_atrium() {
  SplitMix64 rng(0xA7'21'0Bull);
  LoadedScene scene;
  TriangleMesh& mesh = scene.mesh;
  const float out_x = kCourtX + kGallery, out_z = kCourtZ + kGallery;
  const float roof = 2.f * kStoreyHeight;

  // Paving over the whole footprint, flat: the grid gives the floor a triangle density like the rest.
  mesh.append(make_heightfield(-out_x, -out_z, out_x, out_z, 96, 160, [](float, float) { return 0.f; }));
  // Outer walls, a little taller than the roof slab.
  const float t = kWallThickness, top = roof + kSlabThickness + 1.5f;
  mesh.append(make_box({{-out_x - t, 0.f, -out_z - t}, {-out_x, top, out_z + t}}, 8));
  mesh.append(make_box({{out_x, 0.f, -out_z - t}, {out_x + t, top, out_z + t}}, 8));
  mesh.append(make_box({{-out_x, 0.f, -out_z - t}, {out_x, top, -out_z}}, 8));
  mesh.append(make_box({{-out_x, 0.f, out_z}, {out_x, top, out_z + t}}, 8));

  for (int storey = 0; storey < 2; ++storey) {
    const float base = storey == 0 ? 0.f : kStoreyHeight + kSlabThickness;
    const float spring = (storey + 1) * kStoreyHeight - kArchRise;  // arches' crowns meet the slab above
    for (const auto& [x, z] : column_sites()) add_column(mesh, x, z, base, spring);
    add_arches(mesh, spring);
    add_gallery_slab(mesh, (storey + 1) * kStoreyHeight, 6);
  }
  add_balustrade(mesh, kStoreyHeight + kSlabThickness);

  const float curtain_top = 2.f * kStoreyHeight - kArchRise - 0.2f, curtain_bottom = kStoreyHeight + 1.f;
  for (float z = -kCourtZ + 0.5f * kSpacing; z < kCourtZ; z += kSpacing) {
    for (float x : {-kCourtX, kCourtX}) add_curtain(mesh, x, z, curtain_top, curtain_bottom, rng);
  }

  add_fountain(mesh);
  uint64_t plant_seed = 0x9A17ull;
  for (float x : {-8.f, 8.f}) {
    for (float z : {-16.f, 0.f, 16.f}) add_plant(mesh, x, z, plant_seed++);
  }

  // Standing at one end of the courtyard, looking along it and up: the arcades fill the sides and the bottom,
  // the sky the top.
  scene.camera.eye = {1.5f, 1.7f, -20.f};
  scene.camera.target = {0.f, 5.f, 10.f};
  scene.camera.vertical_fov_degrees = 60.f;
  return scene;
}

}  // namespace dacrt::procedural
