#include "scene/mesh_builders.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace dacrt {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
// Far below 2^32 vertices, so index arithmetic never wraps, and small enough to refuse absurd requests early.
constexpr int64_t kMaxTriangles = int64_t{1} << 28;

void require(bool condition, const char* builder, const std::string& what) {
  if (!condition) throw std::invalid_argument(std::string(builder) + ": " + what);
}

void require_count(int value, int minimum, const char* builder, const char* name) {
  if (value < minimum) {
    std::ostringstream msg;
    msg << name << " = " << value << " but must be at least " << minimum;
    require(false, builder, msg.str());
  }
}

void require_positive(float value, const char* builder, const char* name) {
  if (!(std::isfinite(value) && value > 0.f)) {
    std::ostringstream msg;
    msg << name << " = " << value << " but must be finite and positive";
    require(false, builder, msg.str());
  }
}

void require_triangle_budget(int64_t triangles, const char* builder) {
  if (triangles > kMaxTriangles) {
    std::ostringstream msg;
    msg << "would make " << triangles << " triangles, more than the limit of " << kMaxTriangles;
    require(false, builder, msg.str());
  }
}

void add_indexed(TriangleMesh& mesh, uint32_t a, uint32_t b, uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

/// Two unit vectors e1, e2 with e1 x e2 = axis (unit), so that (e1, e2, axis) is right-handed.
void orthonormal_frame(const Vec3f& axis, Vec3f& e1, Vec3f& e2) {
  // Cross with the coordinate axis least aligned with `axis`, which keeps the product well conditioned.
  const Vec3f helper = std::fabs(axis.x) < 0.6f ? Vec3f{1.f, 0.f, 0.f}
                       : std::fabs(axis.y) < 0.6f ? Vec3f{0.f, 1.f, 0.f}
                                                  : Vec3f{0.f, 0.f, 1.f};
  e1 = normalize(cross(axis, helper));
  e2 = cross(axis, e1);
}

/// Reverses every triangle when the mesh encloses negative volume. The builders whose orientation is set by
/// caller data (profile direction) use this instead of reasoning about each case.
void orient_outward(TriangleMesh& mesh) {
  if (signed_volume_times_six(mesh) >= 0.0) return;
  for (size_t i = 0; i < mesh.indices.size(); i += 3) std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
}

/// Stitches `ring_count` rings of `ring_size` vertices each (ring r starts at first + r * ring_size) into a
/// band of quads; `wrap` also joins each ring's last vertex to its first.
void stitch_rings(TriangleMesh& mesh, uint32_t first, int ring_count, int ring_size, bool wrap) {
  const int spans = wrap ? ring_size : ring_size - 1;
  for (int r = 0; r + 1 < ring_count; ++r) {
    for (int s = 0; s < spans; ++s) {
      const uint32_t a = first + r * ring_size + s;
      const uint32_t b = first + r * ring_size + (s + 1) % ring_size;
      const uint32_t c = b + ring_size, d = a + ring_size;
      add_indexed(mesh, a, b, c);
      add_indexed(mesh, a, c, d);
    }
  }
}

/// Closes a ring of `ring_size` vertices starting at `first` with a fan around a new vertex at `center`;
/// `reverse` picks the fan's winding.
void cap_ring(TriangleMesh& mesh, uint32_t first, int ring_size, const Vec3f& center, bool reverse) {
  const auto hub = static_cast<uint32_t>(mesh.positions.size());
  mesh.positions.push_back(center);
  for (int s = 0; s < ring_size; ++s) {
    const uint32_t a = first + s, b = first + (s + 1) % ring_size;
    if (reverse) add_indexed(mesh, hub, b, a);
    else add_indexed(mesh, hub, a, b);
  }
}

}  // namespace

TriangleMesh make_box(const BBox3f& box, int subdivisions) {
  require(!box.empty() && is_finite(box.lo) && is_finite(box.hi), "make_box", "the box is empty or not finite");
  require_count(subdivisions, 1, "make_box", "subdivisions");
  require_triangle_budget(12 * int64_t{subdivisions} * subdivisions, "make_box");
  const int n = subdivisions;
  TriangleMesh mesh;
  // Vertices on the box's edges belong to two or three faces: one lattice point (i, j, k) in [0, n]^3 names each.
  std::unordered_map<uint64_t, uint32_t> lattice;
  lattice.reserve(static_cast<size_t>(6) * (n + 1) * (n + 1));
  const Vec3f extent = box.extent();
  auto vertex = [&](int i, int j, int k) {
    const uint64_t key = (uint64_t(i) * (n + 1) + j) * (n + 1) + k;
    auto [it, inserted] = lattice.try_emplace(key, static_cast<uint32_t>(mesh.positions.size()));
    if (inserted) {
      // Exact bounds at the ends (i == n gives hi, not lo + extent * 1 with rounding).
      auto coord = [&](int axis, int step) {
        return step == n ? box.hi[axis] : box.lo[axis] + extent[axis] * (float(step) / float(n));
      };
      mesh.positions.push_back({coord(0, i), coord(1, j), coord(2, k)});
    }
    return it->second;
  };
  mesh.indices.reserve(static_cast<size_t>(36) * n * n);
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      // (axis+1, axis+2) is the cyclic pair whose cross product is +axis; swapping it on the low side makes
      // du x dv point outward there too.
      const int b = (axis + 1) % 3, c = (axis + 2) % 3;
      const int u = side == 1 ? b : c, v = side == 1 ? c : b;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          auto corner = [&](int di, int dj) {
            int l[3];
            l[axis] = side * n;
            l[u] = i + di;
            l[v] = j + dj;
            return vertex(l[0], l[1], l[2]);
          };
          const uint32_t p00 = corner(0, 0), p10 = corner(1, 0), p11 = corner(1, 1), p01 = corner(0, 1);
          add_indexed(mesh, p00, p10, p11);
          add_indexed(mesh, p00, p11, p01);
        }
      }
    }
  }
  return mesh;
}

TriangleMesh make_uv_sphere(const Vec3f& center, float radius, int rings, int segments) {
  require(is_finite(center), "make_uv_sphere", "the centre is not finite");
  require_positive(radius, "make_uv_sphere", "radius");
  require_count(rings, 2, "make_uv_sphere", "rings");
  require_count(segments, 3, "make_uv_sphere", "segments");
  require_triangle_budget(2 * int64_t{segments} * (rings - 1), "make_uv_sphere");
  TriangleMesh mesh;
  mesh.positions.reserve(static_cast<size_t>(segments) * (rings - 1) + 2);
  // Latitude circles k = 1 .. rings-1 at polar angle theta = pi k / rings; longitude phi runs from +x to +z so
  // that d/dphi x d/dtheta is the outward normal.
  for (int k = 1; k < rings; ++k) {
    const float theta = kPi * float(k) / float(rings);
    for (int s = 0; s < segments; ++s) {
      const float phi = 2.f * kPi * float(s) / float(segments);
      mesh.positions.push_back(center + Vec3f{std::sin(theta) * std::cos(phi), std::cos(theta),
                                              std::sin(theta) * std::sin(phi)} * radius);
    }
  }
  stitch_rings(mesh, 0, rings - 1, segments, true);
  cap_ring(mesh, 0, segments, center + Vec3f{0.f, radius, 0.f}, true);
  cap_ring(mesh, static_cast<uint32_t>((rings - 2) * segments), segments, center - Vec3f{0.f, radius, 0.f}, false);
  return mesh;
}

TriangleMesh make_icosphere(const Vec3f& center, float radius, int subdivisions) {
  require(is_finite(center), "make_icosphere", "the centre is not finite");
  require_positive(radius, "make_icosphere", "radius");
  require(subdivisions >= 0 && subdivisions <= 8, "make_icosphere",
          "subdivisions = " + std::to_string(subdivisions) + " but must be in 0..8");
  // The icosahedron's 12 vertices are the cyclic permutations of (0, +-1, +-phi).
  const float g = (1.f + std::sqrt(5.f)) / 2.f;
  std::vector<Vec3f> unit = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                             {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (Vec3f& p : unit) p = normalize(p);
  std::vector<uint32_t> faces = {0, 11, 5, 0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                                 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,  3, 9,  4, 3, 4,  2, 3, 2, 6, 3,
                                 6, 8,  3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2,  10, 8, 6, 7, 9, 8, 1};
  // Whatever the table's convention, make each face wind outward (its normal along its centroid).
  for (size_t f = 0; f < faces.size(); f += 3) {
    const Vec3f a = unit[faces[f]], b = unit[faces[f + 1]], c = unit[faces[f + 2]];
    if (dot(cross(b - a, c - a), a + b + c) < 0.f) std::swap(faces[f + 1], faces[f + 2]);
  }
  for (int level = 0; level < subdivisions; ++level) {
    // Each edge's midpoint is created once and shared by the two faces on that edge.
    std::unordered_map<uint64_t, uint32_t> midpoints;
    midpoints.reserve(faces.size());
    auto midpoint = [&](uint32_t a, uint32_t b) {
      const uint64_t key = a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a);
      auto [it, inserted] = midpoints.try_emplace(key, static_cast<uint32_t>(unit.size()));
      if (inserted) unit.push_back(normalize(unit[a] + unit[b]));
      return it->second;
    };
    std::vector<uint32_t> finer;
    finer.reserve(faces.size() * 4);
    for (size_t f = 0; f < faces.size(); f += 3) {
      const uint32_t a = faces[f], b = faces[f + 1], c = faces[f + 2];
      const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      // The four children keep the parent's winding.
      finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    faces = std::move(finer);
  }
  TriangleMesh mesh;
  mesh.positions.reserve(unit.size());
  for (const Vec3f& p : unit) mesh.positions.push_back(center + p * radius);
  mesh.indices = std::move(faces);
  return mesh;
}

TriangleMesh make_cylinder(const Vec3f& base, const Vec3f& top, float radius, int segments, int height_segments) {
  require(is_finite(base) && is_finite(top) && length(top - base) > 0.f, "make_cylinder",
          "base and top must be finite, distinct points");
  require_positive(radius, "make_cylinder", "radius");
  require_count(segments, 3, "make_cylinder", "segments");
  require_count(height_segments, 1, "make_cylinder", "height_segments");
  require_triangle_budget(2 * int64_t{segments} * (height_segments + 1), "make_cylinder");
  Vec3f e1, e2;
  orthonormal_frame(normalize(top - base), e1, e2);
  TriangleMesh mesh;
  for (int h = 0; h <= height_segments; ++h) {
    const Vec3f ring_center = h == height_segments ? top : base + (top - base) * (float(h) / float(height_segments));
    for (int s = 0; s < segments; ++s) {
      const float phi = 2.f * kPi * float(s) / float(segments);
      mesh.positions.push_back(ring_center + (e1 * std::cos(phi) + e2 * std::sin(phi)) * radius);
    }
  }
  // With phi turning from e1 to e2, d/dphi x axis is the outward radial direction.
  stitch_rings(mesh, 0, height_segments + 1, segments, true);
  cap_ring(mesh, 0, segments, base, true);
  cap_ring(mesh, static_cast<uint32_t>(height_segments * segments), segments, top, false);
  return mesh;
}

TriangleMesh make_cone(const Vec3f& base, const Vec3f& apex, float radius, int segments) {
  require(is_finite(base) && is_finite(apex) && length(apex - base) > 0.f, "make_cone",
          "base and apex must be finite, distinct points");
  require_positive(radius, "make_cone", "radius");
  require_count(segments, 3, "make_cone", "segments");
  require_triangle_budget(2 * int64_t{segments}, "make_cone");
  Vec3f e1, e2;
  orthonormal_frame(normalize(apex - base), e1, e2);
  TriangleMesh mesh;
  for (int s = 0; s < segments; ++s) {
    const float phi = 2.f * kPi * float(s) / float(segments);
    mesh.positions.push_back(base + (e1 * std::cos(phi) + e2 * std::sin(phi)) * radius);
  }
  cap_ring(mesh, 0, segments, apex, false);
  cap_ring(mesh, 0, segments, base, true);
  return mesh;
}

TriangleMesh make_torus(const Vec3f& center, float major_radius, float minor_radius, int major_segments,
                        int minor_segments) {
  require(is_finite(center), "make_torus", "the centre is not finite");
  require_positive(major_radius, "make_torus", "major_radius");
  require_positive(minor_radius, "make_torus", "minor_radius");
  require(minor_radius < major_radius, "make_torus", "minor_radius must be smaller than major_radius");
  require_count(major_segments, 3, "make_torus", "major_segments");
  require_count(minor_segments, 3, "make_torus", "minor_segments");
  require_triangle_budget(2 * int64_t{major_segments} * minor_segments, "make_torus");
  TriangleMesh mesh;
  for (int i = 0; i < major_segments; ++i) {
    const float theta = 2.f * kPi * float(i) / float(major_segments);
    for (int j = 0; j < minor_segments; ++j) {
      const float phi = 2.f * kPi * float(j) / float(minor_segments);
      const float r = major_radius + minor_radius * std::cos(phi);
      mesh.positions.push_back(center + Vec3f{r * std::cos(theta), minor_radius * std::sin(phi), r * std::sin(theta)});
    }
  }
  // Rings are the tube's cross-sections; d/dphi x d/dtheta points away from the tube's core.
  stitch_rings(mesh, 0, major_segments, minor_segments, true);
  for (int j = 0; j < minor_segments; ++j) {  // close the last cross-section onto the first
    const uint32_t a = (major_segments - 1) * minor_segments + j, b = (major_segments - 1) * minor_segments +
                                                                      (j + 1) % minor_segments;
    const uint32_t c = (j + 1) % minor_segments, d = j;
    add_indexed(mesh, a, b, c);
    add_indexed(mesh, a, c, d);
  }
  return mesh;
}

TriangleMesh make_arch(float inner_radius, float outer_radius, float depth, int segments) {
  require_positive(inner_radius, "make_arch", "inner_radius");
  require_positive(outer_radius, "make_arch", "outer_radius");
  require_positive(depth, "make_arch", "depth");
  require(inner_radius < outer_radius, "make_arch", "inner_radius must be smaller than outer_radius");
  require_count(segments, 1, "make_arch", "segments");
  require_triangle_budget(8 * int64_t{segments} + 4, "make_arch");
  TriangleMesh mesh;
  // Each cross-section is the rectangle (inner, front), (outer, front), (outer, back), (inner, back).
  for (int s = 0; s <= segments; ++s) {
    const float angle = kPi * float(s) / float(segments);
    // Exact feet at angle 0 and pi so the arch stands on y = 0.
    const float c = s == 0 ? 1.f : (s == segments ? -1.f : std::cos(angle));
    const float sn = (s == 0 || s == segments) ? 0.f : std::sin(angle);
    for (const auto& [r, z] : {std::pair{inner_radius, 0.5f * depth}, std::pair{outer_radius, 0.5f * depth},
                               std::pair{outer_radius, -0.5f * depth}, std::pair{inner_radius, -0.5f * depth}}) {
      mesh.positions.push_back({r * c, r * sn, z});
    }
  }
  stitch_rings(mesh, 0, segments + 1, 4, true);
  const uint32_t last = static_cast<uint32_t>(segments * 4);
  add_indexed(mesh, 0, 2, 1);
  add_indexed(mesh, 0, 3, 2);
  add_indexed(mesh, last, last + 1, last + 2);
  add_indexed(mesh, last, last + 2, last + 3);
  orient_outward(mesh);
  return mesh;
}

TriangleMesh make_extruded_profile(const std::vector<float>& profile_xy, float z_min, float z_max, int z_segments) {
  require(profile_xy.size() % 2 == 0 && profile_xy.size() >= 6, "make_extruded_profile",
          "the profile needs at least 3 (x, y) points");
  require(std::isfinite(z_min) && std::isfinite(z_max) && z_min < z_max, "make_extruded_profile",
          "z_min < z_max must hold and both be finite");
  require_count(z_segments, 1, "make_extruded_profile", "z_segments");
  const int n = static_cast<int>(profile_xy.size() / 2);
  require_triangle_budget(2 * int64_t{n} * (z_segments + 1), "make_extruded_profile");
  float cx = 0.f, cy = 0.f;
  for (int i = 0; i < n; ++i) {
    require(std::isfinite(profile_xy[2 * i]) && std::isfinite(profile_xy[2 * i + 1]), "make_extruded_profile",
            "profile point " + std::to_string(i) + " is not finite");
    cx += profile_xy[2 * i] / float(n);
    cy += profile_xy[2 * i + 1] / float(n);
  }
  TriangleMesh mesh;
  for (int k = 0; k <= z_segments; ++k) {
    const float z = k == z_segments ? z_max : z_min + (z_max - z_min) * (float(k) / float(z_segments));
    for (int i = 0; i < n; ++i) mesh.positions.push_back({profile_xy[2 * i], profile_xy[2 * i + 1], z});
  }
  stitch_rings(mesh, 0, z_segments + 1, n, true);
  // The fans are star-shaped around the centroid because the profile is convex.
  cap_ring(mesh, 0, n, {cx, cy, z_min}, true);
  cap_ring(mesh, static_cast<uint32_t>(z_segments * n), n, {cx, cy, z_max}, false);
  orient_outward(mesh);
  return mesh;
}

TriangleMesh make_parametric_grid(int cells_u, int cells_v, const std::function<Vec3f(float u, float v)>& point) {
  require_count(cells_u, 1, "make_parametric_grid", "cells_u");
  require_count(cells_v, 1, "make_parametric_grid", "cells_v");
  require_triangle_budget(2 * int64_t{cells_u} * cells_v, "make_parametric_grid");
  TriangleMesh mesh;
  mesh.positions.reserve(static_cast<size_t>(cells_u + 1) * (cells_v + 1));
  // Row-major in v: vertex (i, j) at i + j (cells_u + 1), so consecutive "rings" are rows of constant v.
  for (int j = 0; j <= cells_v; ++j) {
    const float v = float(j) / float(cells_v);
    for (int i = 0; i <= cells_u; ++i) mesh.positions.push_back(point(float(i) / float(cells_u), v));
  }
  mesh.indices.reserve(static_cast<size_t>(6) * cells_u * cells_v);
  // Edges du then du + dv: the normal is du x dv.
  stitch_rings(mesh, 0, cells_v + 1, cells_u + 1, false);
  return mesh;
}

TriangleMesh make_heightfield(float x_min, float z_min, float x_max, float z_max, int cells_x, int cells_z,
                              const std::function<float(float x, float z)>& height) {
  require(std::isfinite(x_min) && std::isfinite(x_max) && x_min < x_max && std::isfinite(z_min) &&
              std::isfinite(z_max) && z_min < z_max,
          "make_heightfield", "the extent must be finite with min < max on both axes");
  // u runs along z and v along x so that du x dv = z x x = +y: the surface faces up.
  return make_parametric_grid(cells_z, cells_x, [&](float u, float v) {
    const float x = x_min + (x_max - x_min) * v, z = z_min + (z_max - z_min) * u;
    return Vec3f{x, height(x, z), z};
  });
}

TriangleMesh transformed(const TriangleMesh& mesh, const Affine3f& transform) {
  TriangleMesh out;
  out.positions.reserve(mesh.positions.size());
  for (const Vec3f& p : mesh.positions) out.positions.push_back(transform.apply_point(p));
  out.indices = mesh.indices;
  if (transform.determinant() < 0.f) {
    for (size_t i = 0; i + 2 < out.indices.size(); i += 3) std::swap(out.indices[i + 1], out.indices[i + 2]);
  }
  return out;
}

double signed_volume_times_six(const TriangleMesh& mesh) {
  double sum = 0.0;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3f a = mesh.vertex(t, 0), b = mesh.vertex(t, 1), c = mesh.vertex(t, 2);
    const double ax = a.x, ay = a.y, az = a.z, bx = b.x, by = b.y, bz = b.z, cx = c.x, cy = c.y, cz = c.z;
    sum += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  }
  return sum;
}

}  // namespace dacrt
