#pragma once
// --frames A-B[:STEP], the frame range of an animation, as dacrt-render and dacrt-bench read it: frame numbers
// from 0, frame n at n / fps seconds. Parsing and the checks against an animation live here so that both
// programs refuse the same ranges with the same words.

#include <string>
#include <vector>

namespace dacrt::command_line {

struct FrameRange {
  int first = 0, last = 0, step = 1;
  /// first, first + step, ... up to last (last itself only when the step lands on it).
  std::vector<int> frames() const;
};

/// `text` as A-B or A-B:STEP. Throws std::invalid_argument naming `option` for anything else, a negative frame,
/// an inverted range (A > B) or a step below 1.
FrameRange parse_frame_range(const std::string& option, const std::string& text);

/// Throws std::invalid_argument naming `option` unless fps is finite and in (0, 1000].
void check_fps(const std::string& option, double fps);

/// Throws std::invalid_argument naming `option` when range.last lies past the end of the animation called
/// `animation_label` ("0 'Walk'"), with the time it is at and the frames the animation has.
void check_frames_within(const std::string& option, const FrameRange& range, double fps, double animation_end,
                         const std::string& animation_label);

}  // namespace dacrt::command_line
