#pragma once
// A RenderJob from a request, checked field by field and completed with the defaults (job_defaults.h), then
// turned into the engine's RenderSettings. Every refusal is ApiError(invalid_argument) whose field is the JSON
// path of the bad value ("width", "camera.pose.eye.x") and whose message starts with that path, as the HTTP
// error body shows it.

#include <string>

#include "dacrt/v1/render.pb.h"
#include "render/render_settings.h"
#include "server/core/service_config.h"

namespace dacrt::server {

/// What a job's values are checked against besides the fixed rules.
struct JobBounds {
  ServiceLimits limits;
  int max_threads = 1;  ///< the machine's hardware threads
};

/// Folds an Idempotency-Key header into the spec: it becomes client_token. Both given and different:
/// ApiError(invalid_argument, "clientToken").
void apply_idempotency_key(v1::RenderJob& spec, const std::string& idempotency_key);

/// Checks every field of `spec` on its own (the scene id's form, not whether the scene exists) and returns it with
/// every optional field set: width, height, spp, bounces, method, seed, threads, aovs; a pose's up (+y when
/// absent) and field of view (45 when 0). Throws ApiError(invalid_argument) naming the field.
v1::RenderJob validate_job(const v1::RenderJob& spec, const JobBounds& bounds);

/// The checks that need the scene: a camera index below the scene's camera count (ApiError(not_found,
/// "camera.index") otherwise).
void check_job_against_scene(const v1::RenderJob& filled, const v1::Scene& scene);

/// The engine's settings of a validated job. A job's threads of 0 become `threads_per_job` (>= 1).
RenderSettings render_settings_for(const v1::RenderJob& filled, int threads_per_job);

}  // namespace dacrt::server
