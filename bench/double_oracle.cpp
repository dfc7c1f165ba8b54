#include "double_oracle.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dacrt::bench {
namespace {

double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void cross3(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

double norm3(const double* a) { return std::sqrt(dot3(a, a)); }

/// Sign-only inside test for the brute force: the ray meets the triangle when the three scalar triple products
/// dot(d, (v_j - o) x (v_k - o)) share a sign (not all zero). Cheap, and exact enough in double for floats.
bool crosses(const double* o, const double* d, const double* a, const double* e1, const double* e2) {
  double pa[3], pb[3], pc[3];
  for (int k = 0; k < 3; ++k) {
    pa[k] = a[k] - o[k];
    pb[k] = pa[k] + e1[k];
    pc[k] = pa[k] + e2[k];
  }
  double c[3];
  cross3(pb, pc, c);
  const double s0 = dot3(d, c);
  cross3(pc, pa, c);
  const double s1 = dot3(d, c);
  cross3(pa, pb, c);
  const double s2 = dot3(d, c);
  const bool neg = s0 < 0 || s1 < 0 || s2 < 0, pos = s0 > 0 || s1 > 0 || s2 > 0;
  return neg != pos;  // one sign present, not both, not all zero
}

}  // namespace

OracleRay oracle_ray(const RayStream& rays, size_t i) {
  OracleRay r;
  r.o[0] = rays.ox[i], r.o[1] = rays.oy[i], r.o[2] = rays.oz[i];
  r.d[0] = rays.dx[i], r.d[1] = rays.dy[i], r.d[2] = rays.dz[i];
  r.tmin = rays.tmin[i], r.tmax = rays.tmax[i];
  return r;
}

DoubleOracle::DoubleOracle(const TriangleMesh& mesh) {
  const size_t n = mesh.triangle_count();
  a_.resize(3 * n), e1_.resize(3 * n), e2_.resize(3 * n), n_.resize(3 * n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3f a = mesh.vertex(i, 0), b = mesh.vertex(i, 1), c = mesh.vertex(i, 2);
    for (int k = 0; k < 3; ++k) {
      a_[3 * i + k] = a[k];
      e1_[3 * i + k] = double(b[k]) - double(a[k]);  // exact: floats of similar size differ exactly in double
      e2_[3 * i + k] = double(c[k]) - double(a[k]);
    }
    cross3(&e1_[3 * i], &e2_[3 * i], &n_[3 * i]);
  }
}

OracleTriangleHit DoubleOracle::intersect(const OracleRay& ray, uint32_t triangle) const {
  OracleTriangleHit h;
  const double *a = &a_[3 * triangle], *e1 = &e1_[3 * triangle], *e2 = &e2_[3 * triangle], *n = &n_[3 * triangle];
  const double area2 = norm3(n);
  if (!(area2 > 0)) {
    h.degenerate = true;
    return h;
  }
  double ao[3];
  for (int k = 0; k < 3; ++k) ao[k] = a[k] - ray.o[k];
  h.origin_plane_distance = -dot3(n, ao) / area2;
  const double denom = dot3(n, ray.d);
  h.cos_angle = std::fabs(denom) / (area2 * norm3(ray.d));
  if (denom == 0) {
    h.parallel = true;
    return h;
  }
  h.t = dot3(n, ao) / denom;
  // Barycentric weights of the crossing point p from the signed areas n . ((v_j - p) x (v_k - p)) over |n|^2,
  // with a at the origin: a negative weight w_i puts p outside the edge opposite vertex i, at distance
  // -w_i * |n| / |edge i| from its line (the height over that edge is |n| / |edge i|).
  double p[3];
  for (int k = 0; k < 3; ++k) p[k] = ray.o[k] + h.t * ray.d[k] - a[k];
  double bc[3], pb[3], pc[3], pa[3], cross[3];
  for (int k = 0; k < 3; ++k) bc[k] = e2[k] - e1[k], pb[k] = e1[k] - p[k], pc[k] = e2[k] - p[k], pa[k] = -p[k];
  const double n2 = area2 * area2;
  cross3(pb, pc, cross);
  const double w_a = dot3(n, cross) / n2;
  cross3(pc, pa, cross);
  const double w_b = dot3(n, cross) / n2;
  cross3(pa, pb, cross);
  const double w_c = dot3(n, cross) / n2;
  const double edge_len[3] = {norm3(bc), norm3(e2), norm3(e1)};
  const double w[3] = {w_a, w_b, w_c};
  h.outside = 0;
  h.margin = std::numeric_limits<double>::infinity();
  double nearest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double distance = w[k] * area2 / edge_len[k];
    h.outside = std::max(h.outside, -distance);
    h.margin = std::min(h.margin, distance);
    if (std::fabs(distance) < nearest) nearest = std::fabs(distance), h.nearest_edge = k;
  }
  h.margin = h.outside > 0 ? 0 : std::max(0.0, h.margin);
  return h;
}

double DoubleOracle::plane_sine(uint32_t a, uint32_t b) const {
  const double *na = &n_[3 * a], *nb = &n_[3 * b];
  const double la = norm3(na), lb = norm3(nb);
  if (!(la > 0) || !(lb > 0)) return 1;
  double c[3];
  cross3(na, nb, c);
  return norm3(c) / (la * lb);
}

double DoubleOracle::plane_distance(const OracleRay& ray, size_t i) const {
  const double *a = &a_[3 * i], *nn = &n_[3 * i];
  const double denom = dot3(nn, ray.d);
  if (denom == 0) return std::numeric_limits<double>::quiet_NaN();  // parallel to the plane
  return (nn[0] * (a[0] - ray.o[0]) + nn[1] * (a[1] - ray.o[1]) + nn[2] * (a[2] - ray.o[2])) / denom;
}

OracleClosest DoubleOracle::closest(const OracleRay& ray) const { return closest_clear(ray, nullptr); }

OracleClosest DoubleOracle::closest_clear(const OracleRay& ray,
                                          const std::function<double(double t)>& min_margin) const {
  OracleClosest best;
  best.t = ray.tmax;
  const size_t n = triangle_count();
  for (size_t i = 0; i < n; ++i) {
    const double t = plane_distance(ray, i);  // NaN (parallel) fails the range test below
    if (!(t >= ray.tmin && t <= best.t)) continue;
    if (t == best.t && best.prim != HitStream::kNoHit) continue;
    if (!crosses(ray.o, ray.d, &a_[3 * i], &e1_[3 * i], &e2_[3 * i])) continue;
    if (min_margin && intersect(ray, static_cast<uint32_t>(i)).margin <= min_margin(t)) continue;
    best.t = t;
    best.prim = static_cast<uint32_t>(i);
  }
  if (best.prim == HitStream::kNoHit) best.t = ray.tmax;
  return best;
}

bool DoubleOracle::edge_covered(const OracleRay& ray, uint32_t triangle, int edge,
                                const std::vector<uint32_t>& others) const {
  // Vertices in double; a + (b - a) is b exactly, since b - a was exact.
  const auto vertex = [&](uint32_t t, int k, double* out) {
    for (int c = 0; c < 3; ++c) {
      out[c] = a_[3 * t + c] + (k == 1 ? e1_[3 * t + c] : k == 2 ? e2_[3 * t + c] : 0.0);
    }
  };
  double p[3], q[3], r[3];
  vertex(triangle, (edge + 1) % 3, p);
  vertex(triangle, (edge + 2) % 3, q);
  vertex(triangle, edge, r);
  // Side of the edge line p-q, seen along the ray: sign of d . ((q - p) x (x - p)).
  const auto side = [&](const double* x) {
    double pq[3], px[3], c[3];
    for (int k = 0; k < 3; ++k) pq[k] = q[k] - p[k], px[k] = x[k] - p[k];
    cross3(pq, px, c);
    return dot3(ray.d, c);
  };
  const double own = side(r);
  for (const uint32_t other : others) {
    if (other == triangle) continue;
    double v[3][3];
    for (int k = 0; k < 3; ++k) vertex(other, k, v[k]);
    const auto same = [](const double* a, const double* b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; };
    int shared = 0, third = -1;
    for (int k = 0; k < 3; ++k) {
      if (same(v[k], p) || same(v[k], q)) {
        ++shared;
      } else {
        third = k;
      }
    }
    if (shared == 2 && third >= 0 && side(v[third]) * own < 0) return true;
  }
  return false;
}

std::vector<uint32_t> DoubleOracle::candidates(const OracleRay& ray, double t_lo, double t_hi,
                                               double max_outside) const {
  std::vector<uint32_t> out;
  const size_t n = triangle_count();
  for (size_t i = 0; i < n; ++i) {
    const double t = plane_distance(ray, i);  // NaN (parallel) fails the range test below
    if (!(t >= t_lo && t <= t_hi)) continue;
    const OracleTriangleHit h = intersect(ray, static_cast<uint32_t>(i));
    if (!h.degenerate && !h.parallel && h.outside <= max_outside) out.push_back(static_cast<uint32_t>(i));
  }
  return out;
}

}  // namespace dacrt::bench
