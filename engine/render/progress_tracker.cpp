#include "render/progress_tracker.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "render/renderer.h"

namespace dacrt {

ProgressTracker::ProgressTracker(const ProgressCallback& callback, int max_depth, uint64_t waves,
                                 const std::atomic<bool>* cancel, std::function<double()> now_ms)
    : callback_(callback), max_depth_(std::max(0, max_depth)), waves_(std::max<uint64_t>(1, waves)), cancel_(cancel),
      now_ms_(now_ms ? std::move(now_ms) : [] {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
      }) {
  start_ = now_ms_();
}

void ProgressTracker::build() {
  throw_if_cancelled(cancel_);
  emit("build", 0, 0.0, -1.0);
}

void ProgressTracker::finish_current_phase(double now) {
  if (!in_phase_) return;
  const double ms = now - current_start_;
  if (current_trace_) {
    trace_ms_ += ms;
    traced_rays_ += double(current_rays_);
  } else {
    shade_ms_ += ms;
    shaded_rays_ += double(current_rays_);
  }
  in_phase_ = false;
}

double ProgressTracker::remaining_ms(uint64_t wave, int bounce, bool trace, size_t rays) const {
  // Milliseconds per ray of each phase kind; a kind not yet measured borrows the other's, and with nothing
  // measured at all there is no estimate.
  const double per_trace = traced_rays_ > 0 ? trace_ms_ / traced_rays_ : -1.0;
  const double per_shade = shaded_rays_ > 0 ? shade_ms_ / shaded_rays_ : -1.0;
  if (per_trace < 0 && per_shade < 0) return -1.0;
  const double t = per_trace >= 0 ? per_trace : per_shade;
  const double s = per_shade >= 0 ? per_shade : per_trace;
  // This bounce: its trace (if it is the phase starting now) and its shade; then the bounces to come.
  double ms = (trace ? t * double(rays) : 0.0) + s * double(rays);
  double future_rays = double(rays);
  for (int b = bounce + 1; b <= max_depth_; ++b) {
    future_rays *= survival_;
    ms += (t + s) * future_rays;
  }
  // Waves to come, each as dear as the first (known once it is over; until then, as this one will be).
  const uint64_t waves_left = waves_ - 1 - std::min(wave, waves_ - 1);
  if (waves_left > 0) {
    const double wave_ms = first_wave_ms_ > 0 ? first_wave_ms_ : trace_ms_ + shade_ms_ + ms;
    ms += double(waves_left) * wave_ms;
  }
  return ms;
}

void ProgressTracker::phase(uint64_t wave, int bounce, bool trace, size_t rays) {
  throw_if_cancelled(cancel_);
  const double now = now_ms_();
  finish_current_phase(now);
  if (trace) {
    if (wave == 1 && bounce == 0 && first_wave_ms_ == 0) first_wave_ms_ = trace_ms_ + shade_ms_;
    // The survival ratio from two consecutive bounces of one wave.
    if (bounce > 0 && previous_bounce_ == bounce - 1 && previous_bounce_rays_ > 0) {
      survival_ = std::clamp(double(rays) / double(previous_bounce_rays_), 0.0, 1.0);
    }
    previous_bounce_ = bounce;
    previous_bounce_rays_ = rays;
  }
  in_phase_ = true;
  current_trace_ = trace;
  current_rays_ = rays;
  current_start_ = now;
  const double elapsed = now - start_;
  emit(trace ? "trace" : "shade", bounce, elapsed, remaining_ms(wave, bounce, trace, rays));
}

void ProgressTracker::emit(const char* phase, int bounce, double elapsed_ms, double remaining) {
  if (!callback_) return;
  RenderProgress p;
  p.bounce = bounce;
  p.phase = phase;
  // Time done over time done plus time left; without an estimate yet, a small step. Never 1 before "done",
  // and strictly above the previous report (an estimate that grew must not move the bar back).
  double f = remaining >= 0 && elapsed_ms + remaining > 0 ? elapsed_ms / (elapsed_ms + remaining) : 0.0;
  f = std::min(f, 0.999);
  if (f <= last_fraction_) f = std::min(0.9999, last_fraction_ + 1e-4);
  p.fraction = last_fraction_ < 0 ? std::max(0.0, f) : f;
  last_fraction_ = p.fraction;
  p.eta_seconds = remaining >= 0 ? remaining / 1000.0 : -1.0;
  if (!callback_(p)) throw RenderCancelled();
}

void ProgressTracker::done() {
  if (!callback_) return;
  RenderProgress p;
  p.fraction = 1.0;
  p.phase = "done";
  p.eta_seconds = 0.0;
  if (!callback_(p)) throw RenderCancelled();
}

}  // namespace dacrt
