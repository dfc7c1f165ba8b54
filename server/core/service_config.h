#pragma once
// How the service core is set up: where it keeps its data, how many jobs run at once, and the limits every
// request is checked against. dacrt-server fills it from its command line (server/server_options.h).

#include <cstdint>
#include <string>

#include "render/job_limits.h"

namespace dacrt::server {

/// Bounds on what one request may ask for. A request over any of them is refused (400, 413 or 429), never cut.
struct ServiceLimits {
  uint64_t max_upload_bytes = uint64_t(256) << 20;  ///< one scene upload, all its files together (413); an
                                                    ///< archive's files are counted decompressed
  uint64_t max_upload_files = 10000;  ///< files of one upload, or entries of an archive, folders included (413)
  /// One texture's width * height (2^26: 8192^2, 1 GiB decoded) and all decoded textures of a scene together:
  /// a texture over either is ignored with a warning on the Scene, checked from its header before decoding, so
  /// that no upload can make the server allocate more (decoded pixels are 16 bytes each).
  int64_t max_texture_pixels = int64_t(1) << 26;
  uint64_t max_texture_bytes = uint64_t(2) << 30;
  uint64_t max_body_bytes = uint64_t(1) << 20;      ///< any JSON request body (413)
  // The job ceilings start as dacrt-render's (render/job_limits.h), so both programs refuse the same jobs.
  int max_image_side = kDefaultJobLimits.max_image_side;            ///< width and height, each
  uint64_t max_pixel_samples = kDefaultJobLimits.max_pixel_samples;  ///< width * height * spp (4096^2 x 16)
  int max_spp = kDefaultJobLimits.max_spp;
  int max_bounces = kDefaultJobLimits.max_bounces;
  int max_queued_jobs = 256;     ///< queued (not yet running) jobs; beyond, submissions get 429 + Retry-After
  int max_scenes = 1000;         ///< stored uploaded scenes (409 beyond: delete some)
  int request_timeout_seconds = 30;  ///< reading a request / writing a response (HTTP); gRPC deadlines are the client's
};

struct ServiceConfig {
  std::string data_dir;          ///< created when missing; scenes/, jobs/ and uploads/ live under it
  int workers = 1;               ///< jobs rendered at once (the bounded pool)
  int threads_per_job = 0;       ///< threads of a job that asks for 0; 0 here: hardware threads / workers (>= 1)
  int loaded_scene_cache = 4;    ///< scenes kept loaded in memory between jobs (least recently used go first)
  /// Paths a job traces together (RenderSettings::max_paths_per_wave: about 140 bytes each, so the memory of a
  /// running job); 0: the renderer's default (2^24, about 2.3 GiB). The image does not depend on it.
  uint64_t max_paths_per_wave = 0;
  /// Retention of finished (succeeded, failed, cancelled) jobs, applied at start and after each job finishes,
  /// oldest finished first; queued and running jobs are never removed. 0: keep all.
  int keep_finished_jobs = 0;  ///< keep the newest this many finished jobs
  int keep_days = 0;           ///< remove finished jobs that finished more than this many days ago
  ServiceLimits limits;
};

}  // namespace dacrt::server
