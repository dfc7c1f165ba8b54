#include "server/core/job_validation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "server/core/api_error.h"
#include "server/core/frame_range.h"
#include "server/core/ids.h"
#include "server/core/job_defaults.h"
#include "server/core/job_store.h"

namespace dacrt::server {
namespace {

[[noreturn]] void refuse(const std::string& field, const std::string& message) {
  throw ApiError(ErrorCode::invalid_argument, field + ": " + message, field);
}

/// Shortest round-trip text of a double, for messages ("1e+300", "nan").
std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

int checked_int(bool present, int value, int fallback, const char* field, long long lo, long long hi) {
  if (!present) return fallback;
  if (value < lo || value > hi) {
    refuse(field, std::to_string(value) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  return value;
}

std::string method_list() {
  std::string list;
  for (const char* m : kJobMethods) list += (list.empty() ? "" : ", ") + std::string(m);
  return list;
}

void check_method(const std::string& method) {
  for (const char* m : kJobMethods) {
    if (method == m) return;
  }
  if (method == "naive") refuse("method", "naive (brute force) is for tests only; use one of " + method_list());
  // The name is echoed only when it is short printable text; anything else is described, not copied.
  bool printable = method.size() <= 32;
  for (const char c : method) printable = printable && c >= 0x20 && c < 0x7f;
  refuse("method", (printable ? "unknown method '" + method + "'" : std::string("unknown method")) +
                       " (expected one of: " + method_list() + ")");
}

bool is_printable_ascii(const std::string& text) {
  for (const char c : text) {
    if (c < 0x20 || c >= 0x7f) return false;
  }
  return true;
}

/// At most `max_length` printable ASCII characters.
void check_printable_text(const std::string& text, size_t max_length, const std::string& field) {
  if (text.size() > max_length) {
    refuse(field, "is " + std::to_string(text.size()) + " characters long; at most " + std::to_string(max_length) +
                      " are allowed");
  }
  if (!is_printable_ascii(text)) refuse(field, "must be printable ASCII characters only");
}

void check_client_token(const std::string& token) { check_printable_text(token, kMaxClientTokenLength, "clientToken"); }

/// A coordinate of a pose: finite, and still finite as the 32-bit float the renderer uses.
float pose_coordinate(double value, const std::string& field) {
  if (!std::isfinite(value) || std::fabs(value) > double(std::numeric_limits<float>::max())) {
    refuse(field, number_text(value) + " is not a finite 32-bit number");
  }
  return float(value);
}

Vec3f pose_vector(const v1::Vec3& v, const std::string& field) {
  return {pose_coordinate(v.x(), field + ".x"), pose_coordinate(v.y(), field + ".y"),
          pose_coordinate(v.z(), field + ".z")};
}

void check_pose(v1::CameraPose& pose) {
  if (!pose.has_up()) pose.mutable_up()->set_y(1.0);
  if (pose.fov_y_degrees() == 0.0) pose.set_fov_y_degrees(kDefaultFovYDegrees);
  const Vec3f eye = pose_vector(pose.eye(), "camera.pose.eye");
  const Vec3f target = pose_vector(pose.target(), "camera.pose.target");
  const Vec3f up = pose_vector(pose.up(), "camera.pose.up");
  const double fov = pose.fov_y_degrees();
  // A closed range that openapi.yaml can state and a float holds: the camera works in float, where 1e-300
  // becomes 0 and 179.999999999 becomes 180, both of which it refuses.
  constexpr double kMinFov = 0.001;
  constexpr double kMaxFov = 179.99;
  if (!std::isfinite(fov) || fov < kMinFov || fov > kMaxFov) {
    refuse("camera.pose.fovYDegrees", number_text(fov) + " is outside [0.001, 179.99] degrees (0: the default, 45)");
  }
  const float fov_float = float(fov);
  // In float, as PinholeCamera computes the frame (the same check), so what passes here also passes there.
  const CameraPoseNames names{"camera.pose.eye", "camera.pose.target", "camera.pose.up", "camera.pose.fovYDegrees"};
  if (const auto problem = find_camera_pose_problem(CameraPose{eye, target, up, fov_float}, names)) {
    refuse(problem->field, problem->message);
  }
}

void check_radiance(const v1::Vec3& radiance) {
  const std::pair<const char*, double> components[] = {
      {"environment.radiance.x", radiance.x()}, {"environment.radiance.y", radiance.y()},
      {"environment.radiance.z", radiance.z()}};
  for (const auto& [field, value] : components) {
    if (!std::isfinite(value) || value < 0.0 || value > kMaxRadiance) {
      refuse(field, number_text(value) + " is outside 0.." + number_text(kMaxRadiance));
    }
  }
}

}  // namespace

JobDefaults job_defaults(const ServiceLimits& limits) {
  JobDefaults d;
  d.width = std::min(kDefaultWidth, limits.max_image_side);
  d.height = std::min(kDefaultHeight, limits.max_image_side);
  d.spp = std::min(kDefaultSpp, limits.max_spp);
  d.bounces = std::min(kDefaultBounces, limits.max_bounces);
  return d;
}

std::string defaults_conflict(const ServiceLimits& limits) {
  const JobDefaults d = job_defaults(limits);
  const uint64_t pixels = uint64_t(d.width) * uint64_t(d.height);
  if (pixels <= limits.max_pixel_samples) return {};
  return "max_pixel_samples (--max-pixel-samples) " + std::to_string(limits.max_pixel_samples) +
         " is below the default image of " +
         std::to_string(d.width) + " x " + std::to_string(d.height) + " pixels at 1 sample per pixel (" +
         std::to_string(pixels) + ")";
}

bool is_label_key(const std::string& key) {
  if (key.empty() || key.size() > kMaxLabelKeyLength || key[0] < 'a' || key[0] > 'z') return false;
  for (const char c : key) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-')) return false;
  }
  return true;
}

void check_labels(const google::protobuf::Map<std::string, std::string>& labels, const std::string& field) {
  if (labels.size() > kMaxJobLabels) {
    refuse(field, std::to_string(labels.size()) + " labels; at most " + std::to_string(kMaxJobLabels) + " are allowed");
  }
  for (const auto& [key, value] : labels) {
    if (!is_label_key(key)) {
      // The key is echoed only when it is short printable text; anything else is described, not copied.
      const bool echo = key.size() <= kMaxLabelKeyLength + 1 && is_printable_ascii(key);
      refuse(field, (echo ? "the key '" + key + "'" : std::string("a key")) +
                        " is not a label key (a lowercase letter, then up to 62 of a-z, 0-9, _ and -)");
    }
    check_printable_text(value, kMaxLabelValueLength, field + "." + key);
  }
}

void check_job_name(const std::string& name, const std::string& field) {
  check_printable_text(name, kMaxJobNameLength, field);
}

void apply_idempotency_key(v1::RenderJob& spec, const std::string& idempotency_key) {
  if (idempotency_key.empty()) return;
  if (!spec.client_token().empty() && spec.client_token() != idempotency_key) {
    refuse("clientToken", "differs from the Idempotency-Key header; give one of them, or both the same");
  }
  spec.set_client_token(idempotency_key);
}

v1::RenderJob validate_job(const v1::RenderJob& spec, const JobBounds& bounds) {
  const ServiceLimits& limits = bounds.limits;
  v1::RenderJob job = spec;
  if (job.scene_id().empty()) refuse("sceneId", "is required (an uploaded scene's id, or \"cornell\")");
  if (!is_scene_id(job.scene_id())) {
    refuse("sceneId", "is not a scene id (64 lowercase hex digits, or the built-in \"cornell\")");
  }
  const JobDefaults defaults = job_defaults(limits);
  job.set_width(checked_int(spec.has_width(), spec.width(), defaults.width, "width", 1, limits.max_image_side));
  job.set_height(checked_int(spec.has_height(), spec.height(), defaults.height, "height", 1, limits.max_image_side));
  // spp left out: the default, or as many as fit max_pixel_samples at this size (at least 1).
  const uint64_t pixels = uint64_t(job.width()) * uint64_t(job.height());
  const int fitting_spp = int(std::clamp<uint64_t>(limits.max_pixel_samples / pixels, 1, uint64_t(defaults.spp)));
  job.set_spp(checked_int(spec.has_spp(), spec.spp(), fitting_spp, "spp", 1, limits.max_spp));
  const uint64_t samples = uint64_t(job.width()) * uint64_t(job.height()) * uint64_t(job.spp());
  if (samples > limits.max_pixel_samples) {
    refuse("spp", "width x height x spp = " + std::to_string(job.width()) + " x " + std::to_string(job.height()) +
                      " x " + std::to_string(job.spp()) + " = " + std::to_string(samples) +
                      " samples is over this server's limit of " + std::to_string(limits.max_pixel_samples));
  }
  if (spec.has_bounces() && spec.bounces() > limits.max_bounces) {
    refuse("bounces", std::to_string(spec.bounces()) + " is over this server's limit of " +
                          std::to_string(limits.max_bounces) + " (--max-bounces)");
  }
  job.set_bounces(checked_int(spec.has_bounces(), spec.bounces(), defaults.bounces, "bounces", 0, limits.max_bounces));
  job.set_method(spec.has_method() ? spec.method() : kDefaultMethod);
  check_method(job.method());
  if (!spec.has_seed()) job.set_seed(kDefaultSeed);
  if (spec.has_threads() && (spec.threads() < 0 || spec.threads() > bounds.max_threads)) {
    refuse("threads", std::to_string(spec.threads()) + " is outside 0.." + std::to_string(bounds.max_threads) +
                          " (this server's limit: its hardware threads)");
  }
  job.set_threads(checked_int(spec.has_threads(), spec.threads(), kDefaultThreads, "threads", 0, bounds.max_threads));
  if (!spec.has_aovs()) job.set_aovs(kDefaultAovs);
  switch (job.camera().kind_case()) {
    case v1::Camera::kIndex:
      if (job.camera().index() < 0) {
        refuse("camera.index", std::to_string(job.camera().index()) + " is negative (cameras count from 0)");
      }
      break;
    case v1::Camera::kPose: check_pose(*job.mutable_camera()->mutable_pose()); break;
    case v1::Camera::KIND_NOT_SET: break;
  }
  check_radiance(job.environment().radiance());
  // Both given, even a zero radiance: which of the two was meant is not ours to guess (and openapi.yaml can say
  // "not both" but not "not both unless zero").
  if (job.environment().auto_() && job.environment().has_radiance()) {
    refuse("environment.auto", "give environment.radiance or environment.auto: true, not both");
  }
  check_client_token(job.client_token());
  check_job_name(job.name(), "name");
  check_labels(job.labels(), "labels");
  job.set_priority(checked_int(true, spec.priority(), 0, "priority", kMinJobPriority, kMaxJobPriority));
  if (!job.reference_job_id().empty() && !is_job_id(job.reference_job_id())) {
    refuse("referenceJobId", "is not a job id (32 lowercase hex digits)");
  }
  if (job.has_frames()) {
    // As dacrt-render: one reference image cannot be compared with every frame of a sequence.
    if (!job.reference_job_id().empty()) refuse("referenceJobId", "is not valid with frames (one reference, many frames)");
    check_frame_fields(*job.mutable_frames());
  }
  return job;
}

void check_reference_job(const v1::RenderJob& filled, const std::optional<v1::Job>& reference) {
  const std::string& id = filled.reference_job_id();
  if (id.empty()) return;
  if (!reference) refuse("referenceJobId", "no job with the id '" + id + "'");
  if (reference->state() != v1::JOB_STATE_SUCCEEDED) {
    refuse("referenceJobId", "the job " + id + " is " + job_state_name(reference->state()) +
                                 "; a reference must have succeeded");
  }
  const v1::RenderJob& r = reference->spec();
  if (r.width() != filled.width() || r.height() != filled.height()) {
    refuse("referenceJobId", "the job " + id + " is " + std::to_string(r.width()) + "x" + std::to_string(r.height()) +
                                 ", this job " + std::to_string(filled.width()) + "x" +
                                 std::to_string(filled.height()) + "; a reference must have the same size");
  }
}

void check_job_against_scene(const v1::RenderJob& filled, const v1::Scene& scene) {
  if (filled.camera().kind_case() != v1::Camera::kIndex) return;
  const int index = filled.camera().index();
  if (uint64_t(index) >= scene.cameras()) {
    throw ApiError(ErrorCode::not_found,
                   "camera.index: the scene " + scene.id() + " has " + std::to_string(scene.cameras()) +
                       " camera(s); there is no camera " + std::to_string(index),
                   "camera.index");
  }
}

RenderSettings render_settings_for(const v1::RenderJob& filled, int threads_per_job) {
  RenderSettings s;
  s.width = filled.width();
  s.height = filled.height();
  s.spp = filled.spp();
  s.bounces = filled.bounces();
  s.method = filled.method();
  s.seed = filled.seed();
  s.threads = filled.threads() > 0 ? filled.threads() : std::max(1, threads_per_job);
  switch (filled.camera().kind_case()) {
    case v1::Camera::kIndex: s.camera = filled.camera().index(); break;
    case v1::Camera::kPose: {
      const v1::CameraPose& p = filled.camera().pose();
      const auto vec = [](const v1::Vec3& v) { return Vec3f{float(v.x()), float(v.y()), float(v.z())}; };
      s.camera_pose = CameraPose{vec(p.eye()), vec(p.target()), vec(p.up()), float(p.fov_y_degrees())};
      break;
    }
    case v1::Camera::KIND_NOT_SET: break;
  }
  const v1::Vec3& r = filled.environment().radiance();
  s.environment = Vec3f{float(r.x()), float(r.y()), float(r.z())};
  s.environment_auto = filled.environment().auto_();
  s.aovs = filled.aovs();
  return s;
}

}  // namespace dacrt::server
