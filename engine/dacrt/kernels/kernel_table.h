#pragma once
// The hot loops of DACRT behind one table of function pointers, compiled once per ISA (scalar, AVX2, AVX-512)
// from the same templates (kernels_impl.h) and chosen at run time. `afra` and `ours` call the same table: any
// speed difference between them is the method's, not the kernels'.

#include <cstddef>
#include <cstdint>

#include "dacrt/triangle_record.h"
#include "trace/tracer.h"

namespace dacrt {

/// The tracer's working copy of a ray stream, structure of arrays, 40 bytes per ray. DACRT partitions these
/// records physically (ray_partition.h), as Áfra does, so that every node's rays are contiguous: the filter and
/// the leaf read them with plain vector loads, and incoherent streams cost no cache miss per ray and node.
/// thit starts at the ray's tmax and shrinks as hits are found; an occluded shadow ray gets thit = kOccludedThit
/// so that every later box and triangle test rejects it. The direction is kept only as its reciprocal: the
/// watertight test derives its shear from it (kernels_impl.h), so the records need no copy of d.
struct RayArrays {
  float *ox, *oy, *oz;
  float *ix, *iy, *iz;  ///< 1/d; +-inf for a zero component (the slab test never multiplies it by 0)
  float* tmin;
  float* thit;
  uint32_t* prim;       ///< closest (or any) hit so far, HitStream::kNoHit when none
  uint32_t* ray;        ///< index of the ray in the caller's stream
};
inline constexpr float kOccludedThit = -1.f;

/// A child box as the filter sees it: already padded outward (engine/dacrt/conservative_box.h).
struct FilterBox {
  float lo[3], hi[3];
};

/// Sampled rays copied out contiguously, so the candidate tests read no index arrays.
inline constexpr int kMaxSamples = 256;
struct SampleRays {
  alignas(64) float ox[kMaxSamples], oy[kMaxSamples], oz[kMaxSamples];
  alignas(64) float ix[kMaxSamples], iy[kMaxSamples], iz[kMaxSamples];
  alignas(64) float tmin[kMaxSamples], thit[kMaxSamples];
  int count = 0;
};

/// Nabata et al. Algorithm 2, per candidate split j: how many samples hit V_L and V_R (c_L, c_R) and how many
/// enter V_L first or V_R first (n_L, n_R); and, of the samples that meet both boxes, how many enter each first
/// (the only rays whose hits the order lets cull the other child: DacrtConfig::order_from_rays_meeting_both).
struct CandidateCounts {
  uint32_t hits_left = 0, hits_right = 0, first_left = 0, first_right = 0;
  uint32_t both_left_first = 0, both_right_first = 0;
};

struct KernelTable {
  const char* name;
  int width;  ///< SIMD lanes
  /// Tests the live segments [tmin, thit] of records [begin, begin + n) against the box and sets bit k of
  /// `inside` (64 per word, n bits) when record begin + k meets it. Returns how many do.
  size_t (*classify_rays)(const RayArrays&, const FilterBox&, size_t begin, size_t n, uint64_t* inside);
  /// Brute force: records [begin, begin + n) against every triangle of tris (9 floats each in `vertices`),
  /// the watertight test of Woop, Benthin and Wald (JCGT 2013). Closest hit: smaller t wins, ties the lower index.
  void (*leaf_closest)(const RayArrays&, const float* vertices, size_t begin, size_t ray_count,
                       const TriangleRecord* tris, size_t tri_count);
  /// Any hit: the first accepted triangle marks the ray occluded.
  void (*leaf_any)(const RayArrays&, const float* vertices, size_t begin, size_t ray_count,
                   const TriangleRecord* tris, size_t tri_count);
  /// Nabata et al. Algorithm 2 for all samples against `candidate_count` pairs of boxes.
  void (*count_sample_hits)(const SampleRays&, const FilterBox* left, const FilterBox* right, int candidate_count,
                            bool double_miss_counts_right, CandidateCounts* out);
};

/// The kernels for `isa`; `automatic` takes the widest the CPU supports and DACRT_MAX_ISA allows
/// (simd/cpu_isa.h). Throws std::invalid_argument if the CPU or the build lacks the requested ISA, if
/// DACRT_MAX_ISA forbids it, or if DACRT_MAX_ISA holds no ISA name.
const KernelTable& kernels_for(KernelIsa isa);

// Per-ISA tables, defined in kernels_<isa>.cpp.
const KernelTable& scalar_kernels();
const KernelTable* avx2_kernels();    ///< nullptr when the build has no AVX2 kernels
const KernelTable* avx512_kernels();  ///< nullptr when the build has no AVX-512 kernels

}  // namespace dacrt
