// RenderSettings::cancel: a render that would take many minutes, cancelled from another thread while it traces,
// throws RenderCancelled (for ours, afra and embree); a flag raised at any phase cancels whatever the progress
// callback returns; and a cancelled render leaves nothing behind, so the next render with the flag lowered gives
// the uncancelled image bit for bit. No assertion races the clock: the other thread raises the flag on an event
// (the render reports its first trace), and the time it took to stop is printed, not asserted.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <semaphore>
#include <string>
#include <thread>

#include "render/renderer.h"
#include "render_test_support.h"
#include "scene/builtin_scenes.h"
#include "support/test_scenes.h"

namespace dacrt {
namespace {

using namespace render_testing;
using Clock = std::chrono::steady_clock;

/// 20,000 random grey triangles each about as large as the whole scene (the tracer tests' slow scene): boxes
/// overlap everywhere, so every method traces it slowly, even camera rays.
const RenderScene& overlapping_scene() {
  static const RenderScene scene = scene_of(testing::random_triangle_soup(3, 20000, 2.f), lambert(0.5f));
  return scene;
}

class RendererCancel : public ::testing::TestWithParam<std::string> {};

TEST_P(RendererCancel, FlagRaisedFromAnotherThreadDuringATraceStopsTheRender) {
  // 256 x 256 x 1024 spp in waves of 2^18 paths on one thread: uncancelled, about three minutes (24 spp took
  // 4.0-6.2 s on the 2-core development machines), and each wave's camera trace alone takes about a second. The
  // other thread raises the flag once the render reports its first trace, so the flag rises inside a trace (or,
  // should that thread be scheduled late, at some later point of a render that still has minutes to go).
  const RenderScene& scene = overlapping_scene();
  RenderSettings settings = small_settings(256, 1024, 4);
  settings.method = GetParam();
  settings.environment = {1.f, 1.f, 1.f};
  settings.max_paths_per_wave = uint64_t(1) << 18;
  std::atomic<bool> cancel{false};
  settings.cancel = &cancel;

  std::binary_semaphore tracing{0};
  std::atomic<bool> announced{false};
  Clock::time_point raised{};
  std::thread raiser([&] {
    tracing.acquire();
    raised = Clock::now();
    cancel.store(true);
  });
  bool cancelled = false;
  try {
    render(scene, settings, [&](const RenderProgress& p) {
      if (p.phase == "trace" && !announced.exchange(true)) tracing.release();
      return true;
    });
  } catch (const RenderCancelled&) {
    cancelled = true;
  }
  const Clock::time_point returned = Clock::now();
  if (!announced.exchange(true)) tracing.release();  // never leave the other thread waiting
  raiser.join();
  ASSERT_TRUE(cancelled) << "the render finished although the flag rose during its first trace";
  const double latency_ms = std::chrono::duration<double, std::milli>(returned - raised).count();
  RecordProperty("cancel_latency_ms", std::to_string(latency_ms));
  std::cout << "render() threw " << latency_ms << " ms after the flag rose\n";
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
