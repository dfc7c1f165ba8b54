#include "dacrt/ray_sampler.h"

#include <algorithm>

namespace dacrt {
namespace {

uint64_t mix64(uint64_t x) {  // splitmix64 finaliser
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

void sample_rays(const RayArrays& rays, size_t begin, size_t ray_count, int sample_count, RaySampling method,
                 uint64_t node_key, SampleRays& out) {
  const int n = static_cast<int>(std::min<size_t>(ray_count, size_t(sample_count)));
  uint64_t state = mix64(node_key);
  const double stride = double(ray_count) / double(n);
  const double offset = double(state >> 11) * (1.0 / 9007199254740992.0) * stride;
  for (int s = 0; s < n; ++s) {
    size_t pick = 0;
    switch (method) {
      case RaySampling::strided: pick = std::min(ray_count - 1, size_t(offset + s * stride)); break;
      case RaySampling::random: state = mix64(state); pick = size_t(state % ray_count); break;
      case RaySampling::first: pick = size_t(s); break;
    }
    const size_t id = begin + pick;
    out.ox[s] = rays.ox[id]; out.oy[s] = rays.oy[id]; out.oz[s] = rays.oz[id];
    out.ix[s] = rays.ix[id]; out.iy[s] = rays.iy[id]; out.iz[s] = rays.iz[id];
    out.tmin[s] = rays.tmin[id]; out.thit[s] = rays.thit[id];
  }
  out.count = n;
}

}  // namespace dacrt
