#pragma once
// Deterministic randomness for the procedural scenes: the same seed gives the same numbers on every run and
// every standard library (integer arithmetic up to one exact float conversion), unlike std::random_device or
// the implementation-defined std:: distributions.

#include <cmath>
#include <cstdint>

namespace dacrt {

/// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014): one
/// 64-bit add and a 64-bit finaliser per draw, good enough to scatter rocks and trees.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next() { return mix(state_ += 0x9E3779B97F4A7C15ull); }
  /// Uniform in [0, 1): the top 24 bits, so every value is exactly representable.
  float uniform() { return float(next() >> 40) * (1.f / 16777216.f); }
  float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
  /// The SplitMix64 output function, also a good stateless hash of a 64-bit key.
  static uint64_t mix(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

 private:
  uint64_t state_;
};

/// Value noise in [-1, 1] on the integer lattice, interpolated with a C1 smoothstep (Perlin's Hermite fade).
inline float value_noise_2d(float x, float z, uint64_t seed) {
  const float fx = std::floor(x), fz = std::floor(z);
  const auto ix = static_cast<int64_t>(fx), iz = static_cast<int64_t>(fz);
  auto lattice = [seed](int64_t i, int64_t k) {
    const uint64_t h = SplitMix64::mix(seed ^ SplitMix64::mix(uint64_t(i) * 0x632BE59BD9B4E019ull + uint64_t(k)));
    return float(h >> 40) * (2.f / 16777216.f) - 1.f;
  };
  const float tx = x - fx, tz = z - fz;
  const float sx = tx * tx * (3.f - 2.f * tx), sz = tz * tz * (3.f - 2.f * tz);
  const float a = lattice(ix, iz), b = lattice(ix + 1, iz), c = lattice(ix, iz + 1), d = lattice(ix + 1, iz + 1);
  return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sz;
}

/// Fractal Brownian motion: `octaves` layers of value noise, each at twice the frequency and `gain` times the
/// amplitude of the last, normalised back to about [-1, 1].
inline float fbm_2d(float x, float z, int octaves, float gain, uint64_t seed) {
  float sum = 0.f, amplitude = 1.f, norm = 0.f, frequency = 1.f;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * value_noise_2d(x * frequency, z * frequency, seed + uint64_t(o) * 0x9E37ull);
    norm += amplitude;
    amplitude *= gain;
    frequency *= 2.f;
  }
  return sum / norm;
}

}  // namespace dacrt
