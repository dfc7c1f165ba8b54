#include "server/core/frame_sequence.h"

#include <algorithm>
#include <chrono>

#include "output/render_output.h"
#include "render/cancellation.h"
#include "server/core/frame_outputs.h"
#include "server/core/frame_range.h"
#include "server/core/rfc3339_time.h"

namespace dacrt::server {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point from) {
  return std::chrono::duration<double, std::milli>(Clock::now() - from).count();
}

// Within one frame's share of the progress bar, as a single job's: posing first, writing last.
constexpr double kRenderStart = 0.05;
constexpr double kRenderEnd = 0.9;

/// The frame's files are on disk: the record says so, durably, before the next frame starts (a kill after this
/// never renders the frame again; a kill before it renders it again over what it left).
void record_finished_frame(JobStore& jobs, const std::string& id, const v1::FinishedFrame& frame, int done) {
  jobs.update(
      id,
      [&](JobEntry& e) {
        *e.job.add_finished_frames() = frame;
        e.job.mutable_progress()->set_frames_done(done);
        return true;
      },
      JobStore::Durability::on_disk);
}

}  // namespace

FrameSequenceResult render_frame_sequence(SceneStore& scenes, JobStore& jobs, Metrics& metrics,
                                          const FrameSequenceRun& run, ProgressPublisher& progress,
                                          v1::Timings& timings) {
  const v1::FrameRange& range = run.spec.frames();
  const ChosenAnimation chosen = choose_frame_animation(range, scenes.animations(run.spec.scene_id()),
                                                        run.spec.scene_id());
  const std::vector<int> frames = frame_numbers(range);
  const int total = int(frames.size());
  int done = int(std::count_if(frames.begin(), frames.end(), [&](int f) { return run.finished.contains(f); }));
  progress.set_frames(done, total, std::nullopt);

  const Clock::time_point load_start = Clock::now();
  AnimatedSceneForJob scene = scenes.animated(run.spec.scene_id(), chosen.index);
  timings.set_load_ms(ms_since(load_start));
  RenderSettings settings = run.settings;
  // As dacrt-render --frames: without a camera of the scene's or the job's own, the camera that frames the
  // sequence's first frame stays for all of them (one framed anew per frame would follow the animation's bounds
  // and shake). Always the first frame of the range, so that a resumed sequence frames as it began.
  if (!settings.camera_pose && settings.camera < 0) {
    const RenderScene& first = scene.poser->pose(frames.front() / range.fps());
    if (first.cameras.empty()) settings.camera_pose = choose_camera(first, settings);
  }

  FrameSequenceResult out;
  double rendered_ms = 0.0;  // wall time of this run's finished frames, for the estimate of those left
  for (const int frame : frames) {
    if (run.finished.contains(frame)) continue;
    throw_if_cancelled(&run.control->stop);
    const Clock::time_point frame_start = Clock::now();
    const double base = double(done) / total;
    const double share = 1.0 / total;
    const int left_after = total - done - 1;
    progress.set_frames(done, total, frame);
    progress.publish(base, "load", 0);
    const double time = frame / range.fps();
    const RenderScene& posed = scene.poser->pose(time);
    const RenderResult result = render(posed, settings, [&](const RenderProgress& p) {
      if (p.phase != "done") {
        double eta = -1.0;
        if (p.eta_seconds >= 0) {
          // The frames after this one at the time per frame measured so far (this frame's own estimate until
          // one has finished).
          const double per_frame_s = out.rendered > 0 ? rendered_ms / 1000.0 / out.rendered
                                                      : ms_since(frame_start) / 1000.0 + p.eta_seconds;
          eta = p.eta_seconds + per_frame_s * left_after;
        }
        progress.publish(base + share * (kRenderStart + (kRenderEnd - kRenderStart) * p.fraction), p.phase, p.bounce,
                         eta);
      }
      return !run.control->stop.load();
    });
    const RenderStatistics& st = result.statistics;
    progress.publish(base + share * kRenderEnd, "write", 0);
    const Clock::time_point write_start = Clock::now();
    write_frame_outputs(run.folder, frame, posed, scene.hash, settings, result,
                        output::frame_metadata(frame, time, chosen.label));
    timings.set_write_ms(timings.write_ms() + ms_since(write_start));
    timings.set_render_ms(timings.render_ms() + st.total_ms);
    timings.set_build_ms(timings.build_ms() + st.build_ms);
    timings.set_trace_ms(timings.trace_ms() + st.trace_ms);
    timings.set_shade_ms(timings.shade_ms() + st.shade_ms);

    v1::FinishedFrame finished;
    finished.set_frame(frame);
    finished.set_attempt(run.attempt);
    finished.set_finished_at(rfc3339_now());
    finished.set_render_ms(st.total_ms);
    finished.set_animation_time(time);
    ++done;
    record_finished_frame(jobs, run.id, finished, done);
    metrics.count_frame();
    metrics.add_render(settings.method, st.rays, st.total_ms / 1000.0);
    ++out.rendered;
    rendered_ms += ms_since(frame_start);
    out.last = st;
    for (const std::string& warning : st.warnings) {
      if (std::find(out.warnings.begin(), out.warnings.end(), warning) == out.warnings.end()) {
        out.warnings.push_back(warning);
      }
    }
  }
  progress.set_frames(done, total, std::nullopt);
  progress.publish(kRenderEnd + (1.0 - kRenderEnd) * 0.5, "write", 0);
  const Clock::time_point write_start = Clock::now();
  write_sequence_preview(run.folder, frames, range.fps());
  timings.set_write_ms(timings.write_ms() + ms_since(write_start));
  return out;
}

}  // namespace dacrt::server
