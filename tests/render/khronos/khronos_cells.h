#pragma once
// Judging the Khronos glTF test-pattern models automatically: the cells of a model (its "Test" and "Sample
// pass" patches) are found in its own geometry (connected triangle components of a material, world space),
// projected into the rendered image with the camera's pinhole model, and compared by their mean colour and
// their shares of green and of red pixels (the models' pass marks are green checks, their failures red crosses).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

#include "math/bbox.h"
#include "render/renderer.h"
#include "scene/gltf_render_scene_loader.h"
#include "scene/render_scene.h"

namespace dacrt::khronos_testing {

/// ../shared/scenes/khronos/<model>/<model>.gltf, or "" when the shared folder is absent.
inline std::string model_path(const std::string& model) {
  const std::string path = std::string(DACRT_SHARED_SCENES_DIR) + "/khronos/" + model + "/" + model + ".gltf";
  return std::filesystem::exists(path) ? path : "";
}

#define DACRT_LOAD_KHRONOS_MODEL_OR_SKIP(model, scene)                                                    \
  const std::string scene##_path = ::dacrt::khronos_testing::model_path(model);                          \
  if (scene##_path.empty()) GTEST_SKIP() << "../shared/scenes/khronos/" model " is absent (no shared scenes)"; \
  const ::dacrt::RenderScene scene = ::dacrt::load_render_scene(scene##_path)

inline int material_named(const RenderScene& scene, const std::string& name) {
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    if (scene.materials[m].name == name) return int(m);
  }
  ADD_FAILURE() << "no material '" << name << "' in " << scene.source;
  return -1;
}

/// The world-space vertices of each connected component (triangles sharing a vertex, or a position) of the
/// triangles of material `material`, in the order of their first triangle.
inline std::vector<std::vector<Vec3f>> component_vertices(const RenderScene& scene, int material) {
  const size_t vertices = scene.mesh.positions.size();
  std::vector<uint32_t> parent(vertices);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<size_t> triangles;
  for (size_t t = 0; t < scene.mesh.triangle_count(); ++t) {
    if (int(scene.triangle_material[t]) != material) continue;
    triangles.push_back(t);
    const uint32_t* idx = &scene.mesh.indices[3 * t];
    parent[find(idx[1])] = find(idx[0]);
    parent[find(idx[2])] = find(idx[0]);
  }
  // Vertices at the same position (a quad's corners split by attributes) join too.
  std::vector<uint32_t> used;
  for (size_t t : triangles)
    for (int k = 0; k < 3; ++k) used.push_back(scene.mesh.indices[3 * t + size_t(k)]);
  std::sort(used.begin(), used.end(), [&](uint32_t a, uint32_t b) {
    const Vec3f &p = scene.mesh.positions[a], &q = scene.mesh.positions[b];
    return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
  });
  for (size_t i = 1; i < used.size(); ++i) {
    if (scene.mesh.positions[used[i]] == scene.mesh.positions[used[i - 1]]) parent[find(used[i])] = find(used[i - 1]);
  }
  std::vector<uint32_t> roots;
  std::vector<std::vector<Vec3f>> parts;
  for (size_t t : triangles) {
    const uint32_t root = find(scene.mesh.indices[3 * t]);
    auto at = std::find(roots.begin(), roots.end(), root);
    if (at == roots.end()) {
      roots.push_back(root);
      parts.emplace_back();
      at = roots.end() - 1;
    }
    std::vector<Vec3f>& part = parts[size_t(at - roots.begin())];
    for (int k = 0; k < 3; ++k) part.push_back(scene.mesh.vertex(t, k));
  }
  return parts;
}

/// World-space bounds of each component of component_vertices().
inline std::vector<BBox3f> components_of(const RenderScene& scene, int material) {
  std::vector<BBox3f> boxes;
  for (const std::vector<Vec3f>& part : component_vertices(scene, material)) {
    BBox3f& box = boxes.emplace_back();
    for (const Vec3f& p : part) box.extend(p);
  }
  return boxes;
}

/// The bounds of the UVs (TEXCOORD_0) of the material's triangles, as (u, v) in x and y.
inline BBox3f uv_bounds_of(const RenderScene& scene, int material) {
  BBox3f box;
  for (size_t t = 0; t < scene.mesh.triangle_count(); ++t) {
    if (int(scene.triangle_material[t]) != material) continue;
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = scene.mesh.indices[3 * t + size_t(k)];
      box.extend(Vec3f{scene.uvs[2 * v], scene.uvs[2 * v + 1], 0.f});
    }
  }
  return box;
}

/// A camera on the +z side of the box looking down -z at its centre, framing its x-y extent (the test
/// patterns face +z), up +y.
inline CameraPose front_camera(const BBox3f& box, int width, int height, float fov = 30.f, float margin = 1.05f) {
  const Vec3f centre = (box.lo + box.hi) * 0.5f;
  const Vec3f extent = box.hi - box.lo;
  const float half = 0.5f * std::max(extent.y, extent.x * float(height) / float(width)) * margin;
  const float distance = half / std::tan(fov * 3.14159265f / 360.f);
  CameraPose pose;
  pose.eye = {centre.x, centre.y, box.hi.z + distance};
  pose.target = centre;
  pose.vertical_fov_degrees = fov;
  return pose;
}

/// A pixel rectangle [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int area() const { return std::max(0, x1 - x0) * std::max(0, y1 - y0); }
};

/// The film position of a world point, as PinholeCamera maps film to directions (render/camera.h).
inline bool project(const CameraPose& pose, int width, int height, const Vec3f& p, float& x, float& y) {
  const Vec3f forward = normalize(pose.target - pose.eye);
  const Vec3f right = normalize(cross(forward, pose.up));
  const Vec3f up = cross(right, forward);
  const float half_h = std::tan(pose.vertical_fov_degrees * 3.14159265f / 360.f);
  const float half_w = half_h * float(width) / float(height);
  const Vec3f d = p - pose.eye;
  const float depth = dot(d, forward);
  if (!(depth > 0.f)) return false;
  const float sx = dot(d, right) / depth / half_w, sy = dot(d, up) / depth / half_h;
  x = (sx + 1.f) * 0.5f * float(width);
  y = (1.f - sy) * 0.5f * float(height);
  return true;
}

/// The pixels inside the projection of the box's 8 corners, shrunk by `inset` of its size on each side (so
/// that the cell's border and the silhouette's partial pixels stay out).
inline PixelRect cell_pixels(const CameraPose& pose, int width, int height, const BBox3f& box, float inset = 0.1f) {
  float lo_x = 1e30f, lo_y = 1e30f, hi_x = -1e30f, hi_y = -1e30f;
  for (int c = 0; c < 8; ++c) {
    const Vec3f p{(c & 1) ? box.hi.x : box.lo.x, (c & 2) ? box.hi.y : box.lo.y, (c & 4) ? box.hi.z : box.lo.z};
    float x, y;
    if (!project(pose, width, height, p, x, y)) continue;
    lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
  }
  const float dx = (hi_x - lo_x) * inset, dy = (hi_y - lo_y) * inset;
  PixelRect r;
  r.x0 = std::clamp(int(std::ceil(lo_x + dx)), 0, width);
  r.x1 = std::clamp(int(std::floor(hi_x - dx)), 0, width);
  r.y0 = std::clamp(int(std::ceil(lo_y + dy)), 0, height);
  r.y1 = std::clamp(int(std::floor(hi_y - dy)), 0, height);
  return r;
}

/// A pixel is green (a check mark) when G dominates R and B, red (a cross) when R dominates G and B.
inline bool is_green(const float* p) { return p[1] > 0.05f && p[1] > 1.5f * p[0] && p[1] > 1.5f * p[2]; }
inline bool is_red(const float* p) { return p[0] > 0.05f && p[0] > 1.5f * p[1] && p[0] > 1.5f * p[2]; }

struct CellLook {
  double mean[3] = {0, 0, 0};
  double green = 0, red = 0;  ///< shares of the cell's pixels
  int pixels = 0;
};

inline CellLook look_of(const ImageRGBA& image, const PixelRect& r) {
  CellLook look;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const float* p = image.at(x, y);
      for (int c = 0; c < 3; ++c) look.mean[c] += p[c];
      look.green += is_green(p);
      look.red += is_red(p);
      ++look.pixels;
    }
  if (look.pixels > 0) {
    for (double& m : look.mean) m /= look.pixels;
    look.green /= look.pixels;
    look.red /= look.pixels;
  }
  return look;
}

inline std::string describe(const CellLook& l) {
  char text[160];
  std::snprintf(text, sizeof text, "mean (%.3f, %.3f, %.3f), green %.0f%%, red %.0f%% of %d px", l.mean[0], l.mean[1],
                l.mean[2], 100 * l.green, 100 * l.red, l.pixels);
  return text;
}

/// The test cell looks like the pass cell: each mean channel within `colour_tolerance` (relative to the
/// brightest channel of the pass cell), and the green and red shares within `share_tolerance`.
inline void expect_cell_like(const ImageRGBA& image, const PixelRect& test, const PixelRect& pass,
                             const std::string& what, double colour_tolerance = 0.15, double share_tolerance = 0.12) {
  ASSERT_GT(test.area(), 20) << what << ": the test cell covers too few pixels";
  ASSERT_GT(pass.area(), 20) << what << ": the pass cell covers too few pixels";
  const CellLook t = look_of(image, test), p = look_of(image, pass);
  const double scale = std::max({p.mean[0], p.mean[1], p.mean[2], 1e-3});
  const std::string both = what + ": test " + describe(t) + "; pass " + describe(p);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(t.mean[c] / scale, p.mean[c] / scale, colour_tolerance) << both;
  EXPECT_NEAR(t.green, p.green, share_tolerance) << both;
  EXPECT_NEAR(t.red, p.red, share_tolerance) << both;
}

/// A small render of `scene` for judging cells: a white sky, `spp` samples, one thread, with AOVs. The cells
/// are judged on the albedo AOV (first-hit base colour x texture x COLOR_0, after culling and cut-outs), which
/// is what the patterns encode: the lit image also carries shading that differs between cells (the
/// single-sided row's wrong-way face, invisible to the camera, still shadows the patch behind it from the sky).
inline RenderSettings cell_settings(int width, int height, int spp, const CameraPose& pose,
                                    const std::string& method = "ours") {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.spp = spp;
  s.bounces = 1;
  s.method = method;
  s.seed = 11;
  s.threads = 1;
  s.environment = {1.f, 1.f, 1.f};
  s.camera_pose = pose;
  s.aovs = true;
  return s;
}

}  // namespace dacrt::khronos_testing
