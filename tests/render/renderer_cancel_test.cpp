// RenderSettings::cancel: a render that would take seconds, cancelled from another thread, throws
// RenderCancelled within a second of the flag rising (for ours, afra and embree); a flag raised at any phase
// cancels whatever the progress callback returns; and a cancelled render leaves nothing behind, so the next
// render with the flag lowered gives the uncancelled image bit for bit.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>

#include "render/renderer.h"
#include "render_test_support.h"
#include "scene/builtin_scenes.h"
#include "support/raise_after.h"
#include "support/test_scenes.h"

namespace dacrt {
namespace {

using namespace render_testing;
using testing::RaiseAfter;

/// 20,000 random grey triangles each about as large as the whole scene (the tracer tests' slow scene): boxes
/// overlap everywhere, so every method traces it slowly, even camera rays.
const RenderScene& overlapping_scene() {
  static const RenderScene scene = scene_of(testing::random_triangle_soup(3, 20000, 2.f), lambert(0.5f));
  return scene;
}

class RendererCancel : public ::testing::TestWithParam<std::string> {};

TEST_P(RendererCancel, FlagRaisedFromAnotherThreadStopsALongRenderWithinASecond) {
  // 256 x 256 x 24 spp = 1.6M paths on one thread. Uncancelled, on the 2-core development machine: 4.0 s
  // (ours), 4.3 s (afra), 6.2 s (embree), of which the primary trace alone took 1.7-2.7 s, longer than the
  // bound: the flag rises in its middle, and only a tracer that polls it can meet the bound.
  const RenderScene& scene = overlapping_scene();
  RenderSettings settings = small_settings(256, 24, 4);
  settings.method = GetParam();
  settings.environment = {1.f, 1.f, 1.f};
  std::atomic<bool> cancel{false};
  settings.cancel = &cancel;

  RaiseAfter raiser(cancel, std::chrono::milliseconds(300));
  bool cancelled = false;
  try {
    render(scene, settings);
  } catch (const RenderCancelled&) {
    cancelled = true;
  }
  const RaiseAfter::Clock::time_point returned = RaiseAfter::Clock::now();
  ASSERT_TRUE(cancelled) << "the render finished before the flag was raised: the test proves nothing";
  EXPECT_LT(raiser.ms_until(returned), 1000.0);
}

INSTANTIATE_TEST_SUITE_P(Methods, RendererCancel, ::testing::Values("ours", "afra", "embree"),
                         [](const auto& info) { return info.param; });

TEST(RendererCancel, FlagRaisedAtAnyPhaseCancelsThoughTheCallbackSaysGoOn) {
  // The callback raises the flag at its stop_at-th call and always returns true: the flag alone cancels, in
  // the tracer's build (call 1), a trace (2) or a shading pass (3, 7), and the callback is not called again.
  for (int threads : {1, 2}) {
    for (int stop_at : {1, 2, 3, 7}) {
      std::atomic<bool> cancel{false};
      RenderSettings settings = small_settings(16, 2, 3);
      settings.threads = threads;
      settings.cancel = &cancel;
      int calls = 0;
      EXPECT_THROW(render(make_cornell_box(), settings,
                          [&](const RenderProgress&) {
                            if (++calls == stop_at) cancel.store(true);
                            return true;
                          }),
                   RenderCancelled)
          << "threads " << threads << ", stop at " << stop_at;
      EXPECT_EQ(calls, stop_at) << "threads " << threads;
    }
  }
}

TEST(RendererCancel, ACancelledRenderLeavesNothingBehind) {
  const RenderScene scene = kitchen_sink_scene(make_cornell_box());
  for (const char* method : {"ours", "embree"}) {
    RenderSettings settings = small_settings(24, 4, 4);
    settings.method = method;
    settings.aovs = true;
    const RenderResult uncancelled = render(scene, settings);

    std::atomic<bool> cancel{false};
    settings.cancel = &cancel;
    int calls = 0;
    EXPECT_THROW(render(scene, settings,
                        [&](const RenderProgress& p) {
                          ++calls;
                          if (p.phase == "shade" && p.bounce == 1) cancel.store(true);
                          return true;
                        }),
                 RenderCancelled)
        << method;
    EXPECT_GT(calls, 2) << method;

    cancel.store(false);
    const RenderResult again = render(scene, settings);
    EXPECT_TRUE(bit_identical(uncancelled.color, again.color)) << method;
    EXPECT_TRUE(bit_identical(uncancelled.albedo, again.albedo)) << method;
    EXPECT_TRUE(bit_identical(uncancelled.depth, again.depth)) << method;
  }
}

}  // namespace
}  // namespace dacrt
