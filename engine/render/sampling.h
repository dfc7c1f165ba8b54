#pragma once
// Random numbers and warps of the path tracer. Every random number is a pure function of
// (seed, pixel, sample, bounce, dimension): no generator state is shared between paths, so an image is the same
// for any thread count, any order of shading and any split of the work into waves.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "math/vec3.h"

namespace dacrt {

/// SplitMix64's finaliser (Steele, Lea, Flood, OOPSLA 2014): a bijective avalanche mix used as a stateless hash.
inline uint64_t mix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// What each random number of a path vertex is for. Fixed slots (not a running counter) so that turning a stage
/// on or off never shifts the numbers another stage sees: an image rendered with every effect forced on uses
/// the same numbers for the same decisions.
enum class Dim : uint32_t {
  jitter = 0,       ///< (uniform2) the sample's position in its pixel
  lobe,             ///< which BSDF lobe is sampled
  direction,        ///< (uniform2) the sampled direction
  light_pick,       ///< which light next-event estimation samples
  light_point,      ///< (uniform2) where on an emissive triangle
  roulette,
  alpha_layers = 64,          ///< + layer: stochastic (BLEND) alpha of the camera/bounce ray's cut-out hits
  shadow_alpha_layers = 128,  ///< + layer: the same for a shadow ray's hits
};

/// The random numbers of one vertex of one path. A path is named by its id, sample * pixels + pixel (a
/// bijection of (pixel, sample)), so the key (seed, id, bounce) is the key (seed, pixel, sample, bounce); the
/// seed is hashed once per render (seed_key), the vertex twice, each dimension once.
class PathRandom {
 public:
  static uint64_t seed_key(uint64_t seed) { return mix64(seed ^ kDomain); }

  PathRandom(uint64_t seed_key, uint64_t path_id, uint32_t bounce)
      : base_(mix64(mix64(seed_key + path_id) + bounce)) {}

  /// Uniform in [0, 1): the top 24 bits, so every value is an exact float and 1 is never returned.
  float uniform(Dim dimension, uint32_t layer = 0) const {
    return static_cast<float>(mix64(base_ + static_cast<uint32_t>(dimension) + layer) >> 40) * 0x1p-24f;
  }
  /// Two independent uniforms from one hash (bits 40..63 and 16..39), for the 2D dimensions (jitter,
  /// direction, light point): `dimension` names the pair.
  void uniform2(Dim dimension, float& u, float& v) const {
    const uint64_t h = mix64(base_ + static_cast<uint32_t>(dimension));
    u = static_cast<float>(h >> 40) * 0x1p-24f;
    v = static_cast<float>((h >> 16) & 0xffffffull) * 0x1p-24f;
  }

 private:
  static constexpr uint64_t kDomain = 0x7061746874726163ull;  // "pathtrac": apart from ray_generation's domains
  uint64_t base_;
};

inline constexpr float kPi = std::numbers::pi_v<float>;
inline constexpr float kInvPi = std::numbers::inv_pi_v<float>;

/// Rec. 709 luminance: how lights and lobes are weighted for sampling (never for the estimate itself).
inline float luminance(const Vec3f& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }
inline Vec3f hadamard(const Vec3f& a, const Vec3f& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline float max_component(const Vec3f& v) { return std::max(v.x, std::max(v.y, v.z)); }
inline bool is_black(const Vec3f& v) { return !(v.x > 0.f || v.y > 0.f || v.z > 0.f); }

/// An orthonormal basis (t, b, n) completing the unit vector n, branch-free (Duff et al., "Building an
/// Orthonormal Basis, Revisited", JCGT 6(1), 2017).
struct Frame {
  Vec3f t, b, n;
  explicit Frame(const Vec3f& normal) : n(normal) {
    const float sign = std::copysign(1.f, n.z);
    const float a = -1.f / (sign + n.z);
    const float c = n.x * n.y * a;
    t = {1.f + sign * n.x * n.x * a, sign * c, -sign * n.x};
    b = {c, sign + n.y * n.y * a, -n.y};
  }
  Frame(const Vec3f& tangent, const Vec3f& bitangent, const Vec3f& normal) : t(tangent), b(bitangent), n(normal) {}
  Vec3f to_local(const Vec3f& v) const { return {dot(v, t), dot(v, b), dot(v, n)}; }
  Vec3f to_world(const Vec3f& v) const { return t * v.x + b * v.y + n * v.z; }
};

/// Malley's method: a uniform point of the unit disk lifted to the hemisphere has density cos(theta)/pi.
inline Vec3f sample_cosine_hemisphere(float u1, float u2) {
  const float r = std::sqrt(u1);
  const float phi = 2.f * kPi * u2;
  return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.f, 1.f - u1))};
}

/// Barycentric weights (of vertices b and c) of a uniform point on a triangle (Shirley's square-root warp).
inline void sample_uniform_triangle(float u1, float u2, float& beta, float& gamma) {
  const float s = std::sqrt(u1);
  beta = s * (1.f - u2);
  gamma = s * u2;
}

/// Veach's power heuristic (beta = 2) for one sample from each of two strategies; 0 when both pdfs are 0.
inline float power_heuristic(float pdf_a, float pdf_b) {
  const float a = pdf_a * pdf_a, b = pdf_b * pdf_b;
  return a + b > 0.f ? a / (a + b) : 0.f;
}

}  // namespace dacrt
