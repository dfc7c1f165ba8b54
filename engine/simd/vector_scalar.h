#pragma once
// One-lane "vector" with the same interface as vector_avx2.h and vector_avx512.h, so every DACRT kernel is
// written once (engine/dacrt/kernels/*_impl.h) and its scalar instantiation is the portable fallback.
// Contents have internal linkage: each kernel translation unit is compiled with its own ISA flags, and no
// inline function may be shared (and so merged by the linker) between them.

#include <cstdint>
#include <cstring>

namespace dacrt::simd {
namespace {

struct ScalarIsa {
  static constexpr int width = 1;
  struct F { float v; };
  struct I { uint32_t v; };
  struct M { bool v; };

  static F load(const float* p) { return {*p}; }
  static F broadcast(float x) { return {x}; }
  static F gather(const float* base, I idx) { return {base[idx.v]}; }
  static I load_i(const uint32_t* p) { return {*p}; }
  static I broadcast_i(uint32_t x) { return {x}; }
  static I gather_i(const uint32_t* base, I idx) { return {base[idx.v]}; }
  static void store(float* p, F a) { *p = a.v; }
  static void store_i(uint32_t* p, I a) { *p = a.v; }
  static void store_masked(float* p, M m, F a) { if (m.v) *p = a.v; }
  static void store_masked_i(uint32_t* p, M m, I a) { if (m.v) *p = a.v; }
  static float lane(F a, int) { return a.v; }
  static uint32_t lane_i(I a, int) { return a.v; }
  static F set_lane(F, int, float x) { return {x}; }

  static F add(F a, F b) { return {a.v + b.v}; }
  static F sub(F a, F b) { return {a.v - b.v}; }
  static F mul(F a, F b) { return {a.v * b.v}; }
  static F div(F a, F b) { return {a.v / b.v}; }
  // min/max are only applied to non-NaN values in the kernels (the slab test never forms 0 * inf, engine/dacrt).
  static F min(F a, F b) { return {a.v < b.v ? a.v : b.v}; }
  static F max(F a, F b) { return {a.v > b.v ? a.v : b.v}; }
  static F abs(F a) { float r = a.v; uint32_t u; std::memcpy(&u, &r, 4); u &= 0x7fffffffu; std::memcpy(&r, &u, 4); return {r}; }

  static M lt(F a, F b) { return {a.v < b.v}; }
  static M le(F a, F b) { return {a.v <= b.v}; }
  static M gt(F a, F b) { return {a.v > b.v}; }
  static M eq(F a, F b) { return {a.v == b.v}; }
  static M neq(F a, F b) { return {a.v != b.v}; }
  static M lt_u(I a, I b) { return {a.v < b.v}; }
  static M eq_i(I a, I b) { return {a.v == b.v}; }
  static M mand(M a, M b) { return {a.v && b.v}; }
  static M mor(M a, M b) { return {a.v || b.v}; }
  static M mandnot(M a, M b) { return {a.v && !b.v}; }  ///< a and not b
  static M mnot(M a) { return {!a.v}; }
  static bool any(M a) { return a.v; }
  static uint32_t bits(M a) { return a.v ? 1u : 0u; }
  static M first_lanes(int n) { return {n > 0}; }

  static F select(M m, F a, F b) { return m.v ? a : b; }
  static I select_i(M m, I a, I b) { return m.v ? a : b; }
  /// Writes the lanes of `values` selected by m contiguously to out; returns how many. May write up to
  /// `width` elements (the unselected tail is garbage), callers leave room.
  static int compress_store(uint32_t* out, M m, I values) { *out = values.v; return m.v ? 1 : 0; }
};

}  // namespace
}  // namespace dacrt::simd
