// Backend: the stores, the queue, the workers and the metrics wired together. Each step's logic lives in its own
// file (job_validation, scene_store, job_store, job_runner, ...); this file orders the steps and holds the one
// lock that makes a submission atomic: the idempotency lookup, the queue bound, the scene check and the insert
// happen under submit_mutex, which delete_scene takes too, so a scene cannot disappear between a job's check
// and its record.
//
// Lock order: submit_mutex, then a store's mutex, then the queue's. Workers never take submit_mutex.

#include "server/core/backend.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <google/protobuf/util/message_differencer.h>

#include "server/core/data_folder_lock.h"
#include "server/core/durable_file.h"
#include "server/core/frame_outputs.h"
#include "server/core/frame_range.h"
#include "server/core/ids.h"
#include "server/core/job_listing.h"
#include "server/core/job_outputs.h"
#include "server/core/job_queue.h"
#include "server/core/job_retention.h"
#include "server/core/job_runner.h"
#include "server/core/job_store.h"
#include "server/core/job_validation.h"
#include "server/core/method_catalog.h"
#include "server/core/metrics.h"
#include "server/core/rfc3339_time.h"
#include "server/core/scene_store.h"
#include "server/core/worker_pool.h"

namespace dacrt::server {
namespace {

int hardware_threads() { return std::max(1, int(std::thread::hardware_concurrency())); }

ServiceConfig checked(ServiceConfig config) {
  const auto bad = [](const std::string& what) { throw std::invalid_argument("service config: " + what); };
  if (config.data_dir.empty()) bad("data_dir is empty");
  if (config.workers < 1 || config.workers > 1024) bad("workers must be in 1..1024");
  if (config.threads_per_job < 0 || config.threads_per_job > 4096) bad("threads_per_job must be in 0..4096");
  if (config.loaded_scene_cache < 0) bad("loaded_scene_cache must not be negative");
  const ServiceLimits& l = config.limits;
  if (l.max_image_side < 1 || l.max_image_side > 16384) bad("max_image_side must be in 1..16384 (the renderer's)");
  if (l.max_spp < 1 || l.max_spp > 65536) bad("max_spp must be in 1..65536 (the renderer's)");
  if (l.max_bounces < 0 || l.max_bounces > 64) bad("max_bounces must be in 0..64 (the renderer's)");
  if (l.max_pixel_samples < 1) bad("max_pixel_samples must be at least 1");
  if (l.max_queued_jobs < 1) bad("max_queued_jobs must be at least 1");
  if (l.max_scenes < 0) bad("max_scenes must not be negative");
  if (l.max_upload_bytes < 1 || l.max_body_bytes < 1) bad("max_upload_bytes and max_body_bytes must be positive");
  if (l.max_upload_files < 1) bad("max_upload_files must be at least 1");
  if (l.max_texture_pixels < 1) bad("max_texture_pixels must be at least 1");
  if (config.keep_finished_jobs < 0) bad("keep_finished_jobs must not be negative");
  if (config.keep_days < 0 || config.keep_days > 36500) bad("keep_days must be in 0..36500");
  // A default the server would refuse is no default: refuse to start instead (the others are lowered to fit).
  if (const std::string conflict = defaults_conflict(l); !conflict.empty()) bad(conflict);
  if (config.threads_per_job == 0) config.threads_per_job = std::max(1, hardware_threads() / config.workers);
  return config;
}

/// Removes everything under `folder` (uploads/: staged uploads and deleted scenes of an interrupted process).
std::filesystem::path emptied(const std::filesystem::path& folder) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    std::error_code ignored;
    std::filesystem::remove_all(entry.path(), ignored);
  }
  if (error) {
    throw ApiError(ErrorCode::internal, "cannot read the folder '" + folder.string() + "': " + error.message());
  }
  return folder;
}

std::filesystem::path make_data_folder(const std::string& data_dir, const char* name) {
  const std::filesystem::path folder = std::filesystem::path(data_dir) / name;
  create_directory_durably(folder);
  return folder;
}

[[noreturn]] void job_not_found(const std::string& id) {
  throw ApiError(ErrorCode::not_found, "no job with the id '" + id + "'", "id");
}

}  // namespace

struct Backend::State {
  explicit State(ServiceConfig c)
      : config(checked(std::move(c))),
        lock(config.data_dir),
        scenes_folder(make_data_folder(config.data_dir, "scenes")),
        jobs_folder(make_data_folder(config.data_dir, "jobs")),
        uploads_folder(emptied(make_data_folder(config.data_dir, "uploads"))),
        bounds{config.limits, hardware_threads()},
        scenes(scenes_folder, uploads_folder, config.loaded_scene_cache, config.limits),
        jobs(jobs_folder),
        runner(scenes, jobs, metrics, config.threads_per_job, config.max_paths_per_wave) {}

  ServiceConfig config;
  DataFolderLock lock;  // before anything touches the folder
  std::filesystem::path scenes_folder, jobs_folder, uploads_folder;
  JobBounds bounds;
  Metrics metrics;
  SceneStore scenes;
  JobStore jobs;
  JobQueue queue;
  JobRunner runner;
  std::mutex submit_mutex;
  std::chrono::system_clock::time_point last_created;  ///< the newest created_at or queued_at (under submit_mutex)
  std::mutex retention_mutex;  ///< one retention pass at a time (workers finish jobs side by side)
  std::atomic<bool> stopping{false};
  std::unique_ptr<WorkerPool> workers;  // last: started once everything above exists, stopped first

  /// A time for created_at and queued_at, strictly increasing within the process, so that the list and the
  /// queue after a restart keep the order of acceptance. Under submit_mutex.
  std::string next_stamp() {
    const auto now = std::chrono::system_clock::now();
    last_created = std::max(now, last_created + std::chrono::microseconds(1));
    return format_rfc3339(last_created);
  }

  /// Removes the finished jobs beyond config.keep_finished_jobs / keep_days. A job deleted meanwhile by its
  /// client is skipped; a job whose files cannot be removed is left to the next pass.
  void apply_retention() {
    const RetentionPolicy policy{config.keep_finished_jobs, config.keep_days};
    if (policy.keeps_all()) return;
    std::lock_guard lock(retention_mutex);
    for (const std::string& id : jobs_past_retention(jobs.finished_jobs(), policy, std::chrono::system_clock::now())) {
      try {
        jobs.remove_finished(id);
      } catch (const ApiError&) {
        // Gone already (deleted by its client), or its files could not be removed now.
      }
    }
  }

  void check_queue_room() const {
    if (queue.size() >= size_t(config.limits.max_queued_jobs)) {
      const int retry = retry_after_seconds();
      throw ApiError(ErrorCode::resource_exhausted,
                     std::to_string(queue.size()) + " jobs are waiting, this server's limit; retry in about " +
                         std::to_string(retry) + " s",
                     "", retry);
    }
  }

  int retry_after_seconds() const {
    // The jobs ahead of a retry, shared among the workers, at the recent run time (2 s before any job ran).
    const double per_job = metrics.recent_job_seconds() > 0 ? metrics.recent_job_seconds() : 2.0;
    const double ahead = double(queue.size() + size_t(workers->busy()));
    const double seconds = std::ceil(per_job * ahead / double(config.workers));
    return int(std::clamp(seconds, 1.0, 3600.0));
  }
};

Backend::Backend(ServiceConfig config) : state_(std::make_unique<State>(std::move(config))) {
  State& s = *state_;
  JobStore::Recovered recovered = s.jobs.recover();
  for (size_t i = 0; i < recovered.cancelled; ++i) s.metrics.count_finished("cancelled", 0.0);
  for (std::string& id : recovered.requeued) {
    const int priority = s.jobs.snapshot(id).job.spec().priority();
    s.queue.push(std::move(id), priority);
  }
  s.apply_retention();
  s.workers = std::make_unique<WorkerPool>(s.config.workers, s.queue, [&s](const std::string& id, int worker) {
    s.runner.run(id, worker);
    s.apply_retention();  // also while stopping: the job that just finished counts
  });
}

Backend::~Backend() {
  State& s = *state_;
  s.stopping = true;
  s.jobs.stop_all();  // running renders stop within milliseconds and stay "running" on disk
  s.workers->stop();
  // A job the client cancelled is never run again. Its worker finishes it as CANCELLED even when the shutdown
  // stopped the render, but a cancel that arrived after the worker had already let go of the job for the shutdown
  // leaves it CANCELLING: finish it here (and a start after a crash does the same with the record on disk).
  for (const v1::Job& job : s.jobs.list(v1::JOB_STATE_CANCELLING, 0)) {
    try {
      remove_job_outputs(s.jobs.job_folder(job.id()));
      s.jobs.update(
          job.id(),
          [&](JobEntry& e) {
            if (e.job.state() != v1::JOB_STATE_CANCELLING) return false;
            change_state(e.job, v1::JOB_STATE_CANCELLED, "cancelled: the server stopped while it was being cancelled");
            e.job.mutable_progress()->set_phase("done");
            s.metrics.count_finished("cancelled", 0.0);
            return true;
          },
          JobStore::Durability::on_disk);
    } catch (const std::exception&) {
      // The record could not be written: it stays CANCELLING on disk, and the next start cancels it.
    }
  }
}

const ServiceConfig& Backend::config() const { return state_->config; }

// Scenes ------------------------------------------------------------------------------------------------------

UploadResult Backend::upload_scene(std::vector<UploadedFile> files, const std::string& name) {
  if (state_->stopping) throw ApiError(ErrorCode::unavailable, "the server is shutting down");
  UploadResult result = state_->scenes.upload(std::move(files), name);
  state_->metrics.count_scene_upload(result.created);
  return result;
}

v1::Scene Backend::get_scene(const std::string& id) const {
  if (!is_scene_id(id)) throw ApiError(ErrorCode::not_found, "no scene with the id '" + id + "'", "id");
  return state_->scenes.get(id);
}

std::vector<v1::Scene> Backend::list_scenes() const { return state_->scenes.list(); }

void Backend::delete_scene(const std::string& id) {
  State& s = *state_;
  if (!is_scene_id(id)) throw ApiError(ErrorCode::not_found, "no scene with the id '" + id + "'", "id");
  std::lock_guard lock(s.submit_mutex);
  const v1::Scene scene = s.scenes.get(id);
  if (scene.builtin()) {
    throw ApiError(ErrorCode::conflict, "the scene '" + id + "' is built into the server and cannot be deleted", "id");
  }
  if (const std::optional<std::string> job = s.jobs.unfinished_job_on_scene(id)) {
    throw ApiError(ErrorCode::conflict,
                   "the scene '" + id + "' is used by the unfinished job " + *job + "; cancel it or wait for it",
                   "id");
  }
  s.scenes.remove(id);
}

// Jobs --------------------------------------------------------------------------------------------------------

SubmitResult Backend::submit_job(v1::RenderJob spec, const std::string& idempotency_key) {
  State& s = *state_;
  if (s.stopping) throw ApiError(ErrorCode::unavailable, "the server is shutting down");
  apply_idempotency_key(spec, idempotency_key);
  const v1::RenderJob filled = validate_job(spec, s.bounds);
  // A frame job's range is checked against the scene file's animations, read here (outside the lock: it parses
  // the file) and remembered by the store; an unknown scene lists none and is refused below.
  std::vector<AnimationSummary> animations;
  if (filled.has_frames()) {
    try {
      animations = s.scenes.animations(filled.scene_id());
    } catch (const SceneError& e) {
      throw ApiError(ErrorCode::invalid_argument, std::string("frames: the scene's animations cannot be read: ") +
                                                      e.what(), "frames");
    }
  }

  std::lock_guard lock(s.submit_mutex);
  if (!filled.client_token().empty()) {
    if (std::optional<v1::Job> existing = s.jobs.find_by_token(filled.client_token())) {
      if (!google::protobuf::util::MessageDifferencer::Equals(existing->spec(), filled)) {
        throw ApiError(ErrorCode::conflict,
                       "clientToken: the token was already used for job " + existing->id() +
                           ", which asked for a different render; use a new token for a new job",
                       "clientToken");
      }
      s.metrics.count_idempotent_replay();
      return {std::move(*existing), false};
    }
  }
  const std::optional<v1::Scene> scene = s.scenes.find(filled.scene_id());
  if (!scene) {
    throw ApiError(ErrorCode::not_found, "sceneId: no scene with the id '" + filled.scene_id() + "'", "sceneId");
  }
  check_job_against_scene(filled, *scene);
  if (filled.has_frames()) {
    choose_frame_animation(filled.frames(), animations, scene->builtin() ? scene->id() : scene->name());
  }
  if (!filled.reference_job_id().empty()) check_reference_job(filled, s.jobs.find(filled.reference_job_id()));
  s.check_queue_room();
  v1::Job job;
  job.set_id(new_job_id());
  *job.mutable_spec() = filled;
  // Strictly increasing within the process: a restart queues jobs again in the order of queued_at.
  job.set_created_at(s.next_stamp());
  job.set_queued_at(job.created_at());
  job.mutable_progress()->set_phase("queued");
  change_state(job, v1::JOB_STATE_QUEUED, "submitted");
  s.jobs.insert(job);  // durable before anyone hears of the job
  s.queue.push(job.id(), filled.priority());
  s.metrics.count_submitted();
  return {std::move(job), true};
}

v1::Job Backend::get_job(const std::string& id) const {
  if (!is_job_id(id)) job_not_found(id);
  return state_->jobs.snapshot(id).job;
}

std::vector<v1::Job> Backend::list_jobs(v1::JobState state, int limit) const {
  if (limit < 0) throw ApiError(ErrorCode::invalid_argument, "limit: must not be negative", "limit");
  if (!v1::JobState_IsValid(state)) {
    throw ApiError(ErrorCode::invalid_argument, "state: " + std::to_string(int(state)) + " is not a job state", "state");
  }
  return state_->jobs.list(state, size_t(limit));
}

v1::ListJobsResponse Backend::list_job_page(const v1::ListJobsRequest& request) const {
  return state_->jobs.page(checked_listing(request));
}

v1::Job Backend::cancel_job(const std::string& id) {
  State& s = *state_;
  if (!is_job_id(id)) job_not_found(id);
  // One atomic step under the store's lock, so that the worker sees either the job before the request (and
  // starts or finishes it as usual) or the request (and honours it); the change is on disk before the answer.
  v1::JobState before = v1::JOB_STATE_UNSPECIFIED;
  const v1::Job after = s.jobs.update(
      id,
      [&](JobEntry& e) {
        before = e.job.state();
        switch (before) {
          case v1::JOB_STATE_QUEUED:
            // No worker has started it: it is cancelled here. A worker that has just taken it from the queue
            // finds it no longer queued and leaves it.
            e.control->cancel_requested = true;
            e.control->stop = true;
            change_state(e.job, v1::JOB_STATE_CANCELLED, "cancelled by the client while queued");
            e.job.mutable_progress()->set_phase("done");
            s.metrics.count_finished("cancelled", 0.0);
            return true;
          case v1::JOB_STATE_RUNNING:
            // Its worker stops the render, removes what it wrote and then makes it CANCELLED.
            e.control->cancel_requested = true;
            e.control->stop = true;
            change_state(e.job, v1::JOB_STATE_CANCELLING, "cancel requested by the client");
            return true;
          default:
            return false;  // already cancelling (answered as it is), or finished (refused below)
        }
      },
      JobStore::Durability::on_disk);
  if (is_final_state(before)) {
    throw ApiError(ErrorCode::conflict, "the job " + id + " has already " +
                                            (before == v1::JOB_STATE_SUCCEEDED ? "succeeded"
                                             : before == v1::JOB_STATE_FAILED  ? "failed"
                                                                               : "been cancelled"),
                   "id");
  }
  if (before == v1::JOB_STATE_QUEUED) {
    s.queue.remove(id);  // false when a worker took it just now: it skips it
    s.apply_retention();  // a finished job more
  }
  return after;
}

void Backend::delete_job(const std::string& id) {
  if (!is_job_id(id)) job_not_found(id);
  if (const std::optional<v1::JobState> unfinished = state_->jobs.remove_finished(id)) {
    throw ApiError(ErrorCode::failed_precondition,
                   "the job " + id + " is " + job_state_name(*unfinished) +
                       "; only a finished job (succeeded, failed or cancelled) can be deleted: cancel it first",
                   "id");
  }
}

v1::Job Backend::requeue_job(const std::string& id) {
  State& s = *state_;
  if (!is_job_id(id)) job_not_found(id);
  if (s.stopping) throw ApiError(ErrorCode::unavailable, "the server is shutting down");
  const auto refuse_state = [&](v1::JobState state) {
    throw ApiError(ErrorCode::failed_precondition,
                   "the job " + id + " is " + job_state_name(state) +
                       "; only a failed or cancelled job can be requeued",
                   "id");
  };
  // Under submit_mutex as a submission: the queue bound, and a scene that cannot disappear meanwhile; and two
  // requeues of one job one after the other, so that neither removes the files of the run the other started.
  std::lock_guard lock(s.submit_mutex);
  const v1::Job before = s.jobs.snapshot(id).job;
  if (before.state() != v1::JOB_STATE_FAILED && before.state() != v1::JOB_STATE_CANCELLED) refuse_state(before.state());
  if (!s.scenes.find(before.spec().scene_id())) {
    throw ApiError(ErrorCode::not_found,
                   "sceneId: the job's scene '" + before.spec().scene_id() + "' no longer exists", "sceneId");
  }
  s.check_queue_room();
  // Final, so nothing writes its files now; removed before it can run again and write new ones.
  remove_job_outputs(s.jobs.job_folder(id));
  const std::string stamp = s.next_stamp();
  v1::JobState found = v1::JOB_STATE_UNSPECIFIED;
  const v1::Job after = s.jobs.update(
      id,
      [&](JobEntry& e) {
        found = e.job.state();
        if (found != v1::JOB_STATE_FAILED && found != v1::JOB_STATE_CANCELLED) return false;
        e.control = std::make_shared<JobControl>();
        e.queued_since = std::chrono::steady_clock::now();
        e.job.clear_error();
        e.job.clear_timings();
        e.job.clear_statistics();
        e.job.mutable_progress()->Clear();
        e.job.mutable_progress()->set_phase("queued");
        e.job.set_queued_at(stamp);
        change_state(e.job, v1::JOB_STATE_QUEUED, "requeued by the client");
        return true;
      },
      JobStore::Durability::on_disk);
  if (found != v1::JOB_STATE_FAILED && found != v1::JOB_STATE_CANCELLED) refuse_state(found);
  s.queue.push(id, after.spec().priority());
  return after;
}

JobSnapshot Backend::wait_for_change(const std::string& id, uint64_t seen_version,
                                     std::chrono::milliseconds timeout) const {
  if (!is_job_id(id)) job_not_found(id);
  return state_->jobs.wait_for_change(id, seen_version, timeout);
}

namespace {

/// The file at `path` as an output of `job_id`, with its size; ApiError(internal) when it cannot be read.
OutputFile existing_output(const std::filesystem::path& path, const std::string& content_type,
                           const std::string& job_id) {
  OutputFile file;
  file.path = path;
  file.content_type = content_type;
  std::error_code error;
  file.size_bytes = std::filesystem::file_size(file.path, error);
  if (error) {
    throw ApiError(ErrorCode::internal, "the output '" + file.path.filename().string() + "' of job " + job_id +
                                            " cannot be read: " + error.message());
  }
  return file;
}

void check_output_kind(v1::OutputKind kind) {
  if (!v1::OutputKind_IsValid(kind)) {
    throw ApiError(ErrorCode::invalid_argument, "kind: " + std::to_string(int(kind)) + " is not an output", "kind");
  }
}

}  // namespace

OutputFile Backend::output_file(const std::string& job_id, v1::OutputKind kind) const {
  if (!is_job_id(job_id)) job_not_found(job_id);
  check_output_kind(kind);
  const v1::Job job = state_->jobs.snapshot(job_id).job;
  if (job.state() != v1::JOB_STATE_SUCCEEDED) {
    throw ApiError(ErrorCode::not_ready, "the job " + job_id + " is " + job_state_name(job.state()) +
                                             "; its files exist once it has succeeded");
  }
  const std::filesystem::path folder = state_->jobs.job_folder(job_id);
  if (!job.spec().has_frames()) return existing_output(output_path(folder, kind), output_content_type(kind), job_id);
  // A sequence: its preview is the animated GIF of every frame, its image and statistics its last frame's (what
  // a farm's "latest frame" shows; every frame has its own routes).
  if (kind == v1::OUTPUT_KIND_PREVIEW_PNG) return existing_output(sequence_preview_path(folder), "image/gif", job_id);
  const int last = frame_numbers(job.spec().frames()).back();
  return existing_output(output_path(frame_folder(folder, last), kind), output_content_type(kind), job_id);
}

OutputFile Backend::frame_output_file(const std::string& job_id, int frame, v1::OutputKind kind) const {
  if (!is_job_id(job_id)) job_not_found(job_id);
  check_output_kind(kind);
  const v1::Job job = state_->jobs.snapshot(job_id).job;
  const auto no_frame = [&](const std::string& why) {
    throw ApiError(ErrorCode::not_found, "frame: " + std::to_string(frame) + " " + why, "frame");
  };
  if (!job.spec().has_frames()) no_frame("is not a frame of job " + job_id + ", which renders one image (no frames)");
  const v1::FrameRange& range = job.spec().frames();
  const std::vector<int> frames = frame_numbers(range);
  if (!std::binary_search(frames.begin(), frames.end(), frame)) {
    no_frame("is not a frame of job " + job_id + " (its frames are " + std::to_string(range.start()) + "-" +
             std::to_string(range.end()) + ":" + std::to_string(range.step()) + ")");
  }
  if (!finished_frame_numbers(job).contains(frame)) {
    no_frame("of job " + job_id + " has not finished (the job is " + job_state_name(job.state()) + ", " +
             std::to_string(job.finished_frames_size()) + " of " + std::to_string(frames.size()) +
             " frames finished)");
  }
  const std::filesystem::path folder = frame_folder(state_->jobs.job_folder(job_id), frame);
  return existing_output(output_path(folder, kind), output_content_type(kind), job_id);
}

v1::Statistics Backend::statistics(const std::string& job_id) const {
  const OutputFile file = output_file(job_id, v1::OUTPUT_KIND_STATS_JSON);
  v1::Statistics statistics = state_->jobs.snapshot(job_id).job.statistics();
  statistics.set_report_json(read_whole_file(file.path));
  return statistics;
}

v1::Statistics Backend::frame_statistics(const std::string& job_id, int frame) const {
  v1::Statistics statistics;
  statistics.set_report_json(read_whole_file(frame_output_file(job_id, frame, v1::OUTPUT_KIND_STATS_JSON).path));
  return statistics;
}

// Discovery, health, metrics ------------------------------------------------------------------------------------

v1::ListMethodsResponse Backend::methods() const { return method_catalog(state_->bounds); }

bool Backend::healthy() const {
  const State& s = *state_;
  return !s.stopping && s.workers->alive() == s.config.workers && ::access(s.jobs_folder.c_str(), W_OK) == 0 &&
         ::access(s.scenes_folder.c_str(), W_OK) == 0 && ::access(s.uploads_folder.c_str(), W_OK) == 0;
}

std::string Backend::metrics_text() const {
  const State& s = *state_;
  MetricGauges g;
  const std::map<v1::JobState, size_t> counts = s.jobs.count_by_state();
  for (const v1::JobState state : {v1::JOB_STATE_QUEUED, v1::JOB_STATE_RUNNING, v1::JOB_STATE_CANCELLING,
                                   v1::JOB_STATE_SUCCEEDED, v1::JOB_STATE_FAILED, v1::JOB_STATE_CANCELLED}) {
    const auto found = counts.find(state);
    g.jobs_by_state[job_state_name(state)] = found == counts.end() ? 0 : found->second;
  }
  g.scenes = s.scenes.count();
  g.queue_length = s.queue.size();
  g.queue_capacity = size_t(s.config.limits.max_queued_jobs);
  g.workers = s.workers->size();
  g.workers_busy = s.workers->busy();
  g.healthy = healthy();
  return s.metrics.text(g);
}

void Backend::count_request(const std::string& transport, int code) { state_->metrics.count_request(transport, code); }

}  // namespace dacrt::server
