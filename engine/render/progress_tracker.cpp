#include "render/progress_tracker.h"

#include "render/renderer.h"

namespace dacrt {

void ProgressTracker::report(size_t step, const char* phase, int bounce) {
  throw_if_cancelled(cancel_);
  if (!callback_) return;
  RenderProgress p;
  // steps_ + 1 in the denominator keeps every phase below the 1 that "done" reports.
  p.fraction = double(step) / double(steps_ + 1);
  p.bounce = bounce;
  p.phase = phase;
  if (!callback_(p)) throw RenderCancelled();
}

void ProgressTracker::done() {
  if (!callback_) return;
  RenderProgress p;
  p.fraction = 1.0;
  p.phase = "done";
  if (!callback_(p)) throw RenderCancelled();
}

}  // namespace dacrt
