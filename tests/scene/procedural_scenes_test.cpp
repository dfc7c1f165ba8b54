#include "scene/procedural_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "scene/procedural_random.h"
#include "scene_test_support.h"

namespace dacrt {
namespace {

using scene_testing::brute_force_hit;

/// Built once per test binary: terrain alone is a million triangles.
const LoadedScene& scene(const std::string& name) {
  static std::map<std::string, LoadedScene> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, make_procedural_scene(name)).first;
  return it->second;
}

/// Directions of a w x h grid over the scene camera's image (aspect 3:2), corners included.
std::vector<Vec3f> camera_directions(const CameraPose& camera, int w, int h) {
  const Vec3f f = normalize(camera.target - camera.eye), r = normalize(cross(f, camera.up)), u = cross(r, f);
  const float t = std::tan(camera.vertical_fov_degrees * std::numbers::pi_v<float> / 360.f);
  std::vector<Vec3f> dirs;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float px = (2.f * float(x) / float(w - 1) - 1.f) * t * 1.5f, py = (1.f - 2.f * float(y) / float(h - 1)) * t;
      dirs.push_back(normalize(f + r * px + u * py));
    }
  return dirs;
}

TEST(ProceduralScenes, NamesAreTheThreeWorkloads) {
  EXPECT_EQ(procedural_scene_names(), (std::vector<std::string>{"hall", "atrium", "terrain"}));
}

TEST(ProceduralScenes, TriangleCountsMatchTheSeedPaperSizes) {
  const std::map<std::string, double> target = {{"hall", 75000}, {"atrium", 262000}, {"terrain", 1000000}};
  for (const std::string& name : procedural_scene_names()) {
    const LoadedScene& s = scene(name);
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.camera_from_file);
    const double count = double(s.mesh.triangle_count());
    EXPECT_GE(count, 0.9 * target.at(name)) << name;
    EXPECT_LE(count, 1.1 * target.at(name)) << name;
    EXPECT_NO_THROW(validate_mesh(s.mesh, name));
    EXPECT_GT(s.camera.vertical_fov_degrees, 10.f);
    EXPECT_LT(s.camera.vertical_fov_degrees, 120.f);
  }
}

TEST(ProceduralScenes, GenerationIsDeterministic) {
  for (const std::string& name : procedural_scene_names()) {
    const LoadedScene again = make_procedural_scene(name);
    const LoadedScene& first = scene(name);
    EXPECT_TRUE(again.mesh.positions == first.mesh.positions) << name;
    EXPECT_TRUE(again.mesh.indices == first.mesh.indices) << name;
    EXPECT_EQ(again.camera.eye, first.camera.eye) << name;
    EXPECT_EQ(again.camera.target, first.camera.target) << name;
  }
}

TEST(ProceduralScenes, HallIsClosedAroundItsCamera) {
  const LoadedScene& hall = scene("hall");
  EXPECT_TRUE(hall.mesh.bounds().contains(hall.camera.eye));
  // Rays in every direction from the eye hit the shell (or something inside it) within the hall's size.
  SplitMix64 rng(7);
  const float diagonal = length(hall.mesh.bounds().extent());
  for (int i = 0; i < 48; ++i) {
    const float z = rng.uniform(-1.f, 1.f), phi = rng.uniform(0.f, 2.f * std::numbers::pi_v<float>);
    const float r = std::sqrt(1.f - z * z);
    const Vec3f dir{r * std::cos(phi), r * std::sin(phi), z};
    const auto hit = brute_force_hit(hall.mesh, hall.camera.eye, dir);
    ASSERT_TRUE(hit.has_value()) << "ray " << i << " escaped the closed hall";
    EXPECT_LT(*hit, diagonal);
  }
}

TEST(ProceduralScenes, AtriumIsOpenToTheSkyAboveItsCamera) {
  const LoadedScene& atrium = scene("atrium");
  const BBox3f b = atrium.mesh.bounds();
  EXPECT_TRUE(b.contains(atrium.camera.eye));
  EXPECT_FALSE(brute_force_hit(atrium.mesh, atrium.camera.eye, {0.f, 1.f, 0.f}).has_value()) << "no open sky";
  EXPECT_TRUE(brute_force_hit(atrium.mesh, atrium.camera.eye, {0.f, -1.f, 0.f}).has_value()) << "no floor";
  EXPECT_TRUE(brute_force_hit(atrium.mesh, atrium.camera.eye, {1.f, 0.f, 0.f}).has_value()) << "no arcade";
  // Across the camera's image, some rays escape (sky) and most hit.
  int misses = 0;
  const std::vector<Vec3f> dirs = camera_directions(atrium.camera, 6, 5);
  for (const Vec3f& d : dirs) misses += brute_force_hit(atrium.mesh, atrium.camera.eye, d) ? 0 : 1;
  EXPECT_GT(misses, 0);
  EXPECT_LT(misses, int(dirs.size()) / 2);
}

TEST(ProceduralScenes, TerrainCameraIsAboveTheGroundFacingTheHorizon) {
  const LoadedScene& terrain = scene("terrain");
  const CameraPose& camera = terrain.camera;
  const auto below = brute_force_hit(terrain.mesh, camera.eye, {0.f, -1.f, 0.f});
  ASSERT_TRUE(below.has_value()) << "the camera is not above the ground";
  EXPECT_GT(*below, 5.0);
  EXPECT_FALSE(brute_force_hit(terrain.mesh, camera.eye, {0.f, 1.f, 0.f}).has_value());
  // Looking roughly horizontally: the top row of the image is sky, the bottom row is ground.
  const Vec3f forward = normalize(camera.target - camera.eye);
  EXPECT_LT(std::fabs(forward.y), 0.3f);
  const std::vector<Vec3f> dirs = camera_directions(camera, 3, 3);
  for (int x = 0; x < 3; ++x) {
    EXPECT_FALSE(brute_force_hit(terrain.mesh, camera.eye, dirs[size_t(x)]).has_value()) << "top row, x " << x;
    EXPECT_TRUE(brute_force_hit(terrain.mesh, camera.eye, dirs[size_t(6 + x)]).has_value()) << "bottom row, x " << x;
  }
}

TEST(ProceduralScenes, UnknownNameListsTheValidOnes) {
  try {
    make_procedural_scene("sponza");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("sponza"), std::string::npos) << message;
    for (const std::string& name : procedural_scene_names()) EXPECT_NE(message.find(name), std::string::npos) << message;
  }
}

TEST(ProceduralRandom, SplitMixAndNoiseAreReproducibleAndInRange) {
  SplitMix64 a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
  SplitMix64 u(1);
  double sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const float v = u.uniform();
    ASSERT_GE(v, 0.f);
    ASSERT_LT(v, 1.f);
    sum += v;
  }
  EXPECT_NEAR(sum / 10000, 0.5, 0.02);
  for (int i = 0; i < 1000; ++i) {
    const float x = float(i) * 0.37f - 100.f, z = float(i) * -0.21f + 50.f;
    const float n = fbm_2d(x, z, 5, 0.5f, 9);
    ASSERT_GE(n, -1.f);
    ASSERT_LE(n, 1.f);
    EXPECT_EQ(n, fbm_2d(x, z, 5, 0.5f, 9));
  }
  // Value noise interpolates its lattice: continuous across a lattice line.
  EXPECT_NEAR(value_noise_2d(2.9999f, 0.5f, 3), value_noise_2d(3.0001f, 0.5f, 3), 1e-3f);
}

}  // namespace
}  // namespace dacrt
