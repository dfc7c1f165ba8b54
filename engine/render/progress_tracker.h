#pragma once
// Turns the renderer's phase changes into RenderProgress calls: a fraction that follows the work (rays traced
// and shaded, weighted by the time a ray of each phase has taken so far) and increases strictly from call to
// call, an estimate of the time left, and a callback's "false" (or a raised cancel flag) into RenderCancelled.
//
// The estimate: a render is waves of paths, each a sequence of bounces, each a trace phase and a shade phase
// over that bounce's rays. Finished phases give the milliseconds per ray of tracing and of shading; the rays of
// bounces still to come are extrapolated from the latest bounce's survival ratio (rays of bounce b over rays of
// bounce b - 1; before the second bounce, kFirstSurvivalGuess), up to the analysed depth; waves still to come
// are taken to cost what the first did. Early estimates are rough; each phase corrects them.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "render/render_settings.h"

namespace dacrt {

class ProgressTracker {
 public:
  /// The share of a bounce's rays assumed to go on to the next bounce before any has been measured.
  static constexpr double kFirstSurvivalGuess = 0.5;

  /// max_depth: the bounces the effect analysis allowed (a wave has max_depth + 1 trace/shade pairs at most);
  /// waves: how many waves the render is split into. cancel: the render's cancel flag (nullptr: none), checked
  /// at every report.
  /// now_ms: the clock, in milliseconds (default: steady_clock; tests pass their own).
  ProgressTracker(const ProgressCallback& callback, int max_depth, uint64_t waves,
                  const std::atomic<bool>* cancel = nullptr, std::function<double()> now_ms = {});

  /// The tracer's build starts.
  void build();
  /// Phase `phase` ("trace" or "shade") of `bounce` in wave `wave` starts, over `rays` rays. Throws
  /// RenderCancelled when the cancel flag is raised (without calling the callback) or the callback returns false.
  void phase(uint64_t wave, int bounce, bool trace, size_t rays);
  /// Reports fraction 1 with phase "done" and no time left.
  void done();

 private:
  void finish_current_phase(double now);
  double remaining_ms(uint64_t wave, int bounce, bool trace, size_t rays) const;
  void emit(const char* phase, int bounce, double elapsed_ms, double remaining);

  const ProgressCallback& callback_;
  int max_depth_;
  uint64_t waves_;
  const std::atomic<bool>* cancel_;
  std::function<double()> now_ms_;
  double start_ = 0;
  double last_fraction_ = -1.0;

  // The phase in flight, and what finished phases cost.
  bool in_phase_ = false;
  bool current_trace_ = true;
  size_t current_rays_ = 0;
  double current_start_ = 0;
  double trace_ms_ = 0, shade_ms_ = 0;
  double traced_rays_ = 0, shaded_rays_ = 0;
  double first_wave_ms_ = 0;  ///< what wave 0 cost, once it is over
  size_t previous_bounce_rays_ = 0;
  int previous_bounce_ = -1;
  double survival_ = kFirstSurvivalGuess;
};

}  // namespace dacrt
