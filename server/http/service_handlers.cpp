// GET /v1/methods, GET /healthz, GET /metrics.
#include "server/http/http_errors.h"
#include "server/http/http_handlers.h"
#include "server/http/proto_json.h"
#include "server/http/request_parsing.h"

namespace dacrt::server {

void handle_list_methods(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {});
  response.set_content(to_json(context.backend.methods()), "application/json");
}

void handle_health(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {});
  if (context.stopping.load()) throw ApiError(ErrorCode::unavailable, "the server is shutting down");
  if (!context.backend.healthy()) {
    throw ApiError(ErrorCode::unavailable, "unhealthy: the data folder is not writable or the workers stopped");
  }
  response.set_content(R"({"status":"ok"})", "application/json");
}

void handle_metrics(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {});
  response.set_content(context.backend.metrics_text(), "text/plain; version=0.0.4; charset=utf-8");
}

}  // namespace dacrt::server
