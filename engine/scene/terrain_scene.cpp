// "terrain": about 1M triangles of open landscape, the project's stand-in for the seed paper's large scenes
// (San Miguel's 7.9M is out of reach for a procedural default; 1M keeps the benchmark's build times short).
// A fractal heightfield carries forests of cone trees and scattered rocks; the camera stands above the ground
// looking at the horizon, so the upper part of the image is sky (rays that hit nothing) and the lower part
// ranges from nearby trees to distant hills.
//
// Units are metres: the ground spans x, z in [-500, 500], y up.

#include <cmath>
#include <stdexcept>

#include "math/affine3.h"
#include "scene/camera_pose.h"
#include "scene/mesh_builders.h"
#include "scene/procedural_random.h"
#include "scene/procedural_scene_parts.h"

namespace dacrt::procedural {
namespace {

constexpr float kHalfExtent = 500.f;
constexpr int kCells = 600;  // 2 * 600^2 = 720K ground triangles, one vertex every 1.67 m
constexpr int kTrees = 1000;  // 192 triangles each
constexpr int kRocks = 275;   // 320 triangles each
constexpr uint64_t kGroundSeed = 0x7E44A1Eull;
constexpr uint64_t kForestSeed = 0xF0435Dull;

/// Rolling hills from broad fractal noise plus a rougher layer, in metres (roughly -70 .. 70).
float ground_height(float x, float z) {
  return 70.f * fbm_2d(x / 320.f, z / 320.f, 5, 0.45f, kGroundSeed) +
         6.f * fbm_2d(x / 25.f, z / 25.f, 3, 0.5f, kGroundSeed + 1);
}

/// A fir: trunk and three stacked cones, `s` times the standard size, standing on the ground at (x, z).
void add_tree(TriangleMesh& scene, float x, float z, float s) {
  const float y = ground_height(x, z) - 0.3f * s;  // sunk a little, so slopes leave no gap under the trunk
  scene.append(make_cylinder({x, y, z}, {x, y + 2.5f * s, z}, 0.25f * s, 12, 1));
  scene.append(make_cone({x, y + 2.f * s, z}, {x, y + 5.5f * s, z}, 2.2f * s, 24));
  scene.append(make_cone({x, y + 3.5f * s, z}, {x, y + 7.f * s, z}, 1.7f * s, 24));
  scene.append(make_cone({x, y + 5.f * s, z}, {x, y + 8.5f * s, z}, 1.1f * s, 24));
}

/// A boulder: an icosphere roughened by radial noise (which keeps it closed), squashed, turned and half buried.
void add_rock(TriangleMesh& scene, float x, float z, float size, float yaw, uint64_t seed) {
  TriangleMesh rock = make_icosphere({0.f, 0.f, 0.f}, 1.f, 2);
  for (Vec3f& p : rock.positions) p = p * (0.8f + 0.3f * fbm_2d(2.f * p.x + 3.f * p.y, 2.f * p.z - p.y, 3, 0.5f, seed));
  const Affine3f place = Affine3f::translation({x, ground_height(x, z), z}) *
                         Affine3f::rotation({0.f, 1.f, 0.f}, yaw) * Affine3f::scaling({1.3f * size, 0.7f * size, size});
  scene.append(transformed(rock, place));
}

}  // namespace

LoadedScene make_terrain() {
  LoadedScene scene;
  TriangleMesh& mesh = scene.mesh;
  mesh.positions.reserve(size_t(kCells + 1) * (kCells + 1) + size_t(kTrees) * 76 + size_t(kRocks) * 162);
  mesh.indices.reserve(3 * (size_t(2) * kCells * kCells + size_t(kTrees) * 192 + size_t(kRocks) * 320));
  mesh.append(make_heightfield(-kHalfExtent, -kHalfExtent, kHalfExtent, kHalfExtent, kCells, kCells, ground_height));

  SplitMix64 rng(0x7E44A1E5EEDull);
  const float margin = 20.f;  // keep objects off the ground's edges
  // Trees grow in forests: a low-frequency mask decides where a candidate site is accepted. About a quarter of
  // the area passes, so the attempt limit is generous; it only guards against a broken mask.
  int planted = 0;
  for (int attempt = 0; planted < kTrees; ++attempt) {
    if (attempt > 100 * kTrees) throw std::logic_error("terrain: the forest mask accepts too few sites");
    const float x = rng.uniform(-kHalfExtent + margin, kHalfExtent - margin);
    const float z = rng.uniform(-kHalfExtent + margin, kHalfExtent - margin);
    const float s = rng.uniform(0.7f, 1.4f);
    if (fbm_2d(x / 150.f, z / 150.f, 3, 0.5f, kForestSeed) < 0.2f) continue;
    add_tree(mesh, x, z, s);
    ++planted;
  }
  for (int r = 0; r < kRocks; ++r) {
    const float x = rng.uniform(-kHalfExtent + margin, kHalfExtent - margin);
    const float z = rng.uniform(-kHalfExtent + margin, kHalfExtent - margin);
    const float size = rng.uniform(0.8f, 4.f);
    add_rock(mesh, x, z, size, rng.uniform(0.f, 6.2831853f), rng.next());
  }

  // Near one edge, 40 m above the ground, looking across the whole landscape and a little down.
  const float eye_z = -420.f;
  const float eye_y = ground_height(0.f, eye_z) + 40.f;
  scene.camera.eye = {0.f, eye_y, eye_z};
  scene.camera.target = {0.f, eye_y - 50.f, 0.f};
  scene.camera.vertical_fov_degrees = 50.f;
  return scene;
}

}  // namespace dacrt::procedural
