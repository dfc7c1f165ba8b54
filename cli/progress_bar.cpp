#include "cli/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "cli/interrupt.h"

namespace dacrt::cli {
namespace {

std::string seconds_text(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, seconds < 10 ? "%.2f s" : "%.1f s", seconds);
  return text;
}

}  // namespace

std::string progress_bar_text(double fraction, int width) {
  if (!(fraction >= 0.0)) fraction = 0.0;  // NaN too
  fraction = std::min(fraction, 1.0);
  const int filled = int(std::floor(fraction * width));
  char percent[8];
  std::snprintf(percent, sizeof percent, "%3d%%", int(std::floor(fraction * 100.0)));
  return "[" + std::string(size_t(filled), '#') + std::string(size_t(width - filled), ' ') + "] " + percent;
}

ProgressBar::ProgressBar(std::FILE* stream, bool terminal, bool verbose, std::string label)
    : stream_(stream), terminal_(terminal), verbose_(verbose), label_(std::move(label)),
      start_(std::chrono::steady_clock::now()) {}

bool ProgressBar::stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

double ProgressBar::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool ProgressBar::update(const RenderProgress& progress) {
  if (terminal_ || verbose_) {
    const double elapsed = elapsed_seconds();
    std::string line = label_ + " " + progress_bar_text(progress.fraction, 30) + " bounce " +
                       std::to_string(progress.bounce) + " " + progress.phase + ", " + seconds_text(elapsed);
    // The renderer's estimate: the work left at the time per ray measured so far (none before a first phase).
    if (progress.eta_seconds >= 0.0 && progress.fraction < 1.0) {
      line += ", ~" + seconds_text(progress.eta_seconds) + " left";
    }
    if (terminal_) {
      std::fprintf(stream_, "\r%s\033[K", line.c_str());  // ESC[K clears what a longer earlier line left
    } else {
      std::fprintf(stream_, "%s\n", line.c_str());
    }
    std::fflush(stream_);
    drawn_ = true;
  }
  return !interrupt_requested();
}

void ProgressBar::finish(const std::string& message) {
  if (terminal_ && drawn_) std::fprintf(stream_, "\r\033[K");
  std::fprintf(stream_, "%s %s\n", label_.c_str(), message.c_str());
  std::fflush(stream_);
}

}  // namespace dacrt::cli
