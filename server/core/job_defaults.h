#pragma once
// What a RenderJob field is when the request leaves it out: the same defaults as dacrt-render (RenderSettings),
// except threads, where 0 means "what the server gives each job" (ServiceConfig::threads_per_job).
// job_validation fills them in; method_catalog lists them.

#include <cstdint>

namespace dacrt::server {

inline constexpr int kDefaultWidth = 512;
inline constexpr int kDefaultHeight = 512;
inline constexpr int kDefaultSpp = 16;
inline constexpr int kDefaultBounces = 4;
inline constexpr const char* kDefaultMethod = "ours";
inline constexpr uint64_t kDefaultSeed = 1;
inline constexpr int kDefaultThreads = 0;
inline constexpr bool kDefaultAovs = false;
inline constexpr double kDefaultFovYDegrees = 45.0;  ///< CameraPose's default
/// Environment radiance components are limited to this (a bright sky is ~1e4 in these units).
inline constexpr double kMaxRadiance = 1e6;
/// client_token / Idempotency-Key: at most this many printable ASCII characters.
inline constexpr size_t kMaxClientTokenLength = 128;
/// A job's name: at most this many printable ASCII characters.
inline constexpr size_t kMaxJobNameLength = 128;
/// Labels as Kubernetes and Google Cloud have them: this many at most, keys [a-z][a-z0-9_-]{0,62}, values of at
/// most 63 printable ASCII characters.
inline constexpr size_t kMaxJobLabels = 16;
inline constexpr size_t kMaxLabelKeyLength = 63;
inline constexpr size_t kMaxLabelValueLength = 63;
/// A job's priority (higher runs first); 0 when the request leaves it out.
inline constexpr int kMinJobPriority = -100;
inline constexpr int kMaxJobPriority = 100;

/// A frame job (RenderJob.frames): dacrt-render's --fps default and range, and the most frames one job may hold
/// (its record lists every finished frame).
inline constexpr double kDefaultFps = 24.0;
inline constexpr double kMaxFps = 1000.0;
inline constexpr int kMaxFramesPerJob = 10000;

/// The methods a job may ask for; naive (brute force) exists in the engine for tests only.
inline constexpr const char* kJobMethods[] = {"afra", "ours", "embree"};

}  // namespace dacrt::server
