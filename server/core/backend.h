#pragma once
// The render service without its transports: scenes, jobs, their queue and workers, durability and metrics.
// server/http and server/grpc only translate requests into these calls and ApiError into their status codes
// (STYLE.md: "server/ only translates"); everything here is in terms of the proto messages of
// proto/dacrt/v1/render.proto, so both transports share one schema.
//
// Thread safety: every public member may be called from any thread at any time.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dacrt/v1/render.pb.h"
#include "server/core/api_error.h"
#include "server/core/service_config.h"

namespace dacrt::server {

/// One file of a scene upload: its path inside the upload (upload_path.h: "scene.gltf", "textures/a.png") and
/// its bytes.
struct UploadedFile {
  std::string name;
  std::string bytes;
};

struct UploadResult {
  v1::Scene scene;
  bool created = false;  ///< false: the same content was already stored (the upload is idempotent)
};

struct SubmitResult {
  v1::Job job;
  bool created = false;  ///< false: the client token named an existing job, which is returned as it is
};

/// A job snapshot and its version: the version increases with every change of the job (state, progress).
struct JobSnapshot {
  v1::Job job;
  uint64_t version = 0;
};

/// Where an output file of a job is, and what it is.
struct OutputFile {
  std::filesystem::path path;
  std::string content_type;  ///< image/x-exr, image/png, application/json
  uint64_t size_bytes = 0;
};

class Backend {
 public:
  /// Opens (or creates) config.data_dir: reads every stored scene and job record, removes leftovers of
  /// interrupted writes, puts jobs that were queued or running back in the queue (with the reason "requeued after
  /// a server restart", by priority, then in the order they were queued), makes jobs that were being cancelled
  /// CANCELLED, applies the retention (config.keep_finished_jobs, keep_days; again after each job finishes), and
  /// starts the workers. Throws ApiError(internal) when the folder cannot be used, and
  /// std::invalid_argument for a bad config.
  explicit Backend(ServiceConfig config);
  /// Stops the workers: running renders are stopped and stay queued on disk, so the next start runs them again;
  /// a job the client was cancelling ends CANCELLED.
  ~Backend();
  Backend(const Backend&) = delete;
  Backend& operator=(const Backend&) = delete;

  // Scenes ------------------------------------------------------------------------------------------------------

  /// Checks the file set (one .glb, or one .gltf plus the files it names, or one archive holding them:
  /// scene_archive.h; relative paths into sub-folders; every URI a data: URI or a path below the scene file's
  /// folder, a buffer one of the uploaded files), loads it with the renderer's loader (its message in a 400
  /// when it fails; a missing texture is a warning), and stores it content-addressed: the id is the SHA-256 of
  /// the bytes (the .gltf's, then its buffers' and images' in the file's order, as dacrt-render's
  /// dacrt/sceneHash). `name`: the client's name for the scene (scene_name.h; empty: derived from the files).
  /// Throws ApiError.
  UploadResult upload_scene(std::vector<UploadedFile> files, const std::string& name = {});
  v1::Scene get_scene(const std::string& id) const;       ///< ApiError(not_found)
  std::vector<v1::Scene> list_scenes() const;              ///< built-in first, then uploads by time
  /// ApiError(not_found); ApiError(conflict) for a built-in scene or one that a queued or running job uses.
  void delete_scene(const std::string& id);

  // Jobs --------------------------------------------------------------------------------------------------------

  /// Validates every field (ApiError(invalid_argument) naming it; not_found for an unknown scene, or a camera index
  /// the scene lacks), fills the defaults, writes the job record durably, then queues it. A job whose
  /// spec.client_token (or `idempotency_key`, which takes its place; both given and different: invalid_argument)
  /// names an existing job returns that job when the specs agree, and ApiError(conflict) when they differ.
  /// ApiError(resource_exhausted) with retry_after_seconds when the queue is full.
  SubmitResult submit_job(v1::RenderJob spec, const std::string& idempotency_key = {});
  v1::Job get_job(const std::string& id) const;  ///< ApiError(not_found)
  /// Newest first; state UNSPECIFIED lists all; limit 0: all (unpaged, for the service's own use and tests).
  std::vector<v1::Job> list_jobs(v1::JobState state = v1::JOB_STATE_UNSPECIFIED, int limit = 0) const;
  /// ListJobs: one page of the jobs that pass the request's filters (state, name, labels), newest first by
  /// (created_at, id), and the token of the next page (empty on the last); see job_listing.h. ApiError(
  /// invalid_argument) naming a bad field (pageToken for a token this server did not give out).
  v1::ListJobsResponse list_job_page(const v1::ListJobsRequest& request) const;
  /// Never waits for a render. A queued job is cancelled at once (CANCELLED). A running one becomes CANCELLING
  /// (the request in its history, on disk before this returns) and its worker makes it CANCELLED once the render
  /// has stopped and its partial outputs are removed, even when the render had already finished; watch it with
  /// wait_for_change. A cancelling job is returned unchanged. Returns the job after. ApiError(not_found);
  /// ApiError(conflict) when it had already finished (succeeded, failed or cancelled).
  v1::Job cancel_job(const std::string& id);
  /// Removes a finished (succeeded, failed or cancelled) job, its record and its files. ApiError(not_found);
  /// ApiError(failed_precondition) naming the state for a queued, running or cancelling job.
  void delete_job(const std::string& id);
  /// Queues a failed or cancelled job again: its old output files are removed, it becomes QUEUED ("requeued by
  /// the client", its history kept; error, timings and statistics cleared) durably and goes into the queue at its
  /// priority, as a submission would. ApiError(failed_precondition) for any other state; ApiError(not_found) when
  /// the job or its scene is gone; ApiError(resource_exhausted) when the queue is full.
  v1::Job requeue_job(const std::string& id);
  /// Waits until the job's version exceeds `seen_version` or `timeout` passes; returns the snapshot then (its
  /// version equals seen_version after a timeout without change). ApiError(not_found).
  JobSnapshot wait_for_change(const std::string& id, uint64_t seen_version, std::chrono::milliseconds timeout) const;
  /// ApiError(not_found) for an unknown job; ApiError(not_ready) naming the state for a job that has not
  /// succeeded (queued, running, cancelling, ...).
  OutputFile output_file(const std::string& job_id, v1::OutputKind kind) const;
  /// The full statistics report of a succeeded job (stats.json) plus the summary (GetStatistics).
  v1::Statistics statistics(const std::string& job_id) const;
  /// A frame job's files: of a succeeded one, its last frame's EXR and statistics and the sequence's animated GIF
  /// (kind PREVIEW_PNG, content type image/gif) through output_file(); here frame `frame`'s own, served in any
  /// state once the frame is finished (a cancelled or failed sequence keeps the frames it finished).
  /// ApiError(not_found) naming the frame for a frame the job does not have, one not finished yet, and for a job
  /// without frames.
  OutputFile frame_output_file(const std::string& job_id, int frame, v1::OutputKind kind) const;
  /// Frame `frame`'s stats.json as report_json (the summary fields are the job's, for its last frame).
  v1::Statistics frame_statistics(const std::string& job_id, int frame) const;

  // Discovery, health, metrics ------------------------------------------------------------------------------------

  /// Each method (afra, ours, embree) with every RenderJob parameter, its default and its bounds (the limits).
  v1::ListMethodsResponse methods() const;
  /// Whether the data folder is writable and the workers are alive.
  bool healthy() const;
  /// Prometheus text exposition format (0.0.4): dacrt_jobs{state=...}, dacrt_jobs_submitted_total,
  /// dacrt_rays_traced_total{method=...}, dacrt_render_seconds_total{method=...}, dacrt_scenes,
  /// dacrt_requests_total{transport=...,code=...}, dacrt_queue_capacity, ...
  std::string metrics_text() const;
  /// The transports report every answered request here (code: HTTP status, or the gRPC code's number).
  void count_request(const std::string& transport, int code);

  const ServiceConfig& config() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace dacrt::server
