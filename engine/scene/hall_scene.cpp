// "hall": a closed, vaulted nave of about 75K triangles standing in for Sibenik cathedral (the seed paper's
// smallest scene). The shell is one closed prism, so every ray from the camera inside hits something; inside
// it, two arcades of columns and arches, vault ribs, a triforium wall, pews, an altar, chandeliers and a rose
// window make the rays' depths and the triangle density vary across the image.
//
// Units are metres: x across the nave (centred on 0), y up, z along the nave from the entrance (z = 0) to the
// apse wall (z = kLength).

#include <cmath>
#include <numbers>
#include <vector>

#include "math/affine3.h"
#include "scene/camera_pose.h"
#include "scene/mesh_builders.h"
#include "scene/procedural_random.h"
#include "scene/procedural_scene_parts.h"

namespace dacrt::procedural {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kHalfWidth = 12.f;   // walls at x = +-12
constexpr float kWallHeight = 12.f;  // the barrel vault springs here; its crown is at 24
constexpr float kLength = 64.f;
constexpr float kArcadeX = 7.f;      // the two rows of columns
constexpr float kBayLength = 5.f;    // column spacing along z
constexpr int kBays = 10;            // arches per arcade; columns at z = 7, 12, ..., 57
constexpr float kFirstColumnZ = 7.f;
constexpr float kCapitalTop = 7.f;   // arches spring from here

/// Cross-section of the nave, counter-clockwise: the floor, the right wall, the semicircular vault, the left
/// wall. Convex, as make_extruded_profile needs.
std::vector<float> nave_profile() {
  std::vector<float> xy;
  auto add = [&](float x, float y) { xy.insert(xy.end(), {x, y}); };
  const int floor_segments = 24, wall_segments = 12, vault_segments = 48;
  for (int i = 0; i < floor_segments; ++i) add(-kHalfWidth + 2.f * kHalfWidth * float(i) / floor_segments, 0.f);
  for (int i = 0; i < wall_segments; ++i) add(kHalfWidth, kWallHeight * float(i) / wall_segments);
  for (int i = 0; i < vault_segments; ++i) {
    const float angle = kPi * float(i) / vault_segments;
    add(kHalfWidth * std::cos(angle), kWallHeight + kHalfWidth * std::sin(angle));
  }
  for (int i = 0; i < wall_segments; ++i) add(-kHalfWidth, kWallHeight * (1.f - float(i) / wall_segments));
  return xy;
}

void add_column(TriangleMesh& scene, float x, float z) {
  const float radius = 0.5f;
  scene.append(make_box({{x - 0.75f, 0.f, z - 0.75f}, {x + 0.75f, 0.4f, z + 0.75f}}, 2));  // plinth
  scene.append(make_torus({x, 0.55f, z}, radius + 0.05f, 0.15f, 24, 8));                    // base moulding
  scene.append(make_cylinder({x, 0.4f, z}, {x, kCapitalTop - 0.5f, z}, radius, 24, 6));
  scene.append(make_box({{x - 0.7f, kCapitalTop - 0.5f, z - 0.7f}, {x + 0.7f, kCapitalTop, z + 0.7f}}, 2));
}

void add_arcade(TriangleMesh& scene, float x) {
  for (int c = 0; c <= kBays; ++c) add_column(scene, x, kFirstColumnZ + kBayLength * float(c));
  // Arches span between neighbouring capitals: make_arch lies in the xy plane, turned to span along z.
  const TriangleMesh arch = make_arch(0.5f * kBayLength - 0.6f, 0.5f * kBayLength, 0.8f, 24);
  for (int b = 0; b < kBays; ++b) {
    const float z = kFirstColumnZ + kBayLength * (float(b) + 0.5f);
    scene.append(transformed(arch, Affine3f::translation({x, kCapitalTop, z}) *
                                       Affine3f::rotation({0.f, 1.f, 0.f}, 0.5f * kPi)));
  }
  // The triforium wall rests on the arches' crowns and runs up to the vault's springing line.
  const float crown = kCapitalTop + 0.5f * kBayLength;
  scene.append(make_box({{x - 0.3f, crown, kFirstColumnZ - 0.7f},
                         {x + 0.3f, kWallHeight, kFirstColumnZ + kBayLength * kBays + 0.7f}},
                        16));
}

void add_pews(TriangleMesh& scene) {
  for (int row = 0; row < 12; ++row) {
    const float z = 10.f + 3.2f * float(row);
    for (float side : {-1.f, 1.f}) {
      const float x0 = side < 0.f ? -5.5f : 1.f, x1 = side < 0.f ? -1.f : 5.5f;
      scene.append(make_box({{x0, 0.45f, z}, {x1, 0.55f, z + 0.5f}}, 2));         // seat
      scene.append(make_box({{x0, 0.f, z + 0.5f}, {x1, 1.1f, z + 0.62f}}, 2));    // back
    }
  }
}

void add_altar(TriangleMesh& scene) {
  for (int step = 0; step < 3; ++step) {
    const float inset = 1.2f * float(step);
    scene.append(make_box({{-6.f + inset, 0.25f * step, 56.f + inset}, {6.f - inset, 0.25f * (step + 1), kLength - 1.f}}, 4));
  }
  scene.append(make_box({{-2.f, 0.75f, 60.f}, {2.f, 1.8f, 61.5f}}, 4));
  scene.append(make_uv_sphere({0.f, 2.3f, 60.75f}, 0.5f, 16, 24));
}

/// A ring of candles (small spheres) on a torus hung from the vault by a thin chain.
void add_chandelier(TriangleMesh& scene, const Vec3f& center, SplitMix64& rng) {
  scene.append(make_torus(center, 1.6f, 0.08f, 48, 12));
  const int candles = 12;
  for (int i = 0; i < candles; ++i) {
    // A little jitter in height keeps the candles from lining up on one plane.
    const float angle = 2.f * kPi * float(i) / candles;
    const Vec3f at = center + Vec3f{1.6f * std::cos(angle), 0.25f + 0.1f * rng.uniform(), 1.6f * std::sin(angle)};
    scene.append(make_icosphere(at, 0.15f, 1));
  }
  const float vault_height = kWallHeight + kHalfWidth;
  scene.append(make_cylinder(center + Vec3f{0.f, 0.08f, 0.f}, {center.x, vault_height - 0.5f, center.z}, 0.04f, 8, 1));
}

/// A round window on the apse wall: a moulded ring with spokes, standing just in front of the wall.
void add_rose_window(TriangleMesh& scene) {
  const Vec3f center{0.f, 16.f, kLength - 0.4f};
  const Affine3f face_nave = Affine3f::translation(center) * Affine3f::rotation({1.f, 0.f, 0.f}, 0.5f * kPi);
  scene.append(transformed(make_torus({0.f, 0.f, 0.f}, 4.f, 0.3f, 64, 16), face_nave));
  scene.append(transformed(make_torus({0.f, 0.f, 0.f}, 1.f, 0.2f, 32, 8), face_nave));
  const int spokes = 12;
  for (int i = 0; i < spokes; ++i) {
    const float angle = 2.f * kPi * float(i) / spokes;
    const Vec3f dir{std::cos(angle), std::sin(angle), 0.f};
    scene.append(make_cylinder(center + dir * 1.1f, center + dir * 3.8f, 0.08f, 12, 2));
  }
}

}  // namespace

LoadedScene make_hall() {
  SplitMix64 rng(0x6A11'5EEDull);
  LoadedScene scene;
  TriangleMesh& mesh = scene.mesh;
  mesh.append(make_extruded_profile(nave_profile(), 0.f, kLength, 130));
  add_arcade(mesh, -kArcadeX);
  add_arcade(mesh, kArcadeX);
  // Transverse ribs under the vault, one above each pair of columns.
  const TriangleMesh rib = make_arch(kHalfWidth - 0.45f, kHalfWidth - 0.01f, 0.45f, 64);
  for (int c = 0; c <= kBays; ++c) {
    mesh.append(transformed(rib, Affine3f::translation({0.f, kWallHeight, kFirstColumnZ + kBayLength * float(c)})));
  }
  add_pews(mesh);
  add_altar(mesh);
  for (int i = 0; i < 4; ++i) add_chandelier(mesh, {0.f, 9.f, 14.f + 12.f * float(i)}, rng);
  add_rose_window(mesh);

  // Standing in the nave near the entrance, looking down it towards the altar and slightly up at the vault.
  scene.camera.eye = {0.f, 3.5f, 3.f};
  scene.camera.target = {0.f, 7.f, 60.f};
  scene.camera.vertical_fov_degrees = 60.f;
  return scene;
}

}  // namespace dacrt::procedural
