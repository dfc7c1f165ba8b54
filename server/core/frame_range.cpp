#include "server/core/frame_range.h"

#include <cmath>
#include <cstdio>

#include "server/core/api_error.h"
#include "server/core/job_defaults.h"

namespace dacrt::server {
namespace {

[[noreturn]] void refuse(const std::string& field, const std::string& message) {
  throw ApiError(ErrorCode::invalid_argument, field + ": " + message, field);
}

/// The animation's name may be anything the client sent: it is echoed only as short printable text.
bool is_printable(const std::string& text) {
  for (const char c : text) {
    if (c < 0x20 || c >= 0x7f) return false;
  }
  return true;
}

}  // namespace

void check_frame_fields(v1::FrameRange& frames) {
  if (frames.start() < 0) refuse("frames.start", std::to_string(frames.start()) + " is negative (frames count from 0)");
  if (frames.end() < frames.start()) {
    refuse("frames.end", std::to_string(frames.end()) + " is before frames.start " + std::to_string(frames.start()) +
                             " (the range is inverted)");
  }
  if (frames.has_step() && frames.step() < 1) {
    refuse("frames.step", "must be at least 1, got " + std::to_string(frames.step()));
  }
  if (!frames.has_step()) frames.set_step(1);
  if (frames.has_fps() && !(std::isfinite(frames.fps()) && frames.fps() > 0.0 && frames.fps() <= kMaxFps)) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g is outside (0, 1000] frames per second", frames.fps());
    refuse("frames.fps", text);
  }
  if (!frames.has_fps()) frames.set_fps(kDefaultFps);
  const long long count = (static_cast<long long>(frames.end()) - frames.start()) / frames.step() + 1;
  if (count > kMaxFramesPerJob) {
    refuse("frames", std::to_string(count) + " frames; at most " + std::to_string(kMaxFramesPerJob) +
                         " are allowed in one job (split the range over several jobs)");
  }
  if (frames.animation().size() > 128 || !is_printable(frames.animation())) {
    refuse("frames.animation", "must be at most 128 printable ASCII characters (a name or an index)");
  }
}

std::vector<int> frame_numbers(const v1::FrameRange& frames) {
  std::vector<int> out;
  const int step = frames.step() > 0 ? frames.step() : 1;
  for (long long f = frames.start(); f <= frames.end(); f += step) out.push_back(int(f));
  return out;
}

ChosenAnimation choose_frame_animation(const v1::FrameRange& frames, const std::vector<AnimationSummary>& animations,
                                       const std::string& scene_name) {
  if (animations.empty()) {
    refuse("frames", "the scene '" + scene_name + "' has no animation (frames need a glTF scene with one)");
  }
  ChosenAnimation chosen;
  try {
    chosen.index = choose_animation(animations, frames.animation(), "the scene '" + scene_name + "'");
  } catch (const std::exception& e) {
    refuse("frames.animation", e.what());
  }
  chosen.summary = animations[chosen.index];
  chosen.label = animation_label(chosen.index, chosen.summary.name);
  // As dacrt-render: the last frame that still falls inside the animation.
  const int last_frame = last_frame_within(chosen.summary.end, frames.fps());
  if (frames.end() > last_frame) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "frame %d is at %.4g s, past the end of animation %s (%.4g s: frames 0-%d at %g fps)", frames.end(),
                  frames.end() / frames.fps(), chosen.label.c_str(), chosen.summary.end, last_frame, frames.fps());
    refuse("frames.end", text);
  }
  return chosen;
}

}  // namespace dacrt::server
