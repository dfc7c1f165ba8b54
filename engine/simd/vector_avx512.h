#pragma once
// 16-lane AVX-512 vectors with the interface of vector_scalar.h. Include only from a translation unit compiled
// with -mavx512f (engine/dacrt/kernels/kernels_avx512.cpp). Internal linkage, see vector_scalar.h.

#include <immintrin.h>

#include <cstdint>

namespace dacrt::simd {
namespace {

struct Avx512Isa {
  static constexpr int width = 16;
  struct F { __m512 v; };
  struct I { __m512i v; };
  struct M { __mmask16 v; };

  static F load(const float* p) { return {_mm512_loadu_ps(p)}; }
  static F broadcast(float x) { return {_mm512_set1_ps(x)}; }
  static F gather(const float* base, I idx) { return {_mm512_i32gather_ps(idx.v, base, 4)}; }
  static I load_i(const uint32_t* p) { return {_mm512_loadu_si512(p)}; }
  static I broadcast_i(uint32_t x) { return {_mm512_set1_epi32(static_cast<int>(x))}; }
  static I gather_i(const uint32_t* base, I idx) { return {_mm512_i32gather_epi32(idx.v, base, 4)}; }
  static void store(float* p, F a) { _mm512_storeu_ps(p, a.v); }
  static void store_i(uint32_t* p, I a) { _mm512_storeu_si512(p, a.v); }
  static void store_masked(float* p, M m, F a) { _mm512_mask_storeu_ps(p, m.v, a.v); }
  static void store_masked_i(uint32_t* p, M m, I a) { _mm512_mask_storeu_epi32(p, m.v, a.v); }
  static float lane(F a, int i) { alignas(64) float t[16]; _mm512_store_ps(t, a.v); return t[i]; }
  static uint32_t lane_i(I a, int i) { alignas(64) uint32_t t[16]; _mm512_store_si512(t, a.v); return t[i]; }
  static F set_lane(F a, int i, float x) {
    return {_mm512_mask_mov_ps(a.v, static_cast<__mmask16>(1u << i), _mm512_set1_ps(x))};
  }

  static F add(F a, F b) { return {_mm512_add_ps(a.v, b.v)}; }
  static F sub(F a, F b) { return {_mm512_sub_ps(a.v, b.v)}; }
  static F mul(F a, F b) { return {_mm512_mul_ps(a.v, b.v)}; }
  static F div(F a, F b) { return {_mm512_div_ps(a.v, b.v)}; }
  static F min(F a, F b) { return {_mm512_mask_mov_ps(b.v, _mm512_cmp_ps_mask(a.v, b.v, _CMP_LT_OQ), a.v)}; }
  static F max(F a, F b) { return {_mm512_mask_mov_ps(b.v, _mm512_cmp_ps_mask(a.v, b.v, _CMP_GT_OQ), a.v)}; }
  static F abs(F a) { return {_mm512_castsi512_ps(_mm512_and_si512(_mm512_castps_si512(a.v), _mm512_set1_epi32(0x7fffffff)))}; }

  static M lt(F a, F b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_LT_OQ)}; }
  static M le(F a, F b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_LE_OQ)}; }
  static M gt(F a, F b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_GT_OQ)}; }
  static M eq(F a, F b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_EQ_OQ)}; }
  static M neq(F a, F b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_NEQ_UQ)}; }
  static M lt_u(I a, I b) { return {_mm512_cmplt_epu32_mask(a.v, b.v)}; }
  static M eq_i(I a, I b) { return {_mm512_cmpeq_epi32_mask(a.v, b.v)}; }
  static M mand(M a, M b) { return {static_cast<__mmask16>(a.v & b.v)}; }
  static M mor(M a, M b) { return {static_cast<__mmask16>(a.v | b.v)}; }
  static M mandnot(M a, M b) { return {static_cast<__mmask16>(a.v & ~b.v)}; }
  static M mnot(M a) { return {static_cast<__mmask16>(~a.v)}; }
  static bool any(M a) { return a.v != 0; }
  static uint32_t bits(M a) { return a.v; }
  static M first_lanes(int n) { return {static_cast<__mmask16>(n >= 16 ? 0xffffu : ((1u << (n < 0 ? 0 : n)) - 1u))}; }

  static F select(M m, F a, F b) { return {_mm512_mask_mov_ps(b.v, m.v, a.v)}; }
  static I select_i(M m, I a, I b) { return {_mm512_mask_mov_epi32(b.v, m.v, a.v)}; }
  static int compress_store(uint32_t* out, M m, I values) {
    // Store the compressed vector whole (no masked store: those are slow on some cores); callers leave room.
    _mm512_storeu_si512(out, _mm512_maskz_compress_epi32(m.v, values.v));
    return __builtin_popcount(m.v);
  }
};

}  // namespace
}  // namespace dacrt::simd
