#pragma once
// What the in-process Backend tests share: a Backend on a fresh temporary data folder, tiny jobs, and waiting
// for a job's end through wait_for_change (the same call the transports' watch streams use).

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "server/core/backend.h"
#include "tests/server/support/server_process.h"
#include "tests/server/support/test_jobs.h"

namespace dacrt::server::testing {

/// One worker with one render thread, so tests running side by side on two cores do not fight.
inline ServiceConfig test_config(const std::string& data_dir, int workers = 1) {
  ServiceConfig config;
  config.data_dir = data_dir;
  config.workers = workers;
  config.threads_per_job = 1;
  return config;
}

/// A job that renders for long enough (about 1.3 s on one thread, 300 MiB) to be caught running; its render
/// stops within milliseconds when cancelled.
inline v1::RenderJob long_job() {
  v1::RenderJob job = tiny_job();
  job.set_width(128);
  job.set_height(128);
  job.set_spp(64);
  job.set_bounces(8);
  return job;
}

/// Waits (up to `timeout`) for the job to reach a final state, and returns it then.
inline v1::Job wait_until_final(const Backend& backend, const std::string& id,
                                std::chrono::milliseconds timeout = std::chrono::seconds(120)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  JobSnapshot snapshot = backend.wait_for_change(id, 0, std::chrono::milliseconds(0));
  while (!is_final(snapshot.job.state()) && std::chrono::steady_clock::now() < deadline) {
    snapshot = backend.wait_for_change(id, snapshot.version, std::chrono::milliseconds(200));
  }
  return snapshot.job;
}

/// Waits until the job is running and its render has begun tracing (so a render is in progress).
inline v1::Job wait_until_tracing(const Backend& backend, const std::string& id,
                                  std::chrono::milliseconds timeout = std::chrono::seconds(60)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  JobSnapshot snapshot = backend.wait_for_change(id, 0, std::chrono::milliseconds(0));
  while (std::chrono::steady_clock::now() < deadline && !is_final(snapshot.job.state()) &&
         !(snapshot.job.state() == v1::JOB_STATE_RUNNING && snapshot.job.progress().phase() == "trace")) {
    snapshot = backend.wait_for_change(id, snapshot.version, std::chrono::milliseconds(200));
  }
  return snapshot.job;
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
