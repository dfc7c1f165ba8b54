#pragma once
// A RenderJob from a request, checked field by field and completed with the defaults (job_defaults.h), then
// turned into the engine's RenderSettings. Every refusal is ApiError(invalid_argument) whose field is the JSON
// path of the bad value ("width", "camera.pose.eye.x") and whose message starts with that path, as the HTTP
// error body shows it.

#include <optional>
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

/// What a field left out of a request becomes on this server: the defaults of job_defaults.h, lowered to the
/// server's limits where they are above them (a server with --max-bounces 2 renders 2 bounces by default), so that
/// a default is never a value the server would refuse. GET /v1/methods lists these.
struct JobDefaults {
  int width = 0;
  int height = 0;
  int spp = 0;  ///< also lowered, per job, so that width x height x spp fits max_pixel_samples (at least 1)
  int bounces = 0;
};
JobDefaults job_defaults(const ServiceLimits& limits);

/// Why the defaults cannot work on a server with these limits (the default image at one sample per pixel is over
/// max_pixel_samples); empty when they can. The service refuses to start with such limits.
std::string defaults_conflict(const ServiceLimits& limits);

/// A label key as Kubernetes and Google Cloud allow it: [a-z][a-z0-9_-]{0,62}.
bool is_label_key(const std::string& key);
/// Checks a job's labels (for a job spec, or a ListJobs filter whose JSON path is `field`): at most 16, keys
/// [a-z][a-z0-9_-]{0,62}, values of at most 63 printable ASCII characters. ApiError(invalid_argument, field).
void check_labels(const google::protobuf::Map<std::string, std::string>& labels, const std::string& field);
/// A job's name: at most 128 printable ASCII characters (`field` names it in the error).
void check_job_name(const std::string& name, const std::string& field);

/// Folds an Idempotency-Key header into the spec: it becomes client_token. Both given and different:
/// ApiError(invalid_argument, "clientToken").
void apply_idempotency_key(v1::RenderJob& spec, const std::string& idempotency_key);

/// Checks every field of `spec` on its own (the scene id's form, not whether the scene exists) and returns it with
/// every optional field set: width, height, spp, bounces (job_defaults()), method, seed, threads, aovs; a pose's up
/// (+y when absent) and field of view (45 when 0). Also checks name, labels and priority (-100..100). Throws
/// ApiError(invalid_argument) naming the field.
v1::RenderJob validate_job(const v1::RenderJob& spec, const JobBounds& bounds);

/// The checks that need the scene: a camera index below the scene's camera count (ApiError(not_found,
/// "camera.index") otherwise).
/// A filled job's referenceJobId against that job (nullopt: none has the id): it must have succeeded and have
/// the same width and height. ApiError(invalid_argument, field referenceJobId) otherwise; nothing when no
/// reference is named.
void check_reference_job(const v1::RenderJob& filled, const std::optional<v1::Job>& reference);

void check_job_against_scene(const v1::RenderJob& filled, const v1::Scene& scene);

/// The engine's settings of a validated job. A job's threads of 0 become `threads_per_job` (>= 1).
RenderSettings render_settings_for(const v1::RenderJob& filled, int threads_per_job);

}  // namespace dacrt::server
