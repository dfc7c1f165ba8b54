// ProgressTracker (engine/render/progress_tracker.h): the fraction follows the time the work takes, by rays and
// the measured time per ray of each phase, increases strictly, and comes with the time left; on a clock the test
// drives, so nothing races a real one.

#include <gtest/gtest.h>

#include <vector>

#include "render/progress_tracker.h"
#include "render/renderer.h"

namespace dacrt {
namespace {

struct Recorder {
  std::vector<RenderProgress> seen;
  ProgressCallback callback = [this](const RenderProgress& p) {
    seen.push_back(p);
    return true;
  };
};

TEST(ProgressTracker, FractionIsTimeDoneOverTimeDonePlusTimeLeft) {
  Recorder r;
  double now = 0;
  ProgressTracker t(r.callback, /*max_depth=*/2, /*waves=*/1, nullptr, [&] { return now; });
  t.build();
  now = 100;                                  // the build took 100 ms
  t.phase(0, 0, true, 1000);                  // nothing timed yet: no estimate
  EXPECT_LT(r.seen.back().eta_seconds, 0.0);
  now = 1100;                                 // 1,000 rays traced in 1,000 ms: 1 ms a ray
  t.phase(0, 0, false, 1000);
  // Left: shade 1,000 rays (1 ms a ray, borrowed from tracing), then bounces 1 and 2 at the first guess of a
  // survival of 0.5: 500 and 250 rays, traced and shaded, 2 ms a ray: 1,000 + 1,500 = 2,500 ms.
  EXPECT_NEAR(r.seen.back().eta_seconds, 2.5, 1e-9);
  EXPECT_NEAR(r.seen.back().fraction, 1100.0 / 3600.0, 1e-9);
  now = 1600;                                 // shading took 0.5 ms a ray
  t.phase(0, 1, true, 200);                   // 20 % survived: the next bounce is taken to have 40 rays
  // Left: this bounce 200 * (1 + 0.5) = 300 ms, bounce 2: 40 * 1.5 = 60 ms.
  EXPECT_NEAR(r.seen.back().eta_seconds, 0.36, 1e-9);
  EXPECT_NEAR(r.seen.back().fraction, 1600.0 / 1960.0, 1e-9);
  now = 1800;
  t.phase(0, 1, false, 200);
  t.done();
  for (size_t i = 1; i < r.seen.size(); ++i) EXPECT_GT(r.seen[i].fraction, r.seen[i - 1].fraction) << i;
  EXPECT_EQ(r.seen.front().fraction, 0.0);
  EXPECT_EQ(r.seen.back().fraction, 1.0);
  EXPECT_EQ(r.seen.back().eta_seconds, 0.0);
}

TEST(ProgressTracker, AnEstimateThatGrowsNeverMovesTheFractionBack) {
  Recorder r;
  double now = 0;
  ProgressTracker t(r.callback, 4, 1, nullptr, [&] { return now; });
  t.build();
  t.phase(0, 0, true, 10);
  now = 10;  // 1 ms a ray
  t.phase(0, 0, false, 10);
  now = 11;  // shading is cheap ...
  t.phase(0, 1, true, 10);  // ... and every ray survives: far more work left than thought
  now = 1000;
  t.phase(0, 1, false, 10);
  for (size_t i = 1; i < r.seen.size(); ++i) EXPECT_GT(r.seen[i].fraction, r.seen[i - 1].fraction) << i;
  for (const RenderProgress& p : r.seen) EXPECT_LT(p.fraction, 1.0);
}

TEST(ProgressTracker, LaterWavesCostWhatTheFirstDid) {
  Recorder r;
  double now = 0;
  ProgressTracker t(r.callback, 0, 3, nullptr, [&] { return now; });
  t.build();
  t.phase(0, 0, true, 100);
  now = 100;
  t.phase(0, 0, false, 100);
  now = 200;
  t.phase(1, 0, true, 100);  // wave 0 cost 200 ms: wave 1's 200 ms and wave 2's 200 ms are left
  EXPECT_NEAR(r.seen.back().eta_seconds, 0.4, 1e-9);
  EXPECT_NEAR(r.seen.back().fraction, 200.0 / 600.0, 1e-9);
}

TEST(ProgressTracker, ACallbackSayingFalseOrARaisedFlagCancels) {
  int calls = 0;
  const ProgressCallback stop_second = [&](const RenderProgress&) { return ++calls < 2; };
  ProgressTracker t(stop_second, 1, 1);
  t.build();
  EXPECT_THROW(t.phase(0, 0, true, 10), RenderCancelled);
  std::atomic<bool> cancel{true};
  Recorder r;
  ProgressTracker flagged(r.callback, 1, 1, &cancel);
  EXPECT_THROW(flagged.build(), RenderCancelled);
  EXPECT_TRUE(r.seen.empty());
}

}  // namespace
}  // namespace dacrt
