#pragma once
// Progress of a render on stderr: a bar redrawn in place on a terminal; one line per phase with --progress
// when stderr is a file or pipe; otherwise nothing until the final line, which is always written.

#include <chrono>
#include <cstdio>
#include <string>

#include "render/render_settings.h"

namespace dacrt::cli {

class ProgressBar {
 public:
  /// `terminal`: redraw one line with carriage returns; `verbose`: print phases even when not a terminal.
  ProgressBar(std::FILE* stream, bool terminal, bool verbose, std::string label);

  /// The render's progress callback: draws, and returns false once Ctrl-C was pressed (cancels the render).
  bool update(const RenderProgress& progress);
  /// Ends the bar with one line (e.g. "done in 1.23 s"), in every mode.
  void finish(const std::string& message);

  /// Whether stderr is a terminal (isatty).
  static bool stderr_is_terminal();

 private:
  double elapsed_seconds() const;

  std::FILE* stream_;
  bool terminal_;
  bool verbose_;
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  bool drawn_ = false;
};

/// "[########            ]  40%" for a fraction in [0, 1] (clamped), `width` cells.
std::string progress_bar_text(double fraction, int width);

}  // namespace dacrt::cli
