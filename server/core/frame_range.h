#pragma once
// A frame job's range (RenderJob.frames): its fields checked and completed, the frame numbers it holds, and its
// check against the scene's animations, with the same rules and messages as dacrt-render --frames
// (cli/render_options.cpp, cli/render_command.cpp run_frames), each naming its field ("frames.end").

#include <string>
#include <vector>

#include "dacrt/v1/render.pb.h"
#include "scene/gltf_render_scene_loader.h"

namespace dacrt::server {

/// Checks the fields on their own (start >= 0, end >= start, step >= 1, fps finite in (0, 1000], at most
/// kMaxFramesPerJob frames) and fills step and fps when absent. ApiError(invalid_argument) naming the field.
void check_frame_fields(v1::FrameRange& frames);

/// start, start + step, ... <= end, of a checked range.
std::vector<int> frame_numbers(const v1::FrameRange& frames);

/// The animation a checked range plays, chosen among the scene's (list_animations of its file): its index and
/// "0 'Walk'", the name the EXRs' dacrt/animation metadata carry (as dacrt-render's).
struct ChosenAnimation {
  size_t index = 0;
  std::string label;
  AnimationSummary summary;
};

/// Refuses (ApiError(invalid_argument)) a scene without animations ("frames"), an animation the scene does not
/// have ("frames.animation", listing the scene's), and a last frame past the animation's end at the range's fps
/// ("frames.end"). `scene_name` names the scene in the messages.
ChosenAnimation choose_frame_animation(const v1::FrameRange& frames, const std::vector<AnimationSummary>& animations,
                                       const std::string& scene_name);

}  // namespace dacrt::server
