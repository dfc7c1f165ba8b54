#pragma once
// Hand-built RenderScenes with known answers, and the statistics the renderer tests judge images by: the
// mean radiance of a region with its standard error from the pixels' sample variance (every pixel's samples
// use their own random numbers, so pixel values are independent), and a two-image z-test.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "math/affine3.h"
#include "render/renderer.h"
#include "scene/mesh_builders.h"
#include "scene/render_scene.h"

namespace dacrt::render_testing {

/// A Lambertian material in glTF terms: metallic 0, roughness 1 and ior 1, for which the dielectric layer's
/// Fresnel term is exactly 0 (no specular lobe), so the albedo is the base colour at every angle.
inline Material lambert(float albedo, float emission = 0.f) {
  Material m;
  m.name = "lambert";
  m.base_color[0] = m.base_color[1] = m.base_color[2] = albedo;
  m.metallic = 0.f;
  m.roughness = 1.f;
  m.ior = 1.f;
  m.emissive[0] = m.emissive[1] = m.emissive[2] = emission;
  return m;
}

/// The mesh with one material everywhere and per-vertex normals averaged from the faces (or none).
inline RenderScene scene_of(const TriangleMesh& mesh, const Material& material, bool smooth_normals = false) {
  RenderScene s;
  s.name = "test";
  s.source = "test";
  s.mesh = mesh;
  s.materials = {material};
  s.triangle_material.assign(mesh.triangle_count(), 0);
  if (smooth_normals) {
    s.normals.assign(mesh.positions.size(), Vec3f{});
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      const Vec3f a = mesh.vertex(t, 0), b = mesh.vertex(t, 1), c = mesh.vertex(t, 2);
      const Vec3f n = cross(b - a, c - a);
      for (int k = 0; k < 3; ++k) s.normals[mesh.indices[3 * t + k]] += n;
    }
    for (Vec3f& n : s.normals) n = normalize(n);
  }
  return s;
}

/// Appends `mesh` with a new material (flat: without normals of its own, so the scene must have none).
inline void add_part(RenderScene& s, const TriangleMesh& mesh, const Material& material) {
  const uint32_t m = static_cast<uint32_t>(s.materials.size());
  s.materials.push_back(material);
  s.mesh.append(mesh);
  s.triangle_material.resize(s.mesh.triangle_count(), m);
  if (!s.uvs.empty()) s.uvs.resize(2 * s.mesh.positions.size(), 0.f);
}

/// A fresh folder under the system's temporary folder, removed with its contents at the end of the test.
class TempFolder {
 public:
  TempFolder()
      : path_(std::filesystem::temp_directory_path() / ("dacrt-render-test-" + std::to_string(std::random_device{}()))) {
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// A quad a-b-c-d (counter-clockwise seen from its front) as two triangles with UVs (0,0) (1,0) (1,1) (0,1).
inline TriangleMesh quad(const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d) {
  TriangleMesh m;
  m.positions = {a, b, c, d};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

inline RenderSettings small_settings(int size = 32, int spp = 4, int bounces = 4) {
  RenderSettings s;
  s.width = size;
  s.height = size;
  s.spp = spp;
  s.bounces = bounces;
  s.method = "ours";
  s.seed = 7;
  s.threads = 1;
  return s;
}

/// Mean over a pixel rectangle of one channel (or, with channel -1, of the RGB average), with its standard error.
struct RegionMean {
  double mean = 0, standard_error = 0;
  size_t pixels = 0;
};
inline RegionMean region_mean(const ImageRGBA& img, int x0 = 0, int y0 = 0, int x1 = -1, int y1 = -1, int channel = -1) {
  if (x1 < 0) x1 = img.width;
  if (y1 < 0) y1 = img.height;
  double sum = 0, sum2 = 0;
  size_t n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const float* p = img.at(x, y);
      const double v = channel < 0 ? (double(p[0]) + p[1] + p[2]) / 3.0 : double(p[channel]);
      sum += v;
      sum2 += v * v;
      ++n;
    }
  }
  RegionMean r;
  r.pixels = n;
  r.mean = sum / double(n);
  const double var = n > 1 ? std::max(0.0, (sum2 - sum * sum / double(n)) / double(n - 1)) : 0.0;
  r.standard_error = std::sqrt(var / double(n));
  return r;
}

/// z of the difference of two independent region means.
inline double z_score(const RegionMean& a, const RegionMean& b) {
  const double se = std::sqrt(a.standard_error * a.standard_error + b.standard_error * b.standard_error);
  if (se == 0.0) return a.mean == b.mean ? 0.0 : INFINITY;
  return (a.mean - b.mean) / se;
}

inline bool bit_identical(const ImageRGBA& a, const ImageRGBA& b) {
  return a.width == b.width && a.height == b.height && a.pixels == b.pixels;
}

inline size_t nonfinite_values(const ImageRGBA& img) {
  size_t n = 0;
  for (float v : img.pixels) n += !std::isfinite(v);
  return n;
}

/// A camera inside or in front of the scene.
inline CameraPose look(const Vec3f& eye, const Vec3f& target, float fov = 45.f, const Vec3f& up = {0.f, 1.f, 0.f}) {
  CameraPose c;
  c.eye = eye;
  c.target = target;
  c.up = up;
  c.vertical_fov_degrees = fov;
  return c;
}

/// Every stage at once: the Cornell box plus a glass ball, a rough metal ball, a BLEND sheet with a textured
/// alpha, a normal-mapped textured floor patch, a spot light and a sky. For determinism checks that must
/// cover every code path of the integrator.
inline RenderScene kitchen_sink_scene(const RenderScene& cornell) {
  RenderScene s = cornell;
  // Parts get area-weighted vertex normals of their own and, optionally, UVs for their first four vertices.
  const auto add_with_flat_normals = [&](const TriangleMesh& mesh, const Material& m, const float* uv4 = nullptr) {
    const size_t first = s.mesh.positions.size();
    add_part(s, mesh, m);
    const RenderScene part = scene_of(mesh, m, true);
    s.normals.insert(s.normals.end(), part.normals.begin(), part.normals.end());
    s.uvs.resize(2 * s.mesh.positions.size(), 0.f);
    if (uv4) {
      for (size_t k = 0; k < 8; ++k) s.uvs[first * 2 + k] = uv4[k];
    }
  };
  if (s.uvs.empty()) s.uvs.assign(2 * s.mesh.positions.size(), 0.f);
  Material glass;
  glass.metallic = 0.f;
  glass.roughness = 0.05f;
  glass.transmission = 1.f;
  add_with_flat_normals(make_icosphere({-0.4f, 0.4f, 0.3f}, 0.3f, 2), glass);
  Material metal;
  metal.metallic = 1.f;
  metal.roughness = 0.3f;
  metal.base_color[0] = 0.9f;
  metal.base_color[1] = 0.6f;
  metal.base_color[2] = 0.3f;
  add_with_flat_normals(make_icosphere({0.45f, 0.3f, 0.4f}, 0.25f, 2), metal);
  ImageRGBA checker(2, 2);
  checker.pixels = {1.f, 0.2f, 0.2f, 0.1f, 0.2f, 1.f, 0.2f, 0.9f, 0.2f, 0.2f, 1.f, 0.9f, 1.f, 1.f, 1.f, 0.1f};
  ImageRGBA bumps(2, 1);
  bumps.pixels = {0.8f, 0.5f, 0.8f, 1.f, 0.2f, 0.5f, 0.8f, 1.f};
  const int checker_index = int(s.textures.size());
  s.textures.push_back(checker);
  s.textures.push_back(bumps);
  Material sheet = lambert(0.8f);
  sheet.ior = 1.5f;
  sheet.alpha_mode = AlphaMode::blend;
  sheet.base_color_texture.texture = checker_index;
  sheet.normal_texture.texture = checker_index + 1;
  sheet.double_sided = true;
  const float uv4[8] = {0.f, 0.f, 2.f, 0.f, 2.f, 2.f, 0.f, 2.f};
  add_with_flat_normals(quad({-0.6f, 1.2f, -0.2f}, {0.6f, 1.2f, -0.2f}, {0.6f, 1.2f, 0.6f}, {-0.6f, 1.2f, 0.6f}), sheet, uv4);
  Material leaf = lambert(0.5f);
  leaf.alpha_mode = AlphaMode::mask;
  leaf.base_color_texture.texture = checker_index;
  add_with_flat_normals(quad({-0.9f, 0.05f, -0.9f}, {-0.1f, 0.05f, -0.9f}, {-0.1f, 0.9f, -0.9f}, {-0.9f, 0.9f, -0.9f}), leaf, uv4);
  PunctualLight spot;
  spot.type = PunctualLight::Type::spot;
  spot.position = {0.5f, 1.8f, 0.5f};
  spot.direction = {-0.3f, -1.f, -0.2f};
  spot.intensity = 3.f;
  spot.outer_cone_angle = 0.6f;
  s.lights.push_back(spot);
  return s;
}

}  // namespace dacrt::render_testing
