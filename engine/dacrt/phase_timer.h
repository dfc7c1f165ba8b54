#pragma once
// Times one region of the recursion into TraceProfile (engine/trace/trace_profile.h) when profiling is on; with
// a null profile it is a branch and nothing else. The time stamp counter is read with rdtsc: cheap enough per
// filter or leaf, and converted to milliseconds once per call (TraceProfile::cycles_per_ms).

#include <x86intrin.h>

#include <cstdint>

#include "trace/trace_profile.h"

namespace dacrt {

class PhaseTimer {
 public:
  /// `new_call`: false when this region continues one already counted (its time is added, not a call).
  PhaseTimer(TraceProfile* profile, TracePhase phase, uint32_t depth, bool new_call = true)
      : counter_(profile ? &profile->phases[int(phase)][depth_band(depth)] : nullptr),
        start_(counter_ ? __rdtsc() : 0),
        new_call_(new_call) {}
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;
  ~PhaseTimer() {
    if (!counter_) return;
    counter_->cycles += __rdtsc() - start_;
    counter_->calls += new_call_ ? 1 : 0;
    counter_->items += items_;
    counter_->swaps += swaps_;
  }
  void count(uint64_t items, uint64_t swaps = 0) {
    items_ += items;
    swaps_ += swaps;
  }

 private:
  PhaseCounter* counter_;
  uint64_t start_;
  bool new_call_;
  uint64_t items_ = 0, swaps_ = 0;
};

}  // namespace dacrt
