#include "server/core/job_runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <new>
#include <stdexcept>

#include "image/image_io.h"
#include "render/renderer.h"
#include "server/core/frame_outputs.h"
#include "server/core/frame_sequence.h"
#include "server/core/frame_range.h"
#include "server/core/job_outputs.h"
#include "server/core/job_progress.h"
#include "server/core/job_validation.h"
#include "server/core/message_text.h"

namespace dacrt::server {
namespace {

using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

// The share of a job's progress bar each phase has: loading and writing are short next to rendering.
constexpr double kRenderStart = 0.05;
constexpr double kRenderEnd = 0.9;

void fill_statistics(v1::Statistics& out, const RenderStatistics& st) {
  out.set_rays(st.rays);
  out.set_rays_per_second(st.rays_per_second);
  out.set_peak_rss_bytes(st.peak_rss_bytes);
  out.set_nonfinite_pixels(st.nonfinite_pixels);
  out.set_max_depth(st.max_depth);
  out.set_waves(st.waves);
  for (const EffectDecision& decision : st.effects) {
    v1::Effect& effect = *out.add_effects();
    effect.set_name(decision.name);
    effect.set_enabled(decision.enabled);
    effect.set_reason(decision.reason);
  }
}

std::string seconds_text(double ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", ms / 1000.0);
  return text;
}

}  // namespace

ImageRGBA JobRunner::read_reference_image(const std::string& reference_id) const {
  const std::filesystem::path exr = output_path(jobs_.job_folder(reference_id), v1::OUTPUT_KIND_EXR);
  try {
    return read_image(exr.string());
  } catch (const std::exception& e) {
    throw std::runtime_error("referenceJobId: the image of the reference job " + reference_id +
                             " cannot be read (was the job deleted?): " + e.what());
  }
}

JobRunner::JobRunner(SceneStore& scenes, JobStore& jobs, Metrics& metrics, int threads_per_job,
                     uint64_t max_paths_per_wave)
    : scenes_(scenes),
      jobs_(jobs),
      metrics_(metrics),
      threads_per_job_(std::max(1, threads_per_job)),
      max_paths_per_wave_(max_paths_per_wave) {}

std::optional<JobRunner::Started> JobRunner::start(const std::string& id, int worker_number,
                                                  Clock::time_point now) {
  std::optional<Started> started;
  try {
    jobs_.update(
        id,
        [&](JobEntry& e) {
          // Cancelled while it waited (Backend::cancel_job made it CANCELLED under this lock): nothing to run.
          if (e.job.state() != v1::JOB_STATE_QUEUED) return false;
          e.job.set_attempts(e.job.attempts() + 1);
          change_state(e.job, v1::JOB_STATE_RUNNING,
                       "worker " + std::to_string(worker_number) + " started it (attempt " +
                           std::to_string(e.job.attempts()) + ")");
          e.job.mutable_progress()->Clear();
          e.job.mutable_progress()->set_phase("load");
          if (e.job.spec().has_frames()) {  // a frame job's count from its first running snapshot on
            e.job.mutable_progress()->set_frames_total(int(frame_numbers(e.job.spec().frames()).size()));
            e.job.mutable_progress()->set_frames_done(e.job.finished_frames_size());
          }
          e.job.mutable_timings()->Clear();
          e.job.mutable_timings()->set_queued_ms(ms_between(e.queued_since, now));
          e.job.clear_error();
          started = Started{e.job.spec(), e.control, e.job.attempts(), finished_frame_numbers(e.job)};
          return true;
        },
        JobStore::Durability::on_disk);
  } catch (const std::exception& e) {
    // The running record could not be written (the disk is full or gone), so the job cannot run durably.
    const std::string message = as_valid_utf8(std::string("cannot record the job's start: ") + e.what());
    try {
      jobs_.update(
          id,
          [&](JobEntry& entry) {
            change_state(entry.job, v1::JOB_STATE_FAILED, message);
            entry.job.set_error(message);
            return true;
          },
          JobStore::Durability::on_disk);
    } catch (const std::exception&) {
      // In memory the job has failed; on disk it is still queued, and the next start tries it again.
    }
    return std::nullopt;
  }
  return started;
}

void JobRunner::run(const std::string& id, int worker_number) {
  const Clock::time_point started = Clock::now();
  const std::optional<Started> job = start(id, worker_number, started);
  if (!job) return;
  const v1::RenderJob& spec = job->spec;
  const std::shared_ptr<JobControl>& control = job->control;

  const std::filesystem::path folder = jobs_.job_folder(id);
  ProgressPublisher progress(jobs_, id);
  // The metrics change under the store's lock with the state, so a scrape never sees a job finished that the
  // counters have not counted yet. A cancel request of the client (the job is CANCELLING) wins over any other
  // ending, checked under the same lock as Backend::cancel_job sets it: then nothing changes and this returns
  // false, and the caller removes the outputs and finishes the job as cancelled.
  const auto finish = [&](v1::JobState state, const std::string& reason,
                          const std::function<void(v1::Job&)>& fill) -> bool {
    bool finished = false;
    jobs_.update(
        id,
        [&](JobEntry& e) {
          if (state != v1::JOB_STATE_CANCELLED && e.control->cancel_requested) return false;
          if (fill) fill(e.job);
          change_state(e.job, state, reason);
          e.job.mutable_progress()->set_phase("done");
          metrics_.count_finished(job_state_name(state), ms_between(started, Clock::now()) / 1000.0);
          finished = true;
          return true;
        },
        JobStore::Durability::on_disk);
    return finished;
  };

  v1::Timings timings;  // what was measured so far; the queued time is in the record already
  const auto record_timings = [&](v1::Job& job) {
    const double queued_ms = job.timings().queued_ms();
    *job.mutable_timings() = timings;
    job.mutable_timings()->set_queued_ms(queued_ms);
  };
  // What a run that did not succeed leaves: nothing of its own, but a frame job's finished frames (recorded in
  // the job, durably) stay, served by the frame routes and never rendered again.
  const auto remove_partial_outputs = [&] {
    remove_job_outputs(folder);
    if (!spec.has_frames()) return;
    const std::optional<v1::Job> now = jobs_.find(id);
    remove_unfinished_frames(folder, now ? finished_frame_numbers(*now) : std::set<int>{});
  };
  // CANCELLING -> CANCELLED, once the render has stopped and nothing it wrote is left.
  const auto finish_cancelled = [&] {
    remove_partial_outputs();
    finish(v1::JOB_STATE_CANCELLED, "cancelled by the client", record_timings);
  };
  try {
    RenderSettings settings = render_settings_for(spec, threads_per_job_);
    settings.cancel = &control->stop;
    if (max_paths_per_wave_ > 0) settings.max_paths_per_wave = max_paths_per_wave_;
    if (spec.has_frames()) {
      const FrameSequenceRun run{id, spec, control, folder, job->attempt, job->finished_frames, settings};
      const FrameSequenceResult frames = render_frame_sequence(scenes_, jobs_, metrics_, run, progress, timings);
      const int total = int(frame_numbers(spec.frames()).size());
      const bool succeeded = finish(
          v1::JOB_STATE_SUCCEEDED,
          "rendered " + std::to_string(total) + " frames (" + std::to_string(frames.rendered) + " in this run, " +
              seconds_text(timings.render_ms()) + ", " + settings.method + ")",
          [&](v1::Job& job) {
            record_timings(job);
            if (frames.rendered > 0) fill_statistics(*job.mutable_statistics(), frames.last);
            job.mutable_progress()->set_fraction(1.0);
            job.mutable_progress()->set_eta_seconds(0.0);
            job.mutable_progress()->set_frames_done(total);
            job.mutable_progress()->clear_frame();
            job.clear_warnings();
            for (const std::string& warning : frames.warnings) job.add_warnings(warning);
          });
      if (!succeeded) finish_cancelled();
      return;
    }
    const Clock::time_point load_start = Clock::now();
    const SceneForJob scene = scenes_.load(spec.scene_id());
    timings.set_load_ms(scene.from_cache ? 0.0 : ms_between(load_start, Clock::now()));
    throw_if_cancelled(&control->stop);
    progress.publish(kRenderStart, "load", 0);

    // The reference's image is read before the render, as dacrt-render reads --reference: a reference deleted
    // since the submission fails the job at once, not after the render.
    std::optional<ImageRGBA> reference;
    if (!spec.reference_job_id().empty()) reference = read_reference_image(spec.reference_job_id());
    const RenderResult result = render(*scene.scene, settings, [&](const RenderProgress& p) {
      // render()'s own "done" is our "write"; the job is done when its files are.
      if (p.phase != "done") {
        progress.publish(kRenderStart + (kRenderEnd - kRenderStart) * p.fraction, p.phase, p.bounce, p.eta_seconds);
      }
      return !control->stop.load();
    });
    const RenderStatistics& st = result.statistics;
    timings.set_render_ms(st.total_ms);
    timings.set_build_ms(st.build_ms);
    timings.set_trace_ms(st.trace_ms);
    timings.set_shade_ms(st.shade_ms);

    progress.publish(kRenderEnd, "write", 0);
    const Clock::time_point write_start = Clock::now();
    std::optional<ImageDifference> difference;
    if (reference) difference = compare_images(result.color, *reference);
    write_job_outputs(folder, *scene.scene, scene.hash, settings, result, difference);
    timings.set_write_ms(ms_between(write_start, Clock::now()));
    // The client may have asked while the files were written, or asks now: then finish() leaves the job
    // CANCELLING, and it ends cancelled (never CANCELLING -> SUCCEEDED).
    const bool succeeded =
        finish(v1::JOB_STATE_SUCCEEDED, "rendered in " + seconds_text(st.total_ms) + " (" + settings.method + ")",
               [&](v1::Job& job) {
                 metrics_.add_render(settings.method, st.rays, st.total_ms / 1000.0);
                 record_timings(job);
                 fill_statistics(*job.mutable_statistics(), st);
                 if (difference) {
                   v1::ImageDifference& error = *job.mutable_statistics()->mutable_vs_reference();
                   error.set_job_id(spec.reference_job_id());
                   error.set_rmse(difference->rmse);
                   error.set_relative_mse(difference->relative_mse);
                   error.set_psnr_db(difference->psnr_db);
                 }
                 job.mutable_progress()->set_fraction(1.0);
                 job.mutable_progress()->set_eta_seconds(0.0);
                 job.clear_warnings();
                 for (const std::string& warning : st.warnings) job.add_warnings(warning);
               });
    if (!succeeded) finish_cancelled();
  } catch (const RenderCancelled&) {
    remove_partial_outputs();
    if (!control->cancel_requested) return;  // a shutdown: the record still says running, so it runs again
    finish_cancelled();
  } catch (const std::bad_alloc&) {
    remove_partial_outputs();
    const bool failed = finish(v1::JOB_STATE_FAILED, "out of memory", [&](v1::Job& job) {
      record_timings(job);
      job.set_error("out of memory");
    });
    if (!failed) finish_cancelled();
  } catch (const std::exception& e) {
    remove_partial_outputs();
    const std::string message = as_valid_utf8(e.what());
    const bool failed = finish(v1::JOB_STATE_FAILED, message, [&](v1::Job& job) {
      record_timings(job);
      job.set_error(message);
    });
    if (!failed) finish_cancelled();
  }
}

}  // namespace dacrt::server
