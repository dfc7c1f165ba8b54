#pragma once
// What the in-process Backend tests share: a Backend on a fresh temporary data folder, tiny jobs and a job that
// never ends by itself, and waiting for a job's changes through wait_for_change (the same call the transports'
// watch streams use) rather than for a time.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "server/core/backend.h"
#include "tests/server/support/server_process.h"
#include "tests/server/support/test_jobs.h"

namespace dacrt::server::testing {

/// One worker with one render thread, so tests running side by side on two cores do not fight, and waves of
/// 2^16 paths (about 9 MiB) instead of the renderer's 2^24 (2.3 GiB), so that long_job() costs no memory.
inline ServiceConfig test_config(const std::string& data_dir, int workers = 1) {
  ServiceConfig config;
  config.data_dir = data_dir;
  config.workers = workers;
  config.threads_per_job = 1;
  config.max_paths_per_wave = uint64_t(1) << 16;
  return config;
}

/// test_config without the loaded-scene cache: every job loads its scene from its files (a StalledScene holds
/// its job there; a scene whose files change on disk is read again).
inline ServiceConfig uncached_test_config(const std::string& data_dir) {
  ServiceConfig config = test_config(data_dir);
  config.loaded_scene_cache = 0;
  return config;
}

/// A job that never ends by itself within a test, on any machine: 2^28 paths (the most a job may have) of up to
/// 32 bounces, which is tens of minutes on one fast thread. Tests that need a job still running (or a job still
/// queued behind it) when they act use it, then cancel it or destroy the Backend; its render stops within
/// milliseconds either way.
inline v1::RenderJob long_job() {
  v1::RenderJob job = tiny_job();
  job.set_width(128);
  job.set_height(128);
  job.set_spp(16384);
  job.set_bounces(32);
  return job;
}

/// Waits for the job's changes until `done(job)` holds or `guard` passes (a guard against a hang, not a measure:
/// the caller asserts on what it gets), and returns the job then.
template <typename Done>
v1::Job wait_until(const Backend& backend, const std::string& id, Done&& done,
                   std::chrono::milliseconds guard = std::chrono::seconds(120)) {
  const auto deadline = std::chrono::steady_clock::now() + guard;
  JobSnapshot snapshot = backend.wait_for_change(id, 0, std::chrono::milliseconds(0));
  while (!done(snapshot.job) && std::chrono::steady_clock::now() < deadline) {
    snapshot = backend.wait_for_change(id, snapshot.version, std::chrono::milliseconds(200));
  }
  return snapshot.job;
}

/// Waits for the job to reach a final state, and returns it then.
inline v1::Job wait_until_final(const Backend& backend, const std::string& id,
                                std::chrono::milliseconds guard = std::chrono::seconds(120)) {
  return wait_until(backend, id, [](const v1::Job& job) { return is_final(job.state()); }, guard);
}

/// Waits until the job has left the queue (for a job on a StalledScene: it is running, held in its load), and
/// returns it then.
inline v1::Job wait_until_dequeued(const Backend& backend, const std::string& id) {
  return wait_until(backend, id, [](const v1::Job& job) { return job.state() != v1::JOB_STATE_QUEUED; });
}

/// Waits until the job is running and its render has begun tracing (so a render is in progress).
inline v1::Job wait_until_tracing(const Backend& backend, const std::string& id,
                                  std::chrono::milliseconds guard = std::chrono::seconds(120)) {
  return wait_until(
      backend, id,
      [](const v1::Job& job) {
        return is_final(job.state()) || (job.state() == v1::JOB_STATE_RUNNING && job.progress().phase() == "trace");
      },
      guard);
}

/// The job's states in the order of its history.
inline std::vector<v1::JobState> states_of(const v1::Job& job) {
  std::vector<v1::JobState> states;
  for (const v1::StateChange& change : job.history()) states.push_back(change.state());
  return states;
}

/// The newest entry of the job's history (an empty one when there is none).
inline v1::StateChange last_change(const v1::Job& job) {
  return job.history().empty() ? v1::StateChange() : job.history(job.history_size() - 1);
}

/// The value of the metrics sample `name{labels}` (-1 when the text has no such line).
inline double metric_value(const std::string& text, const std::string& sample) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(sample + " ", 0) == 0) return std::stod(line.substr(sample.size() + 1));
  }
  return -1;
}

inline std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

/// Runs `call` and returns the ApiError it throws; fails the test when it throws nothing.
template <typename Call>
ApiError api_error_of(Call&& call) {
  try {
    call();
  } catch (const ApiError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an ApiError";
  return ApiError(ErrorCode::internal, "no error was thrown");
}

}  // namespace dacrt::server::testing
