#pragma once
// Turns the renderer's phase changes into RenderProgress calls with a strictly increasing fraction, and a
// callback's "false" (or a raised cancel flag) into RenderCancelled.

#include <atomic>
#include <cstddef>
#include <string>

#include "render/render_settings.h"

namespace dacrt {

class ProgressTracker {
 public:
  /// steps: how many phase changes the render will report at most before "done" (which reports 1).
  /// cancel: the render's cancel flag (nullptr: none), checked at every report.
  ProgressTracker(const ProgressCallback& callback, size_t steps, const std::atomic<bool>* cancel = nullptr)
      : callback_(callback), steps_(steps), cancel_(cancel) {}

  /// Reports `phase` as phase change number `step` (< steps; steps never go back). Throws RenderCancelled
  /// when the cancel flag is raised (without calling the callback) or the callback returns false.
  void report(size_t step, const char* phase, int bounce);
  /// Reports fraction 1 with phase "done".
  void done();

 private:
  const ProgressCallback& callback_;
  size_t steps_;
  const std::atomic<bool>* cancel_;
};

}  // namespace dacrt
