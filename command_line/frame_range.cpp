#include "command_line/frame_range.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "scene/gltf_render_scene_loader.h"

namespace dacrt::command_line {

std::vector<int> FrameRange::frames() const {
  std::vector<int> out;
  for (int f = first; f <= last; f += step) out.push_back(f);
  return out;
}

FrameRange parse_frame_range(const std::string& option, const std::string& text) {
  FrameRange r;
  int used = 0;
  const bool with_step = std::sscanf(text.c_str(), "%d-%d:%d%n", &r.first, &r.last, &r.step, &used) == 3;
  if (!with_step && !(std::sscanf(text.c_str(), "%d-%d%n", &r.first, &r.last, &used) == 2)) used = 0;
  if (used == 0 || size_t(used) != text.size()) {
    throw std::invalid_argument(option + ": expected A-B or A-B:STEP (frame numbers from 0), got '" + text + "'");
  }
  if (r.first < 0) throw std::invalid_argument(option + ": frame " + std::to_string(r.first) + " is negative");
  if (r.first > r.last) {
    throw std::invalid_argument(option + ": " + text + " is inverted (the first frame, " + std::to_string(r.first) +
                                ", comes after the last, " + std::to_string(r.last) + ")");
  }
  if (r.step < 1) throw std::invalid_argument(option + ": the step must be at least 1, got " + std::to_string(r.step));
  return r;
}

void check_fps(const std::string& option, double fps) {
  if (!(std::isfinite(fps) && fps > 0.0 && fps <= 1000.0)) {
    throw std::invalid_argument(option + ": " + std::to_string(fps) + " is outside (0, 1000]");
  }
}

void check_frames_within(const std::string& option, const FrameRange& range, double fps, double animation_end,
                         const std::string& animation_label) {
  const int last_frame = dacrt::last_frame_within(animation_end, fps);
  if (range.last <= last_frame) return;
  char text[256];
  std::snprintf(text, sizeof text, "%s: frame %d is at %.4g s, past the end of animation %s (%.4g s: frames 0-%d at --fps %g)",
                option.c_str(), range.last, range.last / fps, animation_label.c_str(), animation_end, last_frame, fps);
  throw std::invalid_argument(text);
}

}  // namespace dacrt::command_line
