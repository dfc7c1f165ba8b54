// A frame job's range on its own (server/core/frame_range.h): the defaults filled in, the frame numbers of a
// stepped range, and the checks against the scene's animations with dacrt-render's rules (the last frame that
// still falls inside the animation at the range's fps), each refusal naming its field.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "server/core/api_error.h"
#include "server/core/frame_range.h"

namespace dacrt::server::testing {
namespace {

v1::FrameRange range(int start, int end) {
  v1::FrameRange r;
  r.set_start(start);
  r.set_end(end);
  return r;
}

/// The field an ApiError names, or "" when `action` threw none.
template <typename Action>
std::string refused_field(Action&& action) {
  try {
    action();
  } catch (const ApiError& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_argument) << e.what();
    return e.field();
  }
  return "";
}

TEST(FrameRange, DefaultsAreStepOneAt24FpsAndTheNumbersFollowTheStep) {
  v1::FrameRange r = range(3, 10);
  check_frame_fields(r);
  EXPECT_EQ(r.step(), 1);
  EXPECT_EQ(r.fps(), 24.0);
  r.set_step(3);
  EXPECT_EQ(frame_numbers(r), (std::vector<int>{3, 6, 9}));
  EXPECT_EQ(frame_numbers(range(4, 4)), (std::vector<int>{4}));
}

TEST(FrameRange, EachBadFieldIsNamed) {
  const auto check = [](v1::FrameRange r) { return refused_field([&] { check_frame_fields(r); }); };
  EXPECT_EQ(check(range(-1, 3)), "frames.start");
  EXPECT_EQ(check(range(5, 4)), "frames.end");
  v1::FrameRange step = range(0, 4);
  step.set_step(0);
  EXPECT_EQ(check(step), "frames.step");
  for (const double fps : {0.0, -1.0, 1000.5, std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    v1::FrameRange r = range(0, 4);
    r.set_fps(fps);
    EXPECT_EQ(check(r), "frames.fps") << fps;
  }
  EXPECT_EQ(check(range(0, 2'000'000'000)), "frames");  // over the frames one job may hold
  v1::FrameRange named = range(0, 1);
  named.set_animation("walk\n");
  EXPECT_EQ(check(named), "frames.animation");
}

TEST(FrameRange, TheRangeMustFitTheChosenAnimation) {
  const std::vector<AnimationSummary> animations{{"walk", 0.0, 1.0}, {"run", 0.0, 0.5}};
  v1::FrameRange r = range(0, 24);
  check_frame_fields(r);  // 24 fps: frames 0-24 fit one second
  const ChosenAnimation walk = choose_frame_animation(r, animations, "figure");
  EXPECT_EQ(walk.index, 0u);
  EXPECT_EQ(walk.label, "0 'walk'");
  r.set_animation("run");
  EXPECT_EQ(refused_field([&] { choose_frame_animation(r, animations, "figure"); }), "frames.end");
  r.set_animation("1");
  r.set_end(12);
  EXPECT_EQ(choose_frame_animation(r, animations, "figure").label, "1 'run'");
  r.set_animation("jump");
  EXPECT_EQ(refused_field([&] { choose_frame_animation(r, animations, "figure"); }), "frames.animation");
  EXPECT_EQ(refused_field([&] { choose_frame_animation(r, {}, "still"); }), "frames");
}

}  // namespace
}  // namespace dacrt::server::testing
