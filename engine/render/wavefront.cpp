#include "render/wavefront.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include "rays/ray_generation.h"
#include "render/bsdf.h"
#include "render/sampling.h"
#include "render/shading_normal.h"

namespace dacrt {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// Adds one trace call's counters and times (TraceStats::merge_counters leaves times to the caller).
void accumulate(TraceStats& into, const TraceStats& call) {
  into.merge_counters(call);
  into.setup_ms += call.setup_ms;
  into.traverse_ms += call.traverse_ms;
  into.trace_ms += call.trace_ms;
}

void copy_ray(const RayStream& from, size_t i, RayStream& to, size_t j) {
  to.ox[j] = from.ox[i];
  to.oy[j] = from.oy[i];
  to.oz[j] = from.oz[i];
  to.dx[j] = from.dx[i];
  to.dy[j] = from.dy[i];
  to.dz[j] = from.dz[i];
  to.tmin[j] = from.tmin[i];
  to.tmax[j] = from.tmax[i];
}

/// The origin just past a cut-away hit, on the side the ray travels to: the continuation neither re-hits the
/// same plane nor skips a surface behind it.
Vec3f past_the_surface(const SurfaceHit& h, const Vec3f& d) {
  return offset_ray_origin(h.p, dot(d, h.ng) > 0.f ? h.ng : -h.ng, h.scale);
}

}  // namespace

/// Ray counts of one bounce, summed over blocks (integer sums: the same for any thread count).
struct WavefrontIntegrator::Counters {
  std::atomic<uint64_t> refraction{0};
  std::atomic<uint64_t> nonfinite{0};
};

void WaveFilm::reset(size_t paths, bool aovs) {
  radiance.assign(paths, Vec3f{});
  covered.assign(paths, 0);
  if (aovs) {
    albedo.assign(paths, Vec3f{});
    normal.assign(paths, Vec3f{});
    depth.assign(paths, 0.f);
  } else {
    albedo.clear();
    normal.clear();
    depth.clear();
  }
}

WavefrontIntegrator::WavefrontIntegrator(const RenderContext& context, RenderStatistics& statistics,
                                         ProgressTracker& progress)
    : c_(context),
      statistics_(statistics),
      progress_(progress),
      pixels_(uint64_t(context.settings.width) * uint64_t(context.settings.height)),
      seed_key_(PathRandom::seed_key(context.settings.seed)) {}

BounceStatistics& WavefrontIntegrator::bounce_statistics(int bounce) {
  while (statistics_.bounces.size() <= size_t(bounce)) {
    statistics_.bounces.emplace_back();
    statistics_.bounces.back().bounce = int(statistics_.bounces.size()) - 1;
  }
  return statistics_.bounces[size_t(bounce)];
}

TraceStats WavefrontIntegrator::trace_closest(const RayStream& rays, HitStream& hits) {
  const TraceStats stats = c_.tracer.trace_closest(rays, hits);
  throw_if_cancelled(c_.settings.cancel);
  return stats;
}

TraceStats WavefrontIntegrator::trace_any(const RayStream& rays, OcclusionStream& occluded) {
  const TraceStats stats = c_.tracer.trace_any(rays, occluded);
  throw_if_cancelled(c_.settings.cancel);
  return stats;
}

void WavefrontIntegrator::generate_camera_rays(uint64_t first, size_t count) {
  rays_.resize(count);
  states_.resize(count);  // default-initialised: untouched pages cost nothing where camera rays miss
  // A camera path's state is known (path i, throughput 1, no pdf): it is only written when alpha
  // continuations need its `travelled`; shading then writes the survivors' states in place.
  implicit_states_ = !c_.effects.alpha_test;
  const bool write_states = !implicit_states_;
  const uint64_t width = uint64_t(c_.settings.width);
  const Vec3f eye = c_.camera.eye();
  c_.parallel.for_blocks(count, [&](size_t begin, size_t end) {
    // Divide once per block, then step through the pixels (ids are sample-major: pixel = id mod pixels).
    uint64_t pixel = (first + begin) % pixels_;
    uint64_t x = pixel % width, y = pixel / width;
    for (size_t i = begin; i < end; ++i) {
      const PathRandom rng(seed_key_, first + i, 0);
      float jx, jy;
      rng.uniform2(Dim::jitter, jx, jy);
      rays_.set(i, eye, c_.camera.direction(float(x) + jx, float(y) + jy), 0.f, kInfinity);
      if (write_states) states_[i] = PathState{static_cast<uint32_t>(i), 0.f, 0.f, Vec3f{1.f, 1.f, 1.f}};
      if (++pixel == pixels_) {
        pixel = x = y = 0;
      } else if (++x == width) {
        x = 0;
        ++y;
      }
    }
  });
}

void WavefrontIntegrator::set_camera_footprint(SurfaceHit& h, uint32_t path) const {
  // The differentials of the pixel's centre (the jitter moves a ray within its pixel, not the footprint):
  // the directions through the next pixel to the right and below, from the eye, which is also where every
  // continuation of a camera ray starts its line.
  const uint64_t pixel = (wave_first_ + path) % pixels_;
  const float x = float(pixel % uint64_t(c_.settings.width)) + 0.5f;
  const float y = float(pixel / uint64_t(c_.settings.width)) + 0.5f;
  const Vec3f centre = c_.camera.direction(x, y);
  const Vec3f d = normalize(h.p - c_.camera.eye());
  c_.shader.set_footprint(h, c_.camera.eye(), d + (c_.camera.direction(x + 1.f, y) - centre),
                          d + (c_.camera.direction(x, y + 1.f) - centre));
}

void WavefrontIntegrator::render_wave(uint64_t first, size_t count, uint64_t wave, WaveFilm& film) {
  wave_first_ = first;
  const EffectSet& fx = c_.effects;

  auto start = Clock::now();
  film.reset(count, c_.settings.aovs);
  generate_camera_rays(first, count);
  statistics_.shade_ms += ms_since(start);

  for (int bounce = 0;; ++bounce) {
    BounceStatistics& stats = bounce_statistics(bounce);
    const size_t n = rays_.size();
    (bounce == 0 ? stats.primary_rays : stats.secondary_rays) += n;

    progress_.phase(wave, bounce, /*trace=*/true, n);
    start = Clock::now();
    accumulate(stats.closest, trace_closest(rays_, hits_));
    stats.trace_ms += ms_since(start);
    if (fx.alpha_test) {
      // The alpha tests are shading, the continuation traces tracing.
      start = Clock::now();
      const double traced = continue_through_cutouts(bounce, stats);
      stats.trace_ms += traced;
      stats.shade_ms += ms_since(start) - traced;
    }

    progress_.phase(wave, bounce, /*trace=*/false, n);
    start = Clock::now();
    alive_.assign(n, 0);
    Counters counters;
    const bool shadows = fx.direct_lighting && !c_.lights.empty() && bounce < fx.max_depth;
    shade(bounce, film, counters);
    stats.refraction_rays += counters.refraction.load();
    statistics_.nonfinite_contributions += counters.nonfinite.load();
    if (shadows) gather_shadow_rays();
    stats.shade_ms += ms_since(start);

    if (shadows && shadow_rays_.size() > 0) {
      stats.shadow_rays += shadow_rays_.size();
      start = Clock::now();
      const double traced = trace_shadows(bounce, stats);
      stats.trace_ms += traced;
      stats.shade_ms += ms_since(start) - traced;
      start = Clock::now();
      // One shadow ray per path: the additions touch distinct paths, in any order.
      c_.parallel.for_blocks(shadow_rays_.size(), [&](size_t begin, size_t end) {
        for (size_t j = begin; j < end; ++j) {
          if (!occluded_[j]) film.radiance[shadow_path_[j]] += shadow_light_[j];
        }
      });
      stats.shade_ms += ms_since(start);
    }

    start = Clock::now();
    compact_live_paths();
    stats.shade_ms += ms_since(start);
    if (rays_.size() == 0 || bounce >= fx.max_depth) break;
  }
}

void WavefrontIntegrator::gather_shadow_rays() {
  const size_t blocks = block_shadows_.size();
  std::vector<size_t> offsets(blocks + 1, 0);
  for (size_t b = 0; b < blocks; ++b) offsets[b + 1] = offsets[b] + block_shadows_[b].size();
  const size_t m = offsets[blocks];
  shadow_rays_.resize(m);
  shadow_light_.resize(m);
  shadow_path_.resize(m);
  c_.parallel.for_blocks(blocks * ParallelRunner::kBlock, [&](size_t begin, size_t) {
    const size_t b = begin / ParallelRunner::kBlock;
    size_t j = offsets[b];
    for (const ShadowRecord& r : block_shadows_[b]) {
      shadow_rays_.set(j, r.origin, r.direction, 0.f, r.tmax);
      shadow_light_[j] = r.light;
      shadow_path_[j] = r.path;
      ++j;
    }
  });
}

void WavefrontIntegrator::compact_live_paths() {
  implicit_states_ = false;  // shading wrote every survivor's state
  const size_t live = c_.parallel.compact_in_place(alive_, rays_.size(), [&](size_t from, size_t to) {
    copy_ray(rays_, from, rays_, to);
    states_[to] = states_[from];
  });
  rays_.resize(live);
  states_.resize(live);
}

double WavefrontIntegrator::continue_through_cutouts(int bounce, BounceStatistics& stats) {
  double traced = 0.0;
  const SurfaceShader& shader = c_.shader;
  const size_t n = rays_.size();
  // The first layer tests every hit; later layers only the rays that were just continued.
  list_.resize(n);
  for (size_t i = 0; i < n; ++i) list_[i] = static_cast<uint32_t>(i);
  for (int layer = 0; layer < kMaxAlphaLayers && !list_.empty(); ++layer) {
    const size_t m = list_.size();
    flags_.assign(m, 0);
    c_.parallel.for_blocks(m, [&](size_t begin, size_t end) {
      for (size_t j = begin; j < end; ++j) {
        const uint32_t i = list_[j];
        if (!hits_.hit(i)) continue;
        if (!shader.may_pass_through(hits_.prim[i])) continue;
        const Vec3f d = rays_.direction(i);
        const SurfaceHit h = shader.hit(hits_.prim[i], rays_.origin(i), d, hits_.t[i], false);
        // A culled back face (glTF doubleSided false) is passed like a cut-out, before its alpha is read.
        flags_[j] = shader.culled(h, d) ||
                    shader.cut_out(h, random(states_[i].path, bounce).uniform(Dim::alpha_layers, uint32_t(layer)));
      }
    });
    std::vector<uint32_t> positions;
    c_.parallel.kept_indices(flags_, m, positions);
    next_list_.resize(positions.size());
    for (size_t k = 0; k < positions.size(); ++k) next_list_[k] = list_[positions[k]];
    const size_t cut = next_list_.size();
    if (cut == 0) break;
    scratch_rays_.resize(cut);
    c_.parallel.for_blocks(cut, [&](size_t begin, size_t end) {
      for (size_t k = begin; k < end; ++k) {
        const uint32_t i = next_list_[k];
        const float t = hits_.t[i];
        const Vec3f d = rays_.direction(i);
        const SurfaceHit h = shader.hit(hits_.prim[i], rays_.origin(i), d, t, false);
        const float tmax = rays_.tmax[i] == kInfinity ? kInfinity : std::fmax(0.f, rays_.tmax[i] - t);
        scratch_rays_.set(k, past_the_surface(h, d), d, 0.f, tmax);
        states_[i].travelled += t;
      }
    });
    stats.secondary_rays += cut;
    stats.continuation_rays += cut;
    const auto start = Clock::now();
    accumulate(stats.closest, trace_closest(scratch_rays_, scratch_hits_));
    traced += ms_since(start);
    c_.parallel.for_blocks(cut, [&](size_t begin, size_t end) {
      for (size_t k = begin; k < end; ++k) {
        const uint32_t i = next_list_[k];
        copy_ray(scratch_rays_, k, rays_, i);
        hits_.t[i] = scratch_hits_.t[k];
        hits_.prim[i] = scratch_hits_.prim[k];
      }
    });
    list_.swap(next_list_);
  }
  return traced;
}

double WavefrontIntegrator::trace_shadows(int bounce, BounceStatistics& stats) {
  const auto start = Clock::now();
  accumulate(stats.shadow, trace_any(shadow_rays_, occluded_));
  double traced = ms_since(start);
  if (c_.effects.alpha_test) traced += resolve_cutout_shadows(bounce, stats);
  return traced;
}

double WavefrontIntegrator::resolve_cutout_shadows(int bounce, BounceStatistics& stats) {
  double traced = 0.0;
  // Any-hit cannot ask whether a blocker is cut away, so the blocked rays are traced again, closest hit first,
  // layer by layer: a cut-away blocker (or a culled back face) lets the ray continue behind it, any other
  // blocker keeps it occluded.
  const SurfaceShader& shader = c_.shader;
  list_.clear();
  for (size_t j = 0; j < occluded_.size(); ++j) {
    if (occluded_[j]) list_.push_back(static_cast<uint32_t>(j));
  }
  for (int layer = 0; layer < kMaxAlphaLayers && !list_.empty(); ++layer) {
    const size_t m = list_.size();
    scratch_rays_.resize(m);
    for (size_t k = 0; k < m; ++k) copy_ray(shadow_rays_, list_[k], scratch_rays_, k);
    stats.shadow_rays += m;
    const auto start = Clock::now();
    accumulate(stats.shadow, trace_closest(scratch_rays_, scratch_hits_));
    traced += ms_since(start);
    flags_.assign(m, 0);  // 1: continue behind a cut-away blocker
    c_.parallel.for_blocks(m, [&](size_t begin, size_t end) {
      for (size_t k = begin; k < end; ++k) {
        const uint32_t j = list_[k];
        if (!scratch_hits_.hit(k)) {
          occluded_[j] = 0;
          continue;
        }
        const uint32_t triangle = scratch_hits_.prim[k];
        if (!shader.may_pass_through(triangle)) continue;
        const float t = scratch_hits_.t[k];
        const Vec3f d = scratch_rays_.direction(k);
        const SurfaceHit h = shader.hit(triangle, scratch_rays_.origin(k), d, t, false);
        const float u = random(shadow_path_[j], bounce).uniform(Dim::shadow_alpha_layers, uint32_t(layer));
        if (!shader.culled(h, d) && !shader.cut_out(h, u)) continue;
        const float tmax = scratch_rays_.tmax[k] == kInfinity ? kInfinity : std::fmax(0.f, scratch_rays_.tmax[k] - t);
        shadow_rays_.set(j, past_the_surface(h, d), d, 0.f, tmax);
        flags_[k] = 1;
      }
    });
    next_list_.clear();
    for (size_t k = 0; k < m; ++k) {
      if (flags_[k]) next_list_.push_back(list_[k]);
    }
    list_.swap(next_list_);
  }
  return traced;
}

void WavefrontIntegrator::shade(int bounce, WaveFilm& film, Counters& counters) {
  const EffectSet& fx = c_.effects;
  const SurfaceShader& shader = c_.shader;
  const LightSampler& lights = c_.lights;
  const bool aovs = c_.settings.aovs && bounce == 0;
  const bool last = bounce >= fx.max_depth;
  const bool nee = fx.direct_lighting && !lights.empty() && !last;
  const bool roulette = fx.russian_roulette && bounce >= 2;
  const size_t n = rays_.size();
  if (nee) {
    block_shadows_.resize((n + ParallelRunner::kBlock - 1) / ParallelRunner::kBlock);
  } else {
    block_shadows_.clear();
  }

  c_.parallel.for_blocks(n, [&](size_t begin, size_t end) {
    uint64_t refraction = 0, nonfinite = 0;
    std::vector<ShadowRecord>* shadows = nee ? &block_shadows_[begin / ParallelRunner::kBlock] : nullptr;
    if (shadows) shadows->clear();
    auto add = [&](uint32_t path, const Vec3f& l) {
      // The guard behind "never a NaN pixel": a contribution that is not finite is dropped and counted
      // (statistics.nonfinite_contributions, expected 0), never written.
      if (is_finite(l)) {
        film.radiance[path] += l;
      } else {
        ++nonfinite;
      }
    };
    for (size_t i = begin; i < end; ++i) {
      // A copy: the continuation overwrites slot i in place at the end of this iteration.
      const PathState s =
          implicit_states_ ? PathState{static_cast<uint32_t>(i), 0.f, 0.f, Vec3f{1.f, 1.f, 1.f}} : states_[i];
      const Vec3f d = rays_.direction(i);
      if (!hits_.hit(i)) {
        if (fx.environment) add(s.path, hadamard(s.throughput, c_.environment.radiance(d)));
        continue;
      }
      const uint32_t triangle = hits_.prim[i];
      const float t = hits_.t[i];
      SurfaceHit h = shader.hit(triangle, rays_.origin(i), d, t);
      if (bounce == 0) {
        film.covered[s.path] = 1;
        if (shader.features().textures) set_camera_footprint(h, s.path);
      }
      const Vec3f wo = -d;
      const PathRandom rng = random(s.path, bounce);

      if (h.material->unlit) {
        // KHR_materials_unlit: the surface shows its colour whatever the lighting, and reflects nothing.
        const Vec3f color = shader.unlit_color(h);
        add(s.path, hadamard(s.throughput, color));
        if (aovs) {
          film.albedo[s.path] = color;
          film.normal[s.path] = dot(wo, h.ng) > 0.f ? h.ng : -h.ng;
          film.depth[s.path] = s.travelled + t;
        }
        continue;
      }

      if (fx.emission && h.material->is_emissive()) {
        const float cos_emit = emitting_cosine(h, wo);
        if (cos_emit > 0.f) {
          float w = 1.f;
          // A BSDF sample that hits an emitter NEE could also have sampled: weigh the two strategies
          // (power heuristic). Camera rays and delta samples have no competing strategy.
          if (fx.emissive_lights && s.prev_pdf > 0.f) {
            w = power_heuristic(s.prev_pdf, lights.pdf_emissive(triangle, s.travelled + t, cos_emit));
          }
          add(s.path, hadamard(s.throughput, shader.emission(h)) * w);
        }
      }

      const bool front = dot(wo, h.ng) > 0.f;
      const Vec3f ng = front ? h.ng : -h.ng;
      // Interpolated and mapped normals can face away from a ray that still hits the front of the triangle,
      // or mirror it into the surface: bent back toward ng just enough (render/shading_normal.h).
      const Vec3f ns = reflection_safe_shading_normal(ng, wo, front ? h.ns : -h.ns);
      const Frame frame(ns);
      const Vec3f wo_local = frame.to_local(wo);
      const BsdfParams params = shader.bsdf_params(h);
      if (aovs) {
        film.albedo[s.path] = params.base_color;
        film.normal[s.path] = ns;
        film.depth[s.path] = s.travelled + t;
      }
      if (last || !(wo_local.z > 0.f)) continue;  // an edge-on hit has no side to scatter to
      const float eta = front ? params.ior : 1.f / params.ior;
      const Bsdf bsdf(params, wo_local, eta, fx.transmission);
      if (!bsdf.scatters()) continue;

      if (nee) {
        LightSample ls;
        float lu, lv;
        rng.uniform2(Dim::light_point, lu, lv);
        if (lights.sample(h.p, rng.uniform(Dim::light_pick), lu, lv, ls) && dot(ls.wi, ng) > 0.f) {
          const Vec3f wi_local = frame.to_local(ls.wi);
          float pdf_bsdf = 0.f;
          const Vec3f f = wi_local.z > 0.f ? bsdf.eval(wi_local, pdf_bsdf) : Vec3f{};
          if (!is_black(f)) {
            const float w = ls.delta ? 1.f : power_heuristic(ls.pdf, pdf_bsdf);
            const Vec3f light = hadamard(hadamard(s.throughput, f), ls.radiance_over_pdf) * w;
            const Vec3f origin = offset_ray_origin(h.p, ng, h.scale);
            Vec3f dir = ls.wi;
            float tmax = kInfinity;
            bool ok = is_finite(light) && !is_black(light);
            if (!ls.infinite) {
              const Vec3f to = ls.target - origin;
              tmax = length(to);
              ok = ok && tmax > 0.f && std::isfinite(tmax);
              if (ok) dir = to * (1.f / tmax);
            }
            if (ok) {
              shadows->push_back(ShadowRecord{origin, dir, tmax, light, s.path});
            } else if (!is_finite(light)) {
              ++nonfinite;
            }
          }
        }
      }

      BsdfSample sample;
      float du, dv;
      rng.uniform2(Dim::direction, du, dv);
      if (!bsdf.sample(rng.uniform(Dim::lobe), du, dv, sample)) continue;
      // Unit up to rounding (an orthonormal frame and a unit sample): no renormalisation needed.
      const Vec3f wi = frame.to_world(sample.wi);
      // The shading normal may put wi on the wrong side of the geometry: drop such samples rather than leak
      // light through the surface.
      const float side = dot(wi, ng);
      if (sample.transmitted ? !(side < 0.f) : !(side > 0.f)) continue;
      Vec3f throughput = hadamard(s.throughput, sample.weight);
      if (roulette) {
        // Russian roulette (Arvo & Kirk 1990): survive with q = max throughput component, reweighted by 1/q.
        const float q = std::min(1.f, max_component(throughput));
        if (!(rng.uniform(Dim::roulette) < q)) continue;
        throughput = throughput * (1.f / q);
      }
      if (!is_finite(throughput) || is_black(throughput)) continue;
      rays_.set(i, offset_ray_origin(h.p, sample.transmitted ? -ng : ng, h.scale), wi, 0.f, kInfinity);
      states_[i] = PathState{s.path, sample.delta ? 0.f : sample.pdf, 0.f, throughput};
      alive_[i] = 1;
      refraction += sample.transmitted;
    }
    counters.refraction += refraction;
    counters.nonfinite += nonfinite;
  });
}

}  // namespace dacrt
