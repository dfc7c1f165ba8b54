// The per-ISA kernels (engine/dacrt/kernels): every ISA gives bit-identical hits, the slab classification is
// conservative on the boundary cases of DACRT-NOTES §6.1-6.2 (it may keep a ray that misses, never drop one that
// meets the box), the ray partition that follows it is a permutation, and Nabata's sample counts match a scalar
// re-count.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "dacrt/conservative_box.h"
#include "dacrt/kernels/kernel_table.h"
#include "dacrt/prepared_rays.h"
#include "dacrt/ray_partition.h"
#include "support/kernel_isa.h"
#include "support/test_scenes.h"

namespace dacrt {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// ---- Bit-identical hits across ISAs --------------------------------------------------------------------------

/// 200k random rays (every third one with a short tmax) against a 3000-triangle soup, and the closest hits of the
/// widest ISA's brute force: the reference every ISA must reproduce bit for bit.
struct IsaReference {
  TriangleMesh mesh = testing::random_triangle_soup(101, 3000);
  RayStream rays;
  HitStream hits;
  IsaReference() {
    rays = testing::random_rays(103, 200000, BBox3f{{-1.2f, -1.2f, -1.2f}, {1.2f, 1.2f, 1.2f}});
    for (size_t i = 0; i < rays.size(); i += 3) rays.tmax[i] = 0.5f;
    hits = testing::trace_with("naive", mesh, rays);
  }
};
const IsaReference& isa_reference() {
  static const IsaReference reference;
  return reference;
}

/// Prim equal and t equal bit for bit (a stricter test than compare_hits: no ties allowed across ISAs).
void expect_bit_identical(const HitStream& expected, const HitStream& actual, size_t count, const std::string& what) {
  ASSERT_GE(actual.size(), count) << what;
  size_t differ = 0;
  std::string first;
  for (size_t i = 0; i < count; ++i) {
    if (expected.prim[i] == actual.prim[i] && std::memcmp(&expected.t[i], &actual.t[i], sizeof(float)) == 0) continue;
    if (differ++ == 0) {
      first = "ray " + std::to_string(i) + ": expected prim " + std::to_string(expected.prim[i]) + " t " +
              std::to_string(expected.t[i]) + ", got prim " + std::to_string(actual.prim[i]) + " t " +
              std::to_string(actual.t[i]);
    }
  }
  EXPECT_EQ(differ, 0u) << what << ": " << differ << " of " << count << " rays differ; first: " << first;
}

TEST_P(KernelIsaTest, OursAndNaiveGiveBitIdenticalHits) {
  const IsaReference& ref = isa_reference();
  size_t hit_count = 0;
  for (size_t i = 0; i < ref.hits.size(); ++i) hit_count += ref.hits.hit(i);
  ASSERT_GT(hit_count, ref.rays.size() / 4) << "the reference hits too little to compare much";
  TracerOptions options;
  options.isa = GetParam();
  expect_bit_identical(ref.hits, testing::trace_with("ours", ref.mesh, ref.rays, options), ref.rays.size(), "ours");
  // Brute force in scalar code runs at about 3e7 tests/s, so the scalar oracle sees the first 10k rays only
  // (3e7 tests); the vector ISAs see all of them.
  RayStream rays = ref.rays;
  if (GetParam() == KernelIsa::scalar) rays.resize(10000);
  expect_bit_identical(ref.hits, testing::trace_with("naive", ref.mesh, rays, options), rays.size(), "naive");
}

// ---- Conservative slab classification -----------------------------------------------------------------------

/// Rays in the tracer's record layout (RayArrays), built by hand, each with the classification it must get.
class HandRays {
 public:
  /// `keep`: the segment [tmin, thit] meets the box, so the ray must be kept; otherwise it clearly misses and
  /// must be dropped.
  void add(const Vec3f& o, const Vec3f& d, float tmin, float thit, bool keep, const std::string& label) {
    ASSERT_FALSE(padded_) << "add() after arrays()";
    ox_.push_back(o.x); oy_.push_back(o.y); oz_.push_back(o.z);
    ix_.push_back(1.f / d.x); iy_.push_back(1.f / d.y); iz_.push_back(1.f / d.z);  // as PreparedRays
    tmin_.push_back(tmin);
    thit_.push_back(thit);
    prim_.push_back(HitStream::kNoHit);
    ray_.push_back(uint32_t(keep_.size()));
    keep_.push_back(keep);
    label_.push_back(label + " o (" + std::to_string(o.x) + ", " + std::to_string(o.y) + ", " + std::to_string(o.z) +
                     ") d (" + signed_text(d.x) + ", " + signed_text(d.y) + ", " + signed_text(d.z) + ") tmin " +
                     std::to_string(tmin) + " thit " + std::to_string(thit));
  }
  size_t size() const { return keep_.size(); }
  bool keep(size_t i) const { return keep_[i]; }
  const std::string& label(size_t i) const { return label_[i]; }

  /// The records, padded past the end as PreparedRays pads them (the kernels may load a whole last vector).
  /// Call after the last add().
  RayArrays arrays() {
    if (!padded_) {
      const size_t n = size();
      for (auto* v : {&ox_, &oy_, &oz_, &ix_, &iy_, &iz_, &tmin_, &thit_}) v->resize(n + kPadding, 0.f);
      prim_.resize(n + kPadding, HitStream::kNoHit);
      ray_.resize(n + kPadding, 0);
      padded_ = true;
    }
    return RayArrays{ox_.data(), oy_.data(), oz_.data(), ix_.data(),   iy_.data(),
                     iz_.data(), tmin_.data(), thit_.data(), prim_.data(), ray_.data()};
  }

 private:
  static constexpr size_t kPadding = 64;
  static std::string signed_text(float x) { return x == 0.f ? (std::signbit(x) ? "-0" : "+0") : std::to_string(x); }
  std::vector<float> ox_, oy_, oz_, ix_, iy_, iz_, tmin_, thit_;
  std::vector<uint32_t> prim_, ray_;
  std::vector<bool> keep_;
  std::vector<std::string> label_;
  bool padded_ = false;
};

FilterBox make_box(const Vec3f& lo, const Vec3f& hi) { return FilterBox{{lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z}}; }

/// The point of `box`'s face {axis a = lo (side 0) or hi (side 1)} at parameters (u, v) in [0, 1] along the two
/// other axes (dyadic parameters give exact points; 0 and 1 give the face's edges).
Vec3f face_point(const FilterBox& box, int a, int side, float u, float v) {
  Vec3f p;
  p[a] = side ? box.hi[a] : box.lo[a];
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  p[b] = box.lo[b] + (box.hi[b] - box.lo[b]) * u;
  p[c] = box.lo[c] + (box.hi[c] - box.lo[c]) * v;
  return p;
}

float signed_zero(int negative) { return negative ? -0.f : 0.f; }

/// The face-boundary cases of a box with positive extent on every axis: origins on faces, rays along face planes,
/// segments that end exactly at the entry or start exactly at the exit, and clear misses of each kind.
void add_box_cases(const FilterBox& box, uint64_t seed, HandRays& rays) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> small(-8, 8), positive(1, 8), steps(4, 24);
  std::normal_distribution<float> normal;
  const float params[] = {0.f, 0.25f, 0.5f, 1.f};
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      const float out = side ? 1.f : -1.f;  // the face's outward normal on axis a
      for (float u : params) {
        for (float v : params) {
          const Vec3f p = face_point(box, a, side, u, v);
          for (int zeros = 0; zeros < 4; ++zeros) {
            Vec3f d;
            d[b] = signed_zero(zeros & 1);
            d[c] = signed_zero(zeros & 2);
            d[a] = -out;
            rays.add(p, d, 0.f, kInf, true, "on a face, inward normal:");
            d[a] = out;
            rays.add(p, d, 0.f, kInf, true, "on a face, outward normal:");
            Vec3f along;
            along[a] = signed_zero(zeros & 1);
            along[b] = zeros & 2 ? -1.f : 1.f;
            along[c] = signed_zero(zeros & 1);
            rays.add(p, along, 0.f, kInf, true, "on a face, along it:");
          }
          rays.add(p, {normal(rng), normal(rng), normal(rng)}, 0.f, kInf, true, "on a face, random direction:");

          // In the face's plane, from 2 outside the box along b, towards it: the segment runs along the face.
          for (int zeros = 0; zeros < 4; ++zeros) {
            for (int from_hi = 0; from_hi < 2; ++from_hi) {
              Vec3f o = p, d;
              o[b] = from_hi ? box.hi[b] + 2.f : box.lo[b] - 2.f;
              d[a] = signed_zero(zeros & 1);
              d[b] = from_hi ? -1.f : 1.f;
              d[c] = signed_zero(zeros & 2);
              rays.add(o, d, 0.f, kInf, true, "along a face's plane from outside:");
              // The same line moved 0.25 off the face, outward: it never meets the box.
              o[a] += 0.25f * out;
              rays.add(o, d, 0.f, kInf, false, "parallel to a face, 0.25 outside:");
            }
          }

          // Segments that end exactly at the entry point p, or start exactly at the exit point p: o = p - t d with
          // dyadic t and d, exact in float.
          Vec3f d;
          d[a] = -out * float(positive(rng)) / 8.f;
          d[b] = float(small(rng)) / 8.f;
          d[c] = float(small(rng)) / 8.f;
          const float t = float(steps(rng)) / 8.f;
          const Vec3f o = p - d * t;
          rays.add(o, d, 0.f, t, true, "thit exactly at the entry:");
          rays.add(o, d, t, t, true, "tmin = thit exactly at the entry:");
          rays.add(o, d, 0.f, t * 0.5f, false, "thit at half the entry:");
          rays.add(o, d, 0.f, kOccludedThit, false, "occluded:");
          const Vec3f exit_d = d * -1.f, exit_o = p - exit_d * t;
          rays.add(exit_o, exit_d, t, kInf, true, "tmin exactly at the exit:");
          rays.add(exit_o, exit_d, 2.f * t + 8.f, kInf, false, "tmin far past the exit:");
          // From 0.5 beyond the face, pointing away from the box.
          Vec3f away_o = p, away_d = {normal(rng), normal(rng), normal(rng)};
          away_o[a] += 0.5f * out;
          away_d[a] = out * (0.1f + std::fabs(away_d[a]));
          rays.add(away_o, away_d, 0.f, kInf, false, "outside, pointing away:");
        }
      }
    }
  }
}

/// A box of zero thickness on axis z (a quad's box): rays crossing it, lying in its plane, and missing it.
void add_flat_box_cases(const FilterBox& box, uint64_t seed, HandRays& rays) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal;
  const float z = box.lo[2];
  const float params[] = {0.f, 0.25f, 0.5f, 1.f};
  for (float u : params) {
    for (float v : params) {
      const Vec3f p{box.lo[0] + (box.hi[0] - box.lo[0]) * u, box.lo[1] + (box.hi[1] - box.lo[1]) * v, z};
      for (float from : {-1.f, 1.f}) {
        const Vec3f o{p.x + 0.5f, p.y - 0.25f, z + from * 1.5f};
        rays.add(o, p - o, 0.f, kInf, true, "crossing a flat box:");
        rays.add(o, p - o, 0.f, 1.f, true, "crossing a flat box, thit exactly there:");
        const Vec3f miss{u < 0.5f ? box.lo[0] - 0.5f : box.hi[0] + 0.5f, p.y, z};
        rays.add(o, miss - o, 0.f, kInf, false, "crossing a flat box's plane 0.5 beside it:");
      }
      for (int zeros = 0; zeros < 4; ++zeros) {
        rays.add(p, {0.f, 0.f, zeros & 1 ? -1.f : 1.f}, 0.f, kInf, true, "on a flat box, normal:");
        rays.add(p, {normal(rng), normal(rng), signed_zero(zeros & 1)}, 0.f, kInf, true,
                 "on a flat box, in its plane:");
        for (float dir : {-1.f, 1.f}) {
          // In the plane, from 3 outside along x, towards the box.
          const Vec3f o{dir > 0 ? box.lo[0] - 3.f : box.hi[0] + 3.f, p.y, z};
          rays.add(o, {dir, signed_zero(zeros & 1), signed_zero(zeros & 2)}, 0.f, kInf, true,
                   "in a flat box's plane from outside:");
          rays.add({o.x, o.y, z + 0.25f}, {dir, signed_zero(zeros & 1), signed_zero(zeros & 2)}, 0.f, kInf, false,
                   "parallel to a flat box, 0.25 off its plane:");
        }
      }
    }
  }
}

/// The classification bits of records [begin, begin + n), with the returned count; checks that the count is the
/// number of bits set and that no bit past n is set.
std::vector<bool> classify(const KernelTable& kernels, HandRays& rays, const FilterBox& box, size_t begin, size_t n) {
  std::vector<uint64_t> inside((n + 63) / 64 + 1, ~uint64_t(0));  // stale bits the kernel must clear
  const size_t count = kernels.classify_rays(rays.arrays(), box, begin, n, inside.data());
  std::vector<bool> bits(n);
  for (size_t k = 0; k < n; ++k) bits[k] = (inside[k / 64] >> (k % 64)) & 1;
  EXPECT_EQ(count, size_t(std::count(bits.begin(), bits.end(), true))) << "the count is not the bits set";
  if (n % 64 != 0) {
    EXPECT_EQ(inside[n / 64] >> (n % 64), 0u) << "bits set past n = " << n;
  }
  return bits;
}

/// Classifies all records and checks each against its required classification; a failure names how many rays of
/// each kind were misclassified and the first one.
void expect_classified(const KernelTable& kernels, HandRays& rays, const FilterBox& box) {
  const std::vector<bool> bits = classify(kernels, rays, box, 0, rays.size());
  std::map<std::string, size_t> dropped, kept;  // per kind (the label up to its colon)
  std::string first_dropped, first_kept;
  for (size_t i = 0; i < rays.size(); ++i) {
    if (bits[i] == rays.keep(i)) continue;
    const std::string kind = rays.label(i).substr(0, rays.label(i).find(':'));
    auto& tally = rays.keep(i) ? dropped : kept;
    std::string& first = rays.keep(i) ? first_dropped : first_kept;
    if (first.empty()) first = rays.label(i);
    ++tally[kind];
  }
  const auto summary = [](const std::map<std::string, size_t>& tally) {
    std::string text;
    for (const auto& [kind, count] : tally) text += "\n  " + std::to_string(count) + " x " + kind;
    return text;
  };
  EXPECT_TRUE(dropped.empty()) << "rays that meet the box were dropped:" << summary(dropped)
                               << "\nfirst: " << first_dropped;
  EXPECT_TRUE(kept.empty()) << "rays that clearly miss were kept:" << summary(kept) << "\nfirst: " << first_kept;
}

TEST_P(KernelIsaTest, ClassifyKeepsEveryRayThatMeetsABoxAndDropsClearMisses) {
  const FilterBox box = make_box({-1.f, -0.5f, 0.25f}, {1.f, 0.5f, 2.25f});
  HandRays rays;
  add_box_cases(box, 7, rays);
  ASSERT_GT(rays.size(), 1000u);
  expect_classified(kernels(), rays, box);
}

// Ranges that start mid-vector and end in a partial group classify each record as the whole range does.
TEST_P(KernelIsaTest, ClassifyGivesTheSameBitsForAnySubrange) {
  const FilterBox box = make_box({-1.f, -0.5f, 0.25f}, {1.f, 0.5f, 2.25f});
  HandRays rays;
  add_box_cases(box, 7, rays);
  const std::vector<bool> whole = classify(kernels(), rays, box, 0, rays.size());
  for (size_t begin : {size_t(0), size_t(1), size_t(13), size_t(64), size_t(1001)}) {
    for (size_t n : {size_t(0), size_t(1), size_t(15), size_t(16), size_t(17), size_t(63), size_t(64), size_t(65),
                     rays.size() - begin}) {
      SCOPED_TRACE("begin " + std::to_string(begin) + ", n " + std::to_string(n));
      const std::vector<bool> part = classify(kernels(), rays, box, begin, n);
      EXPECT_TRUE(std::equal(part.begin(), part.end(), whole.begin() + begin));
    }
  }
}

TEST_P(KernelIsaTest, ClassifyIsConservativeOnAZeroThicknessBox) {
  const FilterBox box = make_box({-1.f, -0.5f, 0.75f}, {1.f, 0.5f, 0.75f});
  HandRays rays;
  add_flat_box_cases(box, 11, rays);
  expect_classified(kernels(), rays, box);
}

// The same cases through the tracer's own padding (padded_box): what the recursion actually classifies against.
TEST_P(KernelIsaTest, ClassifyIsConservativeOnPaddedBoxes) {
  const BBox3f thick{{-1.f, -0.5f, 0.25f}, {1.f, 0.5f, 2.25f}}, flat{{-1.f, -0.5f, 0.75f}, {1.f, 0.5f, 0.75f}};
  HandRays thick_rays, flat_rays;
  add_box_cases(make_box(thick.lo, thick.hi), 13, thick_rays);
  add_flat_box_cases(make_box(flat.lo, flat.hi), 17, flat_rays);
  // The tracer pads by kAbsoluteBoxPaddingScale times the scene's and origins' magnitude (here about 4).
  const float absolute = kAbsoluteBoxPaddingScale * 4.f;
  expect_classified(kernels(), thick_rays, padded_box(thick, absolute));
  expect_classified(kernels(), flat_rays, padded_box(flat, absolute));
}

// ---- The partition that follows the classification ----------------------------------------------------------

// partition_rays moves the records whose bit is set to the front of [begin, begin + n): afterwards the front
// holds exactly those records and the back exactly the others (as sets; the order within each side is not kept),
// every record moved whole, and nothing outside the range changed.
TEST(KernelPartition, MovesTheMarkedRecordsToTheFrontAsAPermutation) {
  std::mt19937_64 rng(19);
  for (size_t total : {size_t(1), size_t(64), size_t(200), size_t(3000)}) {
    for (double density : {0.0, 0.1, 0.5, 0.97, 1.0}) {
      SCOPED_TRACE("total " + std::to_string(total) + ", density " + std::to_string(density));
      HandRays rays;
      std::normal_distribution<float> normal;
      // Records whose fields all derive from their id, 70 more than the range so that it can sit inside.
      for (size_t i = 0; i < total + 70; ++i) {
        rays.add({float(i), -float(i), 0.5f * float(i)}, {normal(rng), 1.f, normal(rng)}, 0.f, float(i), false, "");
      }
      const RayArrays r = rays.arrays();
      const size_t begin = total % 7, n = total;
      std::bernoulli_distribution marked(density);
      std::vector<uint64_t> inside((n + 63) / 64, 0);
      std::vector<bool> is_marked(rays.size(), false);
      for (size_t k = 0; k < n; ++k) {
        if (marked(rng)) {
          inside[k / 64] |= uint64_t(1) << (k % 64);
          is_marked[begin + k] = true;
        }
      }
      const size_t expected_count = size_t(std::count(is_marked.begin(), is_marked.end(), true));
      ASSERT_EQ(partition_rays(r, begin, n, inside.data()), expected_count);
      std::vector<uint32_t> seen;
      for (size_t i = 0; i < rays.size(); ++i) {
        const uint32_t id = r.ray[i];
        // Each record still carries its own fields (they were built from its id).
        ASSERT_EQ(r.ox[i], float(id)) << "record " << i;
        ASSERT_EQ(r.oy[i], -float(id)) << "record " << i;
        ASSERT_EQ(r.thit[i], float(id)) << "record " << i;
        if (i < begin || i >= begin + n) {
          ASSERT_EQ(id, i) << "record " << i << " outside the range moved";
          continue;
        }
        ASSERT_EQ(is_marked[id], i < begin + expected_count)
            << "record " << i << " (ray " << id << ") on the wrong side";
        seen.push_back(id);
      }
      std::sort(seen.begin(), seen.end());
      std::vector<uint32_t> ids(n);
      std::iota(ids.begin(), ids.end(), uint32_t(begin));
      EXPECT_EQ(seen, ids) << "the range is not a permutation of its records";
    }
  }
}

// ---- Nabata's sample counts ---------------------------------------------------------------------------------

/// The slab test exactly as kernels_impl.h documents it (DACRT-NOTES §6.2), one ray at a time: the entry is the
/// unwidened near distance, the decision is made on the interval widened by kSlabWidening on both ends.
bool scalar_slab(const FilterBox& b, const float o[3], const float inv[3], float tmin, float thit, float& entry) {
  float tn = tmin, tf = thit;
  for (int axis = 0; axis < 3; ++axis) {
    const float t0 = (b.lo[axis] - o[axis]) * inv[axis], t1 = (b.hi[axis] - o[axis]) * inv[axis];
    tn = std::max(std::min(t0, t1), tn);
    tf = std::min(std::max(t0, t1), tf);
  }
  entry = tn;
  tn *= tn > 0.f ? 1.f - kSlabWidening : 1.f + kSlabWidening;
  tf *= tf > 0.f ? 1.f + kSlabWidening : 1.f - kSlabWidening;
  return tn <= tf;
}

CandidateCounts scalar_counts(const SampleRays& s, const FilterBox& left, const FilterBox& right,
                              bool double_miss_counts_right) {
  CandidateCounts c;
  for (int i = 0; i < s.count; ++i) {
    const float o[3] = {s.ox[i], s.oy[i], s.oz[i]}, inv[3] = {s.ix[i], s.iy[i], s.iz[i]};
    float entry_left, entry_right;
    const bool hit_left = scalar_slab(left, o, inv, s.tmin[i], s.thit[i], entry_left);
    const bool hit_right = scalar_slab(right, o, inv, s.tmin[i], s.thit[i], entry_right);
    // Nabata et al. Algorithm 2: d = t_near on a hit, inf on a miss; the left child is first when d_L < d_R.
    const float d_left = hit_left ? entry_left : kInf, d_right = hit_right ? entry_right : kInf;
    const bool left_first = d_left < d_right;
    c.hits_left += hit_left;
    c.hits_right += hit_right;
    c.first_left += left_first;
    c.first_right += !left_first && (double_miss_counts_right || hit_left || hit_right);
    c.both_left_first += hit_left && hit_right && entry_left < entry_right;
    c.both_right_first += hit_left && hit_right && entry_right < entry_left;
  }
  return c;
}

TEST_P(KernelIsaTest, CountSampleHitsMatchesAScalarRecount) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<float> coord(-3.f, 3.f), u01(0.f, 1.f);
  std::normal_distribution<float> normal;
  for (int count : {1, 15, 16, 17, 100, 240}) {
    SampleRays s;
    s.count = count;
    for (int i = 0; i < count; ++i) {
      s.ox[i] = coord(rng); s.oy[i] = coord(rng); s.oz[i] = coord(rng);
      const float d[3] = {i % 5 == 0 ? 0.f : normal(rng), i % 7 == 0 ? -0.f : normal(rng), normal(rng)};
      s.ix[i] = 1.f / d[0]; s.iy[i] = 1.f / d[1]; s.iz[i] = 1.f / d[2];
      s.tmin[i] = i % 3 == 0 ? 0.f : 0.5f * u01(rng);
      s.thit[i] = i % 4 == 0 ? kInf : (i % 11 == 0 ? kOccludedThit : 1.f + 5.f * u01(rng));
    }
    // Candidate pairs as a binned split makes them (adjacent along x, sharing a plane), plus arbitrary boxes,
    // some of them flat.
    FilterBox left[16], right[16];
    const int candidates = 15;
    for (int j = 0; j < candidates; ++j) {
      const float split = -1.f + 2.f * float(j + 1) / 16.f;
      if (j % 3 != 2) {
        left[j] = make_box({-1.f, -1.f, -1.f}, {split, 1.f, 0.5f});
        right[j] = make_box({split, -0.5f, -1.f}, {1.f, 1.f, 1.f});
      } else {
        const Vec3f lo{coord(rng), coord(rng), coord(rng)}, lo2{coord(rng), coord(rng), coord(rng)};
        left[j] = make_box(lo, lo + Vec3f{2.f * u01(rng), 2.f * u01(rng), j % 2 ? 0.f : 2.f * u01(rng)});
        right[j] = make_box(lo2, lo2 + Vec3f{2.f * u01(rng), 2.f * u01(rng), 2.f * u01(rng)});
      }
    }
    for (bool double_miss_counts_right : {true, false}) {
      SCOPED_TRACE("count " + std::to_string(count) + ", double_miss_counts_right " +
                   std::to_string(double_miss_counts_right));
      CandidateCounts out[16];
      kernels().count_sample_hits(s, left, right, candidates, double_miss_counts_right, out);
      for (int j = 0; j < candidates; ++j) {
        const CandidateCounts expected = scalar_counts(s, left[j], right[j], double_miss_counts_right);
        EXPECT_EQ(out[j].hits_left, expected.hits_left) << "candidate " << j;
        EXPECT_EQ(out[j].hits_right, expected.hits_right) << "candidate " << j;
        EXPECT_EQ(out[j].first_left, expected.first_left) << "candidate " << j;
        EXPECT_EQ(out[j].first_right, expected.first_right) << "candidate " << j;
        EXPECT_EQ(out[j].both_left_first, expected.both_left_first) << "candidate " << j;
        EXPECT_EQ(out[j].both_right_first, expected.both_right_first) << "candidate " << j;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Kernel, KernelIsaTest, kEveryKernelIsa, kernel_isa_name);

}  // namespace
}  // namespace dacrt
