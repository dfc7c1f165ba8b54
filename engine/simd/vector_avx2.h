#pragma once
// 8-lane AVX2 vectors with the interface of vector_scalar.h. Include only from a translation unit compiled with
// -mavx2 (engine/dacrt/kernels/kernels_avx2.cpp). Internal linkage, see vector_scalar.h.

#include <immintrin.h>

#include <cstdint>

namespace dacrt::simd {
namespace {

/// For compress_store: lane permutations that move the selected lanes to the front, one per 8-bit mask.
/// Built at compile time (constexpr): no code of this ISA may run before the CPU check.
struct Avx2CompressTable {
  alignas(32) uint32_t perm[256][8] = {};
  constexpr Avx2CompressTable() {
    for (int m = 0; m < 256; ++m) {
      int k = 0;
      for (int lane = 0; lane < 8; ++lane)
        if (m & (1 << lane)) perm[m][k++] = static_cast<uint32_t>(lane);
      for (; k < 8; ++k) perm[m][k] = 0;
    }
  }
};
constexpr Avx2CompressTable kAvx2Compress;

struct Avx2Isa {
  static constexpr int width = 8;
  struct F { __m256 v; };
  struct I { __m256i v; };
  struct M { __m256 v; };  // all-ones lanes

  static F load(const float* p) { return {_mm256_loadu_ps(p)}; }
  static F broadcast(float x) { return {_mm256_set1_ps(x)}; }
  static F gather(const float* base, I idx) { return {_mm256_i32gather_ps(base, idx.v, 4)}; }
  static I load_i(const uint32_t* p) { return {_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p))}; }
  static I broadcast_i(uint32_t x) { return {_mm256_set1_epi32(static_cast<int>(x))}; }
  static I gather_i(const uint32_t* base, I idx) {
    return {_mm256_i32gather_epi32(reinterpret_cast<const int*>(base), idx.v, 4)};
  }
  static void store(float* p, F a) { _mm256_storeu_ps(p, a.v); }
  static void store_i(uint32_t* p, I a) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), a.v); }
  static void store_masked(float* p, M m, F a) { _mm256_maskstore_ps(p, _mm256_castps_si256(m.v), a.v); }
  static void store_masked_i(uint32_t* p, M m, I a) {
    _mm256_maskstore_epi32(reinterpret_cast<int*>(p), _mm256_castps_si256(m.v), a.v);
  }
  static float lane(F a, int i) { alignas(32) float t[8]; _mm256_store_ps(t, a.v); return t[i]; }
  static uint32_t lane_i(I a, int i) {
    alignas(32) uint32_t t[8]; _mm256_store_si256(reinterpret_cast<__m256i*>(t), a.v); return t[i];
  }
  static F set_lane(F a, int i, float x) { alignas(32) float t[8]; _mm256_store_ps(t, a.v); t[i] = x; return {_mm256_load_ps(t)}; }

  static F add(F a, F b) { return {_mm256_add_ps(a.v, b.v)}; }
  static F sub(F a, F b) { return {_mm256_sub_ps(a.v, b.v)}; }
  static F mul(F a, F b) { return {_mm256_mul_ps(a.v, b.v)}; }
  static F div(F a, F b) { return {_mm256_div_ps(a.v, b.v)}; }
  // Same lane semantics as the scalar ternaries: min(a,b) = a < b ? a : b.
  static F min(F a, F b) { return {_mm256_blendv_ps(b.v, a.v, _mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ))}; }
  static F max(F a, F b) { return {_mm256_blendv_ps(b.v, a.v, _mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ))}; }
  static F abs(F a) { return {_mm256_andnot_ps(_mm256_set1_ps(-0.f), a.v)}; }

  static M lt(F a, F b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ)}; }
  static M le(F a, F b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ)}; }
  static M gt(F a, F b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ)}; }
  static M eq(F a, F b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ)}; }
  static M neq(F a, F b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_NEQ_UQ)}; }
  static M lt_u(I a, I b) {
    // AVX2 has only signed compares: flip the sign bit of both sides.
    const __m256i bias = _mm256_set1_epi32(static_cast<int>(0x80000000u));
    return {_mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_xor_si256(b.v, bias), _mm256_xor_si256(a.v, bias)))};
  }
  static M eq_i(I a, I b) { return {_mm256_castsi256_ps(_mm256_cmpeq_epi32(a.v, b.v))}; }
  static M mand(M a, M b) { return {_mm256_and_ps(a.v, b.v)}; }
  static M mor(M a, M b) { return {_mm256_or_ps(a.v, b.v)}; }
  static M mandnot(M a, M b) { return {_mm256_andnot_ps(b.v, a.v)}; }
  static M mnot(M a) { return {_mm256_xor_ps(a.v, _mm256_castsi256_ps(_mm256_set1_epi32(-1)))}; }
  static bool any(M a) { return _mm256_movemask_ps(a.v) != 0; }
  static uint32_t bits(M a) { return static_cast<uint32_t>(_mm256_movemask_ps(a.v)); }
  static M first_lanes(int n) {
    const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    return {_mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_set1_epi32(n), lanes))};
  }

  static F select(M m, F a, F b) { return {_mm256_blendv_ps(b.v, a.v, m.v)}; }
  static I select_i(M m, I a, I b) {
    return {_mm256_castps_si256(_mm256_blendv_ps(_mm256_castsi256_ps(b.v), _mm256_castsi256_ps(a.v), m.v))};
  }
  static int compress_store(uint32_t* out, M m, I values) {
    const uint32_t mask = bits(m);
    const __m256i perm = _mm256_load_si256(reinterpret_cast<const __m256i*>(kAvx2Compress.perm[mask]));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_permutevar8x32_epi32(values.v, perm));
    return __builtin_popcount(mask);
  }
};

}  // namespace
}  // namespace dacrt::simd
