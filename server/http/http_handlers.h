#pragma once
// The handlers of the HTTP routes (http_routes.h), one per route, each a translation: request -> Backend call ->
// JSON or a file. They throw ApiError; http_server.cpp catches it once per request and writes the error body.

#include <atomic>
#include <chrono>

#include <httplib.h>

#include "server/core/backend.h"

namespace dacrt::server {

/// What the handlers share: the core, and the state of the event streams (which hold a server thread each).
struct HttpContext {
  Backend& backend;
  /// Set when the server stops: open event streams end at their next wake-up.
  std::atomic<bool> stopping{false};
  /// A comment line goes to an idle event stream this often, so that proxies and clients keep it open.
  std::chrono::milliseconds event_keepalive_interval{15'000};
  /// Event streams open now, and the most allowed (the rest of the thread pool stays for ordinary requests).
  std::atomic<int> open_event_streams{0};
  int max_event_streams = 48;

  explicit HttpContext(Backend& b) : backend(b) {}
};

// Scenes (scene_handlers.cpp)
void handle_upload_scene(HttpContext& context, const httplib::Request& request, httplib::Response& response,
                         const httplib::ContentReader& reader);
void handle_list_scenes(HttpContext& context, const httplib::Request& request, httplib::Response& response);
void handle_get_scene(HttpContext& context, const httplib::Request& request, httplib::Response& response);
void handle_delete_scene(HttpContext& context, const httplib::Request& request, httplib::Response& response);

// Jobs (job_handlers.cpp)
void handle_submit_job(HttpContext& context, const httplib::Request& request, httplib::Response& response,
                       const httplib::ContentReader& reader);
void handle_list_jobs(HttpContext& context, const httplib::Request& request, httplib::Response& response);
void handle_get_job(HttpContext& context, const httplib::Request& request, httplib::Response& response);
void handle_delete_job(HttpContext& context, const httplib::Request& request, httplib::Response& response);
void handle_cancel_job(HttpContext& context, const httplib::Request& request, httplib::Response& response);
void handle_requeue_job(HttpContext& context, const httplib::Request& request, httplib::Response& response);

// A job's files (job_output_handlers.cpp): streamed from disk with their Content-Type and Content-Length.
void handle_job_output(HttpContext& context, const httplib::Request& request, httplib::Response& response,
                       v1::OutputKind kind);
/// GET /v1/jobs/{id}/frames/{frame}/...: a frame job's frame, as handle_job_output serves the job's files.
void handle_frame_output(HttpContext& context, const httplib::Request& request, httplib::Response& response,
                         v1::OutputKind kind);

// Server-sent events of a job's changes (job_event_stream.cpp).
void handle_job_events(HttpContext& context, const httplib::Request& request, httplib::Response& response);

// Discovery, health and metrics (service_handlers.cpp)
void handle_list_methods(HttpContext& context, const httplib::Request& request, httplib::Response& response);
void handle_health(HttpContext& context, const httplib::Request& request, httplib::Response& response);
void handle_metrics(HttpContext& context, const httplib::Request& request, httplib::Response& response);

}  // namespace dacrt::server
