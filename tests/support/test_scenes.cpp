#include "support/test_scenes.h"

#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>

#include "scene/mesh_builders.h"

namespace dacrt::testing {
namespace {

Vec3f random_unit(std::mt19937_64& rng) {
  std::normal_distribution<float> normal;
  for (;;) {
    const Vec3f v{normal(rng), normal(rng), normal(rng)};
    const float len = length(v);
    if (len > 1e-6f) return v / len;
  }
}

Vec3f uniform_in(std::mt19937_64& rng, const BBox3f& box) {
  std::uniform_real_distribution<float> u(0.f, 1.f);
  return {box.lo.x + u(rng) * (box.hi.x - box.lo.x), box.lo.y + u(rng) * (box.hi.y - box.lo.y),
          box.lo.z + u(rng) * (box.hi.z - box.lo.z)};
}

Vec3f triangle_normal(const TriangleMesh& mesh, size_t tri) {
  return cross(mesh.vertex(tri, 1) - mesh.vertex(tri, 0), mesh.vertex(tri, 2) - mesh.vertex(tri, 0));
}

}  // namespace

TriangleMesh random_triangle_soup(uint64_t seed, size_t count, float size) {
  std::mt19937_64 rng(seed);
  TriangleMesh mesh;
  const BBox3f region{{-1, -1, -1}, {1, 1, 1}};
  for (size_t i = 0; i < count; ++i) {
    const Vec3f c = uniform_in(rng, region);
    mesh.add_triangle(c + random_unit(rng) * size, c + random_unit(rng) * size, c + random_unit(rng) * size);
  }
  return mesh;
}

TriangleMesh closed_shapes_scene(uint64_t seed, int shape_count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  TriangleMesh mesh;
  for (int i = 0; i < shape_count; ++i) {
    const Vec3f c = uniform_in(rng, BBox3f{{-1, -1, -1}, {1, 1, 1}});
    const float r = 0.05f + 0.25f * u(rng);
    if (i % 2 == 0) {
      mesh.append(make_icosphere(c, r, 2 + i % 2));
    } else {
      mesh.append(make_box(BBox3f{c - Vec3f{r, r * 0.7f, r * 1.3f}, c + Vec3f{r, r * 0.7f, r * 1.3f}}, 1 + i % 3));
    }
  }
  return mesh;
}

TriangleMesh open_room_scene(uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  TriangleMesh mesh;
  auto quad = [&](Vec3f a, Vec3f b, Vec3f c, Vec3f d) {
    mesh.add_triangle(a, b, c);
    mesh.add_triangle(a, c, d);
  };
  // Floor y = 0 and ceiling y = 2, walls x = +-2 and z = -2: axis-aligned planes; z = +2 stays open.
  quad({-2, 0, -2}, {2, 0, -2}, {2, 0, 2}, {-2, 0, 2});
  quad({-2, 2, -2}, {-2, 2, 2}, {2, 2, 2}, {2, 2, -2});
  quad({-2, 0, -2}, {-2, 2, -2}, {2, 2, -2}, {2, 0, -2});
  quad({-2, 0, -2}, {-2, 0, 2}, {-2, 2, 2}, {-2, 2, -2});
  quad({2, 0, -2}, {2, 2, -2}, {2, 2, 2}, {2, 0, 2});
  for (int i = 0; i < 40; ++i) {
    const Vec3f c{-1.7f + 3.4f * u(rng), 0.f, -1.7f + 3.4f * u(rng)};
    const float s = 0.05f + 0.2f * u(rng), h = 0.1f + 1.5f * u(rng);
    mesh.append(make_box(BBox3f{{c.x - s, 0.f, c.z - s}, {c.x + s, h, c.z + s}}, 2));
  }
  return mesh;
}

RayStream camera_rays(const Vec3f& eye, const Vec3f& target, int width, int height, float fov_degrees) {
  const Vec3f forward = normalize(target - eye);
  const Vec3f world_up = std::fabs(forward.y) > 0.99f ? Vec3f{0, 0, 1} : Vec3f{0, 1, 0};
  const Vec3f right = normalize(cross(forward, world_up));
  const Vec3f up = cross(right, forward);
  const float scale = std::tan(fov_degrees * 3.14159265f / 360.f);
  RayStream rays;
  rays.reserve(size_t(width) * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float px = (2.f * (x + 0.5f) / width - 1.f) * scale * float(width) / float(height);
      const float py = (1.f - 2.f * (y + 0.5f) / height) * scale;
      rays.push_back(eye, normalize(forward + right * px + up * py));
    }
  }
  return rays;
}

RayStream random_rays(uint64_t seed, size_t count, const BBox3f& region) {
  std::mt19937_64 rng(seed);
  RayStream rays;
  rays.reserve(count);
  for (size_t i = 0; i < count; ++i) rays.push_back(uniform_in(rng, region), random_unit(rng));
  return rays;
}

RayStream rays_leaving_surfaces(uint64_t seed, const RayStream& primary, const HitStream& hits,
                                const TriangleMesh& mesh) {
  std::mt19937_64 rng(seed);
  RayStream rays;
  for (size_t i = 0; i < primary.size(); ++i) {
    if (!hits.hit(i)) continue;
    Vec3f n = normalize(triangle_normal(mesh, hits.prim[i]));
    if (dot(n, primary.direction(i)) > 0) n = -n;
    const Vec3f p = primary.origin(i) + primary.direction(i) * hits.t[i];
    Vec3f d = random_unit(rng);
    if (dot(d, n) < 0) d = -d;
    // A small offset along the normal; tests of self-intersection robustness live with the ray generators.
    rays.push_back(p + n * (1e-4f * (1.f + max_abs_component(p))), d);
  }
  return rays;
}

HitStream trace_with(const std::string& method, const TriangleMesh& mesh, const RayStream& rays,
                     const TracerOptions& options, bool keep_mechanisms, TraceStats* stats) {
  auto tracer = make_tracer(method, options, keep_mechanisms);
  tracer->set_scene(mesh);
  HitStream hits;
  const TraceStats s = tracer->trace_closest(rays, hits);
  if (stats) *stats = s;
  return hits;
}

HitComparison compare_hits(const HitStream& expected, const HitStream& actual) {
  HitComparison c;
  c.rays = expected.size();
  if (actual.size() != expected.size()) {
    c.mismatches = expected.size();
    c.first_mismatch = "different stream sizes";
    return c;
  }
  for (size_t i = 0; i < expected.size(); ++i) {
    const bool same_t = expected.t[i] == actual.t[i];
    if (expected.prim[i] == actual.prim[i] && same_t) continue;
    if (same_t && expected.hit(i) && actual.hit(i)) { ++c.ties; continue; }
    if (c.mismatches++ == 0) {
      std::ostringstream msg;
      msg << "ray " << i << ": expected prim " << expected.prim[i] << " t " << expected.t[i] << ", got prim "
          << actual.prim[i] << " t " << actual.t[i];
      c.first_mismatch = msg.str();
    }
  }
  return c;
}

std::string shared_scenes_dir() {
  const std::string dir = DACRT_SHARED_SCENES_DIR;
  return std::filesystem::is_directory(dir) ? dir : std::string();
}

}  // namespace dacrt::testing
