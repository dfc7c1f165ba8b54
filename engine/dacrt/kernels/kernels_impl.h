#pragma once
// The DACRT kernels written once over an ISA type S (engine/simd/vector_*.h) and instantiated per ISA in
// kernels_<isa>.cpp. Every instantiation performs the same IEEE operations in the same order lane by lane
// (no FMA contraction: -ffp-contract=off), so the scalar, AVX2 and AVX-512 tables give bit-identical hits.
// Internal linkage, like the vector types (see engine/simd/vector_scalar.h).

#include <limits>

#include "dacrt/conservative_box.h"
#include "dacrt/kernels/kernel_table.h"
#include "simd/vector_scalar.h"

namespace dacrt {
namespace {

template <class S>
struct KernelsFor {
  using F = typename S::F;
  using I = typename S::I;
  using M = typename S::M;
  static constexpr int W = S::width;

  /// Slab test of the live segment [tmin, thit] against a box (DACRT-NOTES §6.2), inclusive. Each plane's offset
  /// b - o is moved outward by FLT_MIN before the multiplication by 1/d: an origin exactly on a plane then
  /// counts as just inside, so a zero direction component (1/d = +-inf) gives an unbounded slab instead of
  /// 0 * inf = NaN or a slab that ends at t = 0, and every other offset (0 or at least a float's spacing, being
  /// a difference of floats) is unchanged or padded by less than an ulp. The interval is then widened by
  /// kSlabWidening on both ends (pbrt-v4 widens the far end by 1 + 2 gamma(3); we widen more, and both ends,
  /// which only lets a few more rays through). `entry` receives the unwidened entry distance (Nabata's n_L/n_R).
  static M slab(const FilterBox& b, F ox, F oy, F oz, F ix, F iy, F iz, F tmin, F thit, F* entry) {
    const F below = S::broadcast(-std::numeric_limits<float>::min());
    const F above = S::broadcast(std::numeric_limits<float>::min());
    F t0 = S::mul(S::add(S::sub(S::broadcast(b.lo[0]), ox), below), ix);
    F t1 = S::mul(S::add(S::sub(S::broadcast(b.hi[0]), ox), above), ix);
    F tn = S::max(S::min(t0, t1), tmin);
    F tf = S::min(S::max(t0, t1), thit);
    t0 = S::mul(S::add(S::sub(S::broadcast(b.lo[1]), oy), below), iy);
    t1 = S::mul(S::add(S::sub(S::broadcast(b.hi[1]), oy), above), iy);
    tn = S::max(S::min(t0, t1), tn);
    tf = S::min(S::max(t0, t1), tf);
    t0 = S::mul(S::add(S::sub(S::broadcast(b.lo[2]), oz), below), iz);
    t1 = S::mul(S::add(S::sub(S::broadcast(b.hi[2]), oz), above), iz);
    tn = S::max(S::min(t0, t1), tn);
    tf = S::min(S::max(t0, t1), tf);
    if (entry) *entry = tn;
    // Widen by multiplying, not adding |t| * w, so that an infinite end stays infinite instead of inf - inf.
    const F zero = S::broadcast(0.f);
    const F shrink = S::broadcast(1.f - kSlabWidening), grow = S::broadcast(1.f + kSlabWidening);
    tn = S::mul(tn, S::select(S::gt(tn, zero), shrink, grow));
    tf = S::mul(tf, S::select(S::gt(tf, zero), grow, shrink));
    return S::le(tn, tf);
  }

  static size_t classify_rays(const RayArrays& r, const FilterBox& box, size_t begin, size_t n, uint64_t* inside) {
    static_assert(64 % W == 0, "a group of lanes must not straddle two mask words");
    const size_t words = (n + 63) / 64;
    for (size_t w = 0; w < words; ++w) inside[w] = 0;
    size_t count = 0;
    // Records are padded past the stream's end (PreparedRays), so the last partial group may load whole
    // vectors; its extra lanes are masked off.
    for (size_t g = 0; g < n; g += W) {
      const size_t k = begin + g;
      M hit = slab(box, S::load(r.ox + k), S::load(r.oy + k), S::load(r.oz + k), S::load(r.ix + k),
                   S::load(r.iy + k), S::load(r.iz + k), S::load(r.tmin + k), S::load(r.thit + k), nullptr);
      if (n - g < size_t(W)) hit = S::mand(hit, S::first_lanes(int(n - g)));
      const uint64_t bits = S::bits(hit);
      inside[g / 64] |= bits << (g % 64);
      count += size_t(__builtin_popcountll(bits));
    }
    return count;
  }

  /// Picks component `kz` of (x, y, z) per lane, and the two that follow it cyclically (kx = kz+1, ky = kz+2).
  /// The cyclic permutation is pbrt-v4's; it keeps orientation, and we accept either winding anyway.
  struct Permutation {
    M is_x, is_y;  // kz == 0, kz == 1 (else kz == 2)
    F z(F x, F y, F zz) const { return S::select(is_x, x, S::select(is_y, y, zz)); }
    F x(F xx, F y, F z) const { return S::select(is_x, y, S::select(is_y, z, xx)); }
    F y(F x, F yy, F z) const { return S::select(is_x, z, S::select(is_y, x, yy)); }
  };

  template <bool AnyHit>
  static void leaf(const RayArrays& r, const float* vertices, size_t begin, size_t ray_count,
                   const TriangleRecord* tris, size_t tri_count) {
    const F zero = S::broadcast(0.f);
    for (size_t g = 0; g < ray_count; g += W) {
      const int lanes = static_cast<int>(ray_count - g < size_t(W) ? ray_count - g : size_t(W));
      const M active = S::first_lanes(lanes);
      const size_t k = begin + g;
      const F ox = S::load(r.ox + k), oy = S::load(r.oy + k), oz = S::load(r.oz + k);
      const F ix = S::load(r.ix + k), iy = S::load(r.iy + k), iz = S::load(r.iz + k);
      const F tmin = S::load(r.tmin + k);
      F thit = S::load(r.thit + k);
      I prim = S::load_i(r.prim + k);

      // Per-ray constants of the watertight test (Woop et al. 2013 §3): kz = axis of the largest |d|, i.e. of the
      // smallest |1/d|, then the shear that maps the ray onto +z. Woop's Sx = dx/dz, Sy = dy/dz, Sz = 1/dz are
      // formed from the reciprocals (Sx = (1/dz) / (1/dx)); any per-ray shear keeps the test watertight, since
      // every triangle meets the same transformed ray.
      const F ax = S::abs(ix), ay = S::abs(iy), az = S::abs(iz);
      Permutation perm;
      perm.is_x = S::mand(S::lt(ax, ay), S::lt(ax, az));
      perm.is_y = S::mandnot(S::lt(ay, az), perm.is_x);
      const F Iz = perm.z(ix, iy, iz), Ix = perm.x(ix, iy, iz), Iy = perm.y(ix, iy, iz);
      const F Oz = perm.z(ox, oy, oz), Ox = perm.x(ox, oy, oz), Oy = perm.y(ox, oy, oz);
      // A zero direction component has 1/d = +-inf, so its shear Iz / Ix is exactly +-0, as dx/dz would be: a ray
      // lying in an axis-aligned plane stays in it.
      const F Sx = S::div(Iz, Ix), Sy = S::div(Iz, Iy), Sz = Iz;

      for (size_t j = 0; j < tri_count; ++j) {
        const uint32_t tri = tris[j].id;
        const float* v = vertices + 9 * size_t(tri);
        // Vertices relative to the origin, permuted per lane, then sheared (Woop et al. §3, steps 1-3).
        F px[3], py[3], pz[3];
        for (int c = 0; c < 3; ++c) {
          const F X = S::broadcast(v[3 * c]), Y = S::broadcast(v[3 * c + 1]), Z = S::broadcast(v[3 * c + 2]);
          pz[c] = S::sub(perm.z(X, Y, Z), Oz);
          const F x = S::sub(perm.x(X, Y, Z), Ox), y = S::sub(perm.y(X, Y, Z), Oy);
          px[c] = S::sub(x, S::mul(Sx, pz[c]));
          py[c] = S::sub(y, S::mul(Sy, pz[c]));
        }
        // Edge functions from the shared vertices, so that neighbours compute bit-identical values along their
        // common edge (and of opposite sign): no ray passes between them.
        F e0 = S::sub(S::mul(px[2], py[1]), S::mul(py[2], px[1]));
        F e1 = S::sub(S::mul(px[0], py[2]), S::mul(py[0], px[2]));
        F e2 = S::sub(S::mul(px[1], py[0]), S::mul(py[1], px[0]));
        const M on_edge = S::mand(active, S::mor(S::mor(S::eq(e0, zero), S::eq(e1, zero)), S::eq(e2, zero)));
        if (S::any(on_edge)) refine_edges_in_double(on_edge, px, py, e0, e1, e2);  // Woop et al. §4.1
        const M negative = S::mor(S::mor(S::lt(e0, zero), S::lt(e1, zero)), S::lt(e2, zero));
        const M positive = S::mor(S::mor(S::gt(e0, zero), S::gt(e1, zero)), S::gt(e2, zero));
        const F det = S::add(S::add(e0, e1), e2);
        // Mixed signs: outside. det == 0: the ray lies in the triangle's plane, or the triangle is degenerate.
        const M inside = S::mand(S::mandnot(active, S::mand(negative, positive)), S::neq(det, zero));
        if (!S::any(inside)) continue;
        const F z0 = S::mul(Sz, pz[0]), z1 = S::mul(Sz, pz[1]), z2 = S::mul(Sz, pz[2]);
        const F t_scaled = S::add(S::add(S::mul(e0, z0), S::mul(e1, z1)), S::mul(e2, z2));
        // Divide for every candidate, not only after a scaled early-out, so that accepting a hit never depends
        // on the ray's current thit: the same (ray, triangle) gives the same t in any traversal order.
        const F t = S::div(t_scaled, det);
        const M in_segment = S::le(tmin, t);  // false for NaN
        const I tri_v = S::broadcast_i(tri);
        if constexpr (AnyHit) {
          const M accept = S::mand(S::mand(inside, in_segment), S::le(t, thit));
          thit = S::select(accept, S::broadcast(kOccludedThit), thit);
          prim = S::select_i(accept, tri_v, prim);
          if (!S::any(S::mandnot(active, S::lt(thit, zero)))) break;  // every ray of the group is occluded
        } else {
          const M closer = S::mor(S::lt(t, thit), S::mand(S::eq(t, thit), S::lt_u(tri_v, prim)));
          const M accept = S::mand(S::mand(inside, in_segment), closer);
          thit = S::select(accept, t, thit);
          prim = S::select_i(accept, tri_v, prim);
        }
      }
      S::store_masked(r.thit + k, active, thit);
      S::store_masked_i(r.prim + k, active, prim);
    }
  }

  /// An edge function that rounded to exactly 0 may have the wrong sign: recompute the three of that lane
  /// in double, where the products of floats are exact (pbrt-v4 IntersectTriangle does the same).
  static void refine_edges_in_double(M lanes, const F* px, const F* py, F& e0, F& e1, F& e2) {
    const uint32_t bits = S::bits(lanes);
    for (int k = 0; k < W; ++k) {
      if (!(bits & (1u << k))) continue;
      const double x0 = S::lane(px[0], k), y0 = S::lane(py[0], k), x1 = S::lane(px[1], k), y1 = S::lane(py[1], k);
      const double x2 = S::lane(px[2], k), y2 = S::lane(py[2], k);
      e0 = S::set_lane(e0, k, static_cast<float>(x2 * y1 - y2 * x1));
      e1 = S::set_lane(e1, k, static_cast<float>(x0 * y2 - y0 * x2));
      e2 = S::set_lane(e2, k, static_cast<float>(x1 * y0 - y1 * x0));
    }
  }

  static void count_sample_hits(const SampleRays& s, const FilterBox* left, const FilterBox* right,
                                int candidate_count, bool double_miss_counts_right, CandidateCounts* out) {
    const F inf = S::broadcast(std::numeric_limits<float>::infinity());
    for (int j = 0; j < candidate_count; ++j) {
      CandidateCounts c;
      for (int g = 0; g < s.count; g += W) {
        const M active = S::first_lanes(s.count - g);
        const F ox = S::load(s.ox + g), oy = S::load(s.oy + g), oz = S::load(s.oz + g);
        const F ix = S::load(s.ix + g), iy = S::load(s.iy + g), iz = S::load(s.iz + g);
        const F tmin = S::load(s.tmin + g), thit = S::load(s.thit + g);
        F entry_left, entry_right;
        const M hit_left = S::mand(active, slab(left[j], ox, oy, oz, ix, iy, iz, tmin, thit, &entry_left));
        const M hit_right = S::mand(active, slab(right[j], ox, oy, oz, ix, iy, iz, tmin, thit, &entry_right));
        // Algorithm 2: d = t_near on a hit, inf on a miss; the left child is first when d_L < d_R.
        const F d_left = S::select(hit_left, entry_left, inf), d_right = S::select(hit_right, entry_right, inf);
        const M left_first = S::mand(active, S::lt(d_left, d_right));
        const M counted = double_miss_counts_right ? active : S::mor(hit_left, hit_right);
        c.hits_left += __builtin_popcount(S::bits(hit_left));
        c.hits_right += __builtin_popcount(S::bits(hit_right));
        c.first_left += __builtin_popcount(S::bits(left_first));
        c.first_right += __builtin_popcount(S::bits(S::mandnot(counted, left_first)));
        const M both = S::mand(hit_left, hit_right);
        c.both_left_first += __builtin_popcount(S::bits(S::mand(both, S::lt(entry_left, entry_right))));
        c.both_right_first += __builtin_popcount(S::bits(S::mand(both, S::lt(entry_right, entry_left))));
      }
      out[j] = c;
    }
  }

  static KernelTable table(const char* name) {
    return {name, W, &classify_rays, &leaf<false>, &leaf<true>, &count_sample_hits};
  }
};

}  // namespace
}  // namespace dacrt
