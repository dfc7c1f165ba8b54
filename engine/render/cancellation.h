#pragma once
// How a render is cancelled. The caller's flag (RenderSettings::cancel) is polled with relaxed loads wherever
// the work is: by the tracer (Tracer::set_cancel_flag: per DACRT node, per Embree chunk or build step), by every
// block of the shading loops (ParallelRunner), after every tracer call and at every phase change. Whoever sees
// it raised ends the render with RenderCancelled; a tracer call that stopped early has its results discarded.
//
// Measured on the 2-core development machine, one thread: RenderCancelled 7-30 ms after the flag rose in the
// tests' renders (1.6M paths); 90-430 ms with 2^24-path waves (512^2 x 64 spp), where what is left unpolled is a
// few single large steps: zero-filling a wave's buffers at its start (RayStream::resize of 0.5 GB) and freeing
// them on the way out.

#include <atomic>
#include <stdexcept>

namespace dacrt {

class RenderCancelled : public std::runtime_error {
 public:
  RenderCancelled() : std::runtime_error("render cancelled") {}
};

/// Throws RenderCancelled when `flag` (nullptr: never) reads true.
inline void throw_if_cancelled(const std::atomic<bool>* flag) {
  if (flag != nullptr && flag->load(std::memory_order_relaxed)) throw RenderCancelled();
}

}  // namespace dacrt
