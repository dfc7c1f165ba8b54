#include "rays/ray_generation.h"

#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace dacrt {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Separate hash domains, so the jitter of a camera ray and the bounce of the diffuse ray that continues it are
// independent even when both use the same seed.
constexpr uint64_t kPixelJitterDomain = 0x70726d6a69747472ull;
constexpr uint64_t kDiffuseBounceDomain = 0x646966667573656eull;

// SplitMix64's finaliser (Steele, Lea, Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014):
// a bijective avalanche mix, used here as a stateless hash of the counter.
uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// Uniform in [0, 1) from (seed, domain, ray, dimension): the top 24 bits, so every value is an exact float and
/// 1 is never returned.
float hashed_uniform(uint64_t seed, uint64_t domain, uint64_t ray, uint64_t dimension) {
  const uint64_t h = mix64(mix64(mix64(mix64(seed) ^ domain) + ray) + dimension);
  return static_cast<float>(h >> 40) * 0x1p-24f;
}

void check_secondary_inputs(const RayStream& primary, const HitStream& hits, const TriangleMesh& mesh) {
  if (hits.t.size() != primary.size() || hits.prim.size() != primary.size()) {
    throw std::invalid_argument("secondary rays: the hit stream has " + std::to_string(hits.prim.size()) +
                                " entries for " + std::to_string(primary.size()) + " primary rays");
  }
  if (primary.size() > std::numeric_limits<uint32_t>::max()) {
    throw std::invalid_argument("secondary rays: more than 2^32 - 1 primary rays");
  }
  const size_t triangles = mesh.triangle_count();
  for (size_t i = 0; i < hits.prim.size(); ++i) {
    if (hits.prim[i] != HitStream::kNoHit && hits.prim[i] >= triangles) {
      throw std::invalid_argument("secondary rays: hit " + std::to_string(i) + " names triangle " +
                                  std::to_string(hits.prim[i]) + " of a mesh with " + std::to_string(triangles));
    }
  }
}

struct DoubleVec {
  double x, y, z;
};

/// cross(b - a, c - a) in double: exact enough that neither tiny nor huge triangles lose their plane.
DoubleVec unnormalized_normal(const TriangleMesh& mesh, size_t triangle) {
  const Vec3f a = mesh.vertex(triangle, 0), b = mesh.vertex(triangle, 1), c = mesh.vertex(triangle, 2);
  const DoubleVec e1{double(b.x) - a.x, double(b.y) - a.y, double(b.z) - a.z};
  const DoubleVec e2{double(c.x) - a.x, double(c.y) - a.y, double(c.z) - a.z};
  return {e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x};
}

/// Where the primary ray meets its triangle's plane, computed in double. o + t d in float would carry an error
/// of about ulp(|o| + t |d|), which exceeds the offset below whenever the camera is far from a small-coordinate
/// hit point (camera at 1e5, hit near the origin); the double plane intersection is exact to float rounding.
Vec3f hit_point(const RayStream& rays, size_t i, float t, const TriangleMesh& mesh, uint32_t triangle) {
  const Vec3f a = mesh.vertex(triangle, 0);
  const DoubleVec n = unnormalized_normal(mesh, triangle);
  const DoubleVec o{rays.ox[i], rays.oy[i], rays.oz[i]};
  const DoubleVec d{rays.dx[i], rays.dy[i], rays.dz[i]};
  const double denom = n.x * d.x + n.y * d.y + n.z * d.z;
  const double tp = (n.x * (a.x - o.x) + n.y * (a.y - o.y) + n.z * (a.z - o.z)) / denom;
  // A ray in the plane (edge-on hit) or a degenerate triangle has no unique plane point: use o + t d.
  if (denom == 0.0 || !std::isfinite(tp)) return rays.origin(i) + rays.direction(i) * t;
  return {static_cast<float>(o.x + tp * d.x), static_cast<float>(o.y + tp * d.y), static_cast<float>(o.z + tp * d.z)};
}

/// An orthonormal basis (x, y) completing the unit vector n, branch-free and continuous except at n.z = -0
/// (Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017).
void complete_basis(const Vec3f& n, Vec3f& x, Vec3f& y) {
  const float sign = std::copysign(1.f, n.z);
  const float a = -1.f / (sign + n.z);
  const float b = n.x * n.y * a;
  x = {1.f + sign * n.x * n.x * a, sign * b, -sign * n.x};
  y = {b, sign + n.y * n.y * a, -n.y};
}

/// The shared part of mirror and diffuse rays: for every primary ray that hit, its unit incoming direction, the
/// unit normal facing it (the side every bounce leaves on) and the offset origin; `bounce` picks the direction.
template <typename Bounce>
RayStream derive_secondary_rays(const RayStream& primary, const HitStream& hits, const TriangleMesh& mesh,
                                std::vector<uint32_t>* parent, const Bounce& bounce) {
  check_secondary_inputs(primary, hits, mesh);
  std::vector<uint32_t> local_parent;
  std::vector<uint32_t>& sources = parent ? *parent : local_parent;
  sources.clear();
  for (size_t i = 0; i < hits.prim.size(); ++i) {
    if (hits.hit(i)) sources.push_back(static_cast<uint32_t>(i));
  }
  RayStream out;
  out.resize(sources.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, sources.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t k = r.begin(); k != r.end(); ++k) {
      const uint32_t i = sources[k];
      const uint32_t triangle = hits.prim[i];
      const Vec3f incoming = normalize(primary.direction(i));
      Vec3f n = geometric_normal(mesh, triangle);
      // Tracers never report degenerate triangles; should one, treat it as facing the ray so the bounce is
      // still well defined (straight back) instead of producing NaN directions.
      if (n == Vec3f{}) n = -incoming;
      if (dot(incoming, n) > 0.f) n = -n;
      const Vec3f p = hit_point(primary, i, hits.t[i], mesh, triangle);
      out.set(k, offset_ray_origin(p, n, triangle_scale(mesh, triangle)), bounce(i, incoming, n), 0.f, kInfinity);
    }
  });
  return out;
}

}  // namespace

RayStream make_primary_rays(const CameraPose& camera, int width, int height, int spp, uint64_t seed) {
  if (width <= 0 || height <= 0 || spp <= 0) {
    throw std::invalid_argument("primary rays: width, height and spp must be positive (got " + std::to_string(width) +
                                ", " + std::to_string(height) + ", " + std::to_string(spp) + ")");
  }
  const uint64_t count = uint64_t(width) * uint64_t(height) * uint64_t(spp);
  if (count > std::numeric_limits<uint32_t>::max()) {
    throw std::invalid_argument("primary rays: " + std::to_string(count) + " rays exceed 2^32 - 1");
  }
  if (!is_finite(camera.eye) || !is_finite(camera.target) || !is_finite(camera.up)) {
    throw std::invalid_argument("primary rays: the camera has a non-finite eye, target or up vector");
  }
  const Vec3f view = camera.target - camera.eye;
  if (length(view) == 0.f) throw std::invalid_argument("primary rays: the camera's eye equals its target");
  if (!(camera.vertical_fov_degrees > 0.f && camera.vertical_fov_degrees < 180.f)) {
    throw std::invalid_argument("primary rays: vertical field of view " + std::to_string(camera.vertical_fov_degrees) +
                                " is not in (0, 180) degrees");
  }
  const Vec3f forward = normalize(view);
  const Vec3f side = cross(forward, camera.up);
  if (!(length(side) > 1e-6f * length(camera.up))) {
    throw std::invalid_argument("primary rays: the camera's up vector is zero or parallel to its view direction");
  }
  const Vec3f right = normalize(side);
  const Vec3f up = cross(right, forward);
  const float half_height = std::tan(camera.vertical_fov_degrees * (std::numbers::pi_v<float> / 360.f));
  const float half_width = half_height * float(width) / float(height);

  RayStream rays;
  rays.resize(count);
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y) {
      for (int x = 0; x < width; ++x) {
        for (int s = 0; s < spp; ++s) {
          const uint64_t i = (uint64_t(y) * uint64_t(width) + uint64_t(x)) * uint64_t(spp) + uint64_t(s);
          const float jx = hashed_uniform(seed, kPixelJitterDomain, i, 0);
          const float jy = hashed_uniform(seed, kPixelJitterDomain, i, 1);
          // Screen coordinates in [-1, 1], +v at the top row.
          const float sx = 2.f * (float(x) + jx) / float(width) - 1.f;
          const float sy = 1.f - 2.f * (float(y) + jy) / float(height);
          const Vec3f d = normalize(forward + right * (sx * half_width) + up * (sy * half_height));
          rays.set(i, camera.eye, d, 0.f, kInfinity);
        }
      }
    }
  });
  return rays;
}

RayStream make_mirror_rays(const RayStream& primary, const HitStream& hits, const TriangleMesh& mesh,
                           std::vector<uint32_t>* parent) {
  return derive_secondary_rays(primary, hits, mesh, parent, [](uint32_t, const Vec3f& d, const Vec3f& n) {
    // r = d - 2 (d.n) n, renormalised against rounding.
    return normalize(d - n * (2.f * dot(d, n)));
  });
}

RayStream make_diffuse_rays(const RayStream& primary, const HitStream& hits, const TriangleMesh& mesh,
                            uint64_t seed, std::vector<uint32_t>* parent) {
  return derive_secondary_rays(primary, hits, mesh, parent, [seed](uint32_t i, const Vec3f&, const Vec3f& n) {
    // Malley's method: a uniform point on the unit disk lifted to the hemisphere has density cos(theta)/pi.
    // u1 < 1 keeps cos(theta) >= 2^-12, so no direction lies in the tangent plane.
    const float u1 = hashed_uniform(seed, kDiffuseBounceDomain, i, 0);
    const float u2 = hashed_uniform(seed, kDiffuseBounceDomain, i, 1);
    const float r = std::sqrt(u1);
    const float phi = 2.f * std::numbers::pi_v<float> * u2;
    const float cos_theta = std::sqrt(1.f - u1);
    Vec3f x, y;
    complete_basis(n, x, y);
    return normalize(x * (r * std::cos(phi)) + y * (r * std::sin(phi)) + n * cos_theta);
  });
}

Vec3f offset_ray_origin(const Vec3f& p, const Vec3f& n) {
  // Wächter & Binder: far from zero, move each component by 256 n_i units in the last place, so the step
  // scales with the coordinate's own rounding error; the integer step is signed with the component because
  // adding to the bit pattern of a negative float moves it away from zero. Within 1/32 of zero, ULPs shrink
  // towards denormals, so a fixed step of n_i / 65536 is used instead.
  constexpr float kOrigin = 1.f / 32.f;
  constexpr float kFloatScale = 1.f / 65536.f;
  constexpr float kIntScale = 256.f;
  Vec3f out;
  for (int axis = 0; axis < 3; ++axis) {
    const float pi = p[axis];
    if (std::fabs(pi) < kOrigin) {
      out[axis] = pi + kFloatScale * n[axis];
    } else {
      const int32_t step = static_cast<int32_t>(kIntScale * n[axis]);
      const int32_t bits = std::bit_cast<int32_t>(pi);
      out[axis] = std::bit_cast<float>(bits + (pi < 0.f ? -step : step));
    }
  }
  return out;
}

Vec3f offset_ray_origin(const Vec3f& p, const Vec3f& n, float triangle_scale) {
  const float scale = std::fmax(std::fabs(triangle_scale), max_abs_component(p));
  const float ulp = std::nextafter(scale, kInfinity) - scale;
  return offset_ray_origin(p, n) + n * (kTriangleScaleUlps * ulp);
}

float triangle_scale(const TriangleMesh& mesh, size_t triangle) {
  float scale = 0.f;
  for (int corner = 0; corner < 3; ++corner) scale = std::fmax(scale, max_abs_component(mesh.vertex(triangle, corner)));
  return scale;
}

Vec3f geometric_normal(const TriangleMesh& mesh, size_t triangle) {
  const DoubleVec n = unnormalized_normal(mesh, triangle);
  const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  if (!(len > 0.0) || !std::isfinite(len)) return {};
  return {static_cast<float>(n.x / len), static_cast<float>(n.y / len), static_cast<float>(n.z / len)};
}

}  // namespace dacrt
