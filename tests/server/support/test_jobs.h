#pragma once
// Render jobs every service test can afford (milliseconds), and the final-state test, for the core and gRPC
// tests (the HTTP tests build the same job as JSON in http_test_client.h).

#include <string>

#include "dacrt/v1/render.pb.h"

namespace dacrt::server::testing {

/// The Cornell box at 32 x 32, 1 spp, 1 bounce: a few milliseconds.
inline v1::RenderJob tiny_job(const std::string& scene_id = "cornell") {
  v1::RenderJob job;
  job.set_scene_id(scene_id);
  job.set_width(32);
  job.set_height(32);
  job.set_spp(1);
  job.set_bounces(1);
  return job;
}

inline bool is_final(v1::JobState state) {
  return state == v1::JOB_STATE_SUCCEEDED || state == v1::JOB_STATE_FAILED || state == v1::JOB_STATE_CANCELLED;
}

}  // namespace dacrt::server::testing
