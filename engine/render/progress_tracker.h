#pragma once
// Turns the renderer's phase changes into RenderProgress calls with a strictly increasing fraction, and a
// callback's "false" into RenderCancelled.

#include <cstddef>
#include <string>

#include "render/render_settings.h"

namespace dacrt {

class ProgressTracker {
 public:
  /// steps: how many phase changes the render will report at most before "done" (which reports 1).
  ProgressTracker(const ProgressCallback& callback, size_t steps) : callback_(callback), steps_(steps) {}

  /// Reports `phase` as phase change number `step` (< steps; steps never go back). Throws RenderCancelled
  /// when the callback returns false.
  void report(size_t step, const char* phase, int bounce);
  /// Reports fraction 1 with phase "done".
  void done();

 private:
  const ProgressCallback& callback_;
  size_t steps_;
};

}  // namespace dacrt
