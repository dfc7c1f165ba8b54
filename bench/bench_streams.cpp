#include "bench_streams.h"

#include <algorithm>
#include <stdexcept>

#include "rays/ray_generation.h"

namespace dacrt::bench {

BenchStreams::BenchStreams(const LoadedScene& scene, int size, int spp, uint64_t seed)
    : scene_(scene), seed_(seed), primary_(make_primary_rays(scene.camera, size, size, spp, seed)) {}

const RayStream& BenchStreams::stream(const std::string& kind, Tracer& primary_tracer) {
  if (kind == "primary") return primary_;
  if (kind != "secondary" && kind != "diffuse") throw std::invalid_argument("unknown ray kind '" + kind + "'");
  if (!primary_hits_) {
    primary_hits_.emplace();
    primary_tracer.trace_closest(primary_, *primary_hits_);
  }
  derived_ = RayStream{};  // free the previous kind's stream before making the next
  derived_ = kind == "secondary" ? make_mirror_rays(primary_, *primary_hits_, scene_.mesh, &derived_parent_)
                                 : make_diffuse_rays(primary_, *primary_hits_, scene_.mesh, seed_, &derived_parent_);
  return derived_;
}

std::vector<uint32_t> BenchStreams::origin_triangles(const std::string& kind) const {
  if (kind == "primary") return std::vector<uint32_t>(primary_.size(), HitStream::kNoHit);
  std::vector<uint32_t> out(derived_parent_.size());
  for (size_t k = 0; k < out.size(); ++k) out[k] = primary_hits_->prim[derived_parent_[k]];
  return out;
}

std::optional<size_t> BenchStreams::primary_hit_count() const {
  if (!primary_hits_) return std::nullopt;
  return static_cast<size_t>(std::count_if(primary_hits_->prim.begin(), primary_hits_->prim.end(),
                                           [](uint32_t p) { return p != HitStream::kNoHit; }));
}

}  // namespace dacrt::bench
