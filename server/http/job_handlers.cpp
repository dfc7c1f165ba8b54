// POST /v1/jobs (a RenderJob; Idempotency-Key), GET /v1/jobs (?state, ?limit), GET /v1/jobs/{id},
// DELETE /v1/jobs/{id} (cancel: 200 with the job CANCELLED when it was queued, CANCELLING when it was running,
// unchanged when it was cancelling; 409 once finished).
#include <algorithm>
#include <cctype>

#include "server/http/http_errors.h"
#include "server/http/http_handlers.h"
#include "server/http/proto_json.h"
#include "server/http/request_parsing.h"

namespace dacrt::server {
namespace {

/// ?state= takes the enum's name (JOB_STATE_RUNNING) or its short lower-case form (running).
v1::JobState parse_state(const std::string& text) {
  v1::JobState state = v1::JOB_STATE_UNSPECIFIED;
  if (v1::JobState_Parse(text, &state)) return state;
  std::string upper = "JOB_STATE_";
  for (const char c : text) upper += char(std::toupper(static_cast<unsigned char>(c)));
  const bool lower_case = std::all_of(text.begin(), text.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)); });
  if (lower_case && !text.empty() && text != "unspecified" && v1::JobState_Parse(upper, &state)) return state;
  throw ApiError(ErrorCode::invalid_argument,
                 "state: " + quote_request_text(text) +
                     " is not a job state (queued, running, cancelling, succeeded, failed, cancelled or JOB_STATE_...)",
                 "state");
}

void set_job_response(httplib::Response& response, const v1::Job& job) {
  response.set_content(to_json(job), "application/json");
}

}  // namespace

void handle_submit_job(HttpContext& context, const httplib::Request& request, httplib::Response& response,
                       const httplib::ContentReader& reader) {
  check_query_parameters(request, {});
  require_json_content(request);
  const std::string body = read_body(reader, context.backend.config().limits.max_body_bytes);
  if (body.empty()) throw ApiError(ErrorCode::invalid_argument, "the body is empty: expected a RenderJob object");
  v1::RenderJob spec;
  parse_json_message(body, &spec);
  if (request.get_header_value_count("Idempotency-Key") > 1) {
    throw ApiError(ErrorCode::invalid_argument, "Idempotency-Key: given more than once", "Idempotency-Key");
  }
  const bool has_key = request.has_header("Idempotency-Key");
  const std::string key = request.get_header_value("Idempotency-Key");
  if (has_key && key.empty()) {
    throw ApiError(ErrorCode::invalid_argument, "Idempotency-Key: empty key", "Idempotency-Key");
  }
  const SubmitResult result = context.backend.submit_job(std::move(spec), key);
  response.status = result.created ? 202 : 200;
  response.set_header("Location", "/v1/jobs/" + result.job.id());
  set_job_response(response, result.job);
}

void handle_list_jobs(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {"state", "limit"});
  const v1::JobState state =
      request.has_param("state") ? parse_state(request.get_param_value("state")) : v1::JOB_STATE_UNSPECIFIED;
  const int limit =
      request.has_param("limit") ? int(integer_parameter("limit", request.get_param_value("limit"), 0, 1'000'000)) : 0;
  v1::ListJobsResponse list;
  for (v1::Job& job : context.backend.list_jobs(state, limit)) *list.add_jobs() = std::move(job);
  response.set_content(to_json(list), "application/json");
}

void handle_get_job(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {});
  set_job_response(response, context.backend.get_job(checked_job_id(request)));
}

void handle_cancel_job(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {});
  set_job_response(response, context.backend.cancel_job(checked_job_id(request)));
}

}  // namespace dacrt::server
